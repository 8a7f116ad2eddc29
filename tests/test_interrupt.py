"""No partial or stale outputs: an interrupted run resumes to the same bytes, and an edit reruns only what it affects.

A scratch copy builds a small target, the passive car's and the bump's
figures (four jobs: the passive car, the bump, their two figure jobs, the
first drawn while the bump runs), and is interrupted (SIGTERM to the Snakemake process group, as a
scheduler or ``kill`` sends it) once the first outputs exist; what it leaves
behind must be complete files only, each equal to the uninterrupted build's
(the session fixture ``built_project``); a plain rerun completes it, byte for
byte; a second rerun has nothing to do. Then, on a copy of the whole build, a
change to ``data/paper/bump.yaml`` makes a dry run schedule exactly the jobs
that read the bump and what depends on them.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import copy_project, snakemake
from support.project import ENV as PROJECT_ENV
from support.project import ROOT
from support.project import dry_run

ENV = {**os.environ, **PROJECT_ENV}
# A small subgraph with compute and figure jobs, several at once on -c2.
TARGETS = ("figures/fig9_bump_response.png", "figures/fig_passive_psd.png")
TARGET_JOBS = {"passive", "simulate", "figures_simulate", "figures_passive"}
GENERATED = ("data/derived", "report/tables", "figures")

# Rules that do not read the bump, directly or through another job: an edit of bump.yaml must not rerun them.
UNAFFECTED_BY_BUMP = {"passive", "nominal", "sweeps", "calibration", "monte_carlo"}
# Jobs that read the bump (simulate: the time response; report: the bump-start register entry and the bump's hash).
READ_THE_BUMP = {"simulate", "report"}
DOWNSTREAM = {"figures_simulate", "pdf", "all"}  # the bump's figure (Fig 9)


def generated_files(project: Path) -> list[Path]:
    files = []
    for folder in GENERATED:
        files += [p for p in (project / folder).rglob("*") if p.is_file() and p.name != ".gitkeep" and "logs" not in p.parts]
    return files


def interrupt_after_first_outputs(project: Path, timeout: float = 300.0) -> int:
    """Start ``snakemake -c2 TARGETS``; SIGTERM its process group once a first job has finished; return its exit code."""
    log = (project / "interrupted_run.log").open("w")
    proc = subprocess.Popen([sys.executable, "-m", "snakemake", "-c2", *TARGETS],
                            cwd=project, env=ENV, stdout=log,
                            stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.monotonic() + timeout
        while not re.search(r"\b[1-9]\d* of \d+ steps \(\d+%\) done", (project / "interrupted_run.log").read_text()):
            if proc.poll() is not None:
                pytest.fail(f"the run ended ({proc.returncode}) before any output:\n{(project / 'interrupted_run.log').read_text()[-3000:]}")
            if time.monotonic() > deadline:
                pytest.fail("no output appeared in time")
            time.sleep(0.02)
        time.sleep(0.5)  # let the next jobs start, so that some are killed mid-way
        os.killpg(proc.pid, signal.SIGTERM)
        return proc.wait(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        log.close()


@pytest.mark.workflow
def test_interrupted_run_resumes_to_identical_outputs_and_edits_rerun_only_what_they_affect(built_project, tmp_path):
    project = copy_project(tmp_path / "project")
    rc = interrupt_after_first_outputs(project)
    assert rc != 0, "the run finished before it could be interrupted"

    # What the interrupted run left: complete files only, each exactly the uninterrupted build's.
    left = generated_files(project)
    assert left, "the run was interrupted before any output"
    complete = {str(p.relative_to(built_project)) for p in generated_files(built_project)}
    assert {str(p.relative_to(project)) for p in left} < complete, "it did not stop mid-way, or wrote unknown files"
    for path in left:
        rel = path.relative_to(project)
        assert not path.name.startswith("."), f"temporary file left behind: {rel}"
        assert path.read_bytes() == (built_project / rel).read_bytes(), f"partial or different output left behind: {rel}"
    assert not any((project / ".snakemake" / "locks").glob("*")), "the interrupted run left its lock"

    # A plain rerun completes it: the same bytes as the uninterrupted build.
    jobs, _ = dry_run(project, "-c1", *TARGETS)
    assert jobs and jobs <= TARGET_JOBS, jobs
    snakemake(project, *TARGETS, "-c2")
    done = generated_files(project)
    assert len(done) > len(left) and all((project / target).is_file() for target in TARGETS)
    for path in done:
        rel = path.relative_to(project)
        assert path.read_bytes() == (built_project / rel).read_bytes(), f"{rel} differs after the resumed run"

    # Nothing stale and nothing left to do.
    again = snakemake(project, "-c1", "-n", *TARGETS)
    assert "Nothing to be done" in again.stdout + again.stderr, (again.stdout + again.stderr)[-2000:]

    # A changed bump reruns exactly the jobs that read it and their dependants (on a copy of the whole build).
    project = tmp_path / "edited"
    shutil.copytree(built_project, project, symlinks=True)
    bump = project / "data" / "paper" / "bump.yaml"
    bump.write_text(bump.read_text().replace("h: 0.05 ", "h: 0.06 ", 1))
    jobs, dry = dry_run(project, "-c1")
    assert {"simulate", "figures_simulate"} <= jobs, jobs
    assert not jobs & UNAFFECTED_BY_BUMP, f"rerun although the bump does not enter: {sorted(jobs & UNAFFECTED_BY_BUMP)}"
    assert jobs <= READ_THE_BUMP | DOWNSTREAM, f"unexpected jobs: {sorted(jobs - READ_THE_BUMP - DOWNSTREAM)}"
    # the figure jobs' messages: "figures <file>, <file>"
    figures = {f for line in re.findall(r"^Job \d+: figures (.+)$", dry, flags=re.M) for f in line.split(", ")}
    assert figures == {"fig9_bump_response"}, figures


def press_ctrl_c_during(command: list[str], cwd: Path, after: str, timeout: float = 300.0) -> tuple[str, int]:
    """Run ``command`` in a pseudo-terminal, as a user at a terminal does; once its output shows ``after`` (a regular
    expression), press Ctrl-C (the terminal then interrupts the whole foreground process group). Its output (the
    terminal's, "^C" included) and its wait status."""
    import pty
    import select

    pid, fd = pty.fork()
    if pid == 0:  # the child: the command, with the pseudo-terminal as its controlling terminal
        os.chdir(cwd)
        os.execvpe(command[0], command, ENV)
    out, pressed, deadline = b"", False, time.monotonic() + timeout
    while time.monotonic() < deadline:
        if not pressed and re.search(after.encode(), out):
            time.sleep(0.5)  # let the next jobs start, so that some are interrupted mid-way
            os.write(fd, b"\x03")
            pressed = True
        if select.select([fd], [], [], 0.1)[0]:
            try:
                data = os.read(fd, 1 << 16)
            except OSError:  # every process on the terminal has ended
                break
            if not data:
                break
            out += data
    else:
        os.kill(pid, signal.SIGKILL)
    _, status = os.waitpid(pid, 0)
    os.close(fd)
    assert pressed, out.decode(errors="replace")[-3000:]
    return out.decode(errors="replace"), status


@pytest.mark.workflow
def test_ctrl_c_during_make_is_one_line_and_no_traceback(tmp_path):
    """`make`, interrupted by Ctrl-C at the terminal while jobs run: one line after the ^C (what is kept, what to do),
    no job's traceback, no line of make's; make ends by the interrupt, and no lock is left."""
    from halfcar.glue.step import INTERRUPT_MESSAGE

    project = copy_project(tmp_path / "project")
    shutil.copy2(ROOT / "Makefile", project / "Makefile")  # copy2: the lock file keeps its time, .venv stays as made
    shutil.copy2(ROOT / "requirements.lock", project / "requirements.lock")
    (project / ".venv").symlink_to(ROOT / ".venv")
    out, status = press_ctrl_c_during(["make"], project, r"[1-9]\d* of \d+ steps \(\d+%\) done")  # (in colour)
    after = out.split("^C", 1)[1].replace("\r", "").strip().splitlines()
    assert after == [INTERRUPT_MESSAGE], out[-3000:]
    assert "Traceback" not in out and "make: ***" not in out, out[-3000:]
    assert os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGINT
    assert not any((project / ".snakemake" / "locks").glob("*"))
