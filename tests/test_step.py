"""A pipeline step as make and `halfcar run` run it (halfcar.glue.step): Snakemake's lines relayed, one line of ours
when it fails or is interrupted, and make adding none of its own."""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import time

import pytest

from halfcar.glue import INTERRUPTED
from halfcar.glue.step import INTERRUPT_MESSAGE, Relay, program, run
from support.project import ROOT


def relayed(*chunks: bytes) -> tuple[str, bytes | None]:
    out = io.BytesIO()
    relay = Relay(out)
    for chunk in chunks:
        relay.feed(chunk)
    held = relay.close()
    return out.getvalue().decode(), held


def test_the_relay_holds_back_only_a_last_line_of_ours():
    text, held = relayed(b"Building DAG of jobs...\nhalfcar: a.yaml: m = -1: must be > 0\n")
    assert text == "Building DAG of jobs...\n" and held == b"halfcar: a.yaml: m = -1: must be > 0\n"
    text, held = relayed(b"halfcar: rule passive: bad\nError in ru", b"le passive:\n")  # followed: printed, in order
    assert text == "halfcar: rule passive: bad\nError in rule passive:\n" and held is None
    text, held = relayed(b"Using workflow specific profile workflow/profiles/default for setting default command line "
                         b"arguments.\nhalfcar: warning: slow\n3 of 9 steps (33%) done")
    assert text == "halfcar: warning: slow\n3 of 9 steps (33%) done" and held is None  # no newline at the end: kept


def python(code: str) -> list[str]:
    return [sys.executable, "-c", code]


def test_a_failing_step_ends_in_its_own_last_line(capfd):
    outcome = run(python("import sys; print('job 1 of 2', file=sys.stderr); print('halfcar: car.yaml: m = -1: must be > 0', "
                         "file=sys.stderr); sys.exit(1)"))
    assert (outcome.code, outcome.message) == (1, "halfcar: car.yaml: m = -1: must be > 0")
    assert capfd.readouterr().err == "job 1 of 2\n"
    outcome = run(python("import sys; print('Error in rule x', file=sys.stderr); sys.exit(3)"))
    assert outcome.code == 3 and "exit status 3" in outcome.message and "messages above" in outcome.message
    assert program([sys.executable, "-m", "snakemake", "-c2"]) == program([".venv/bin/snakemake", "-c2"]) == "snakemake"
    assert run(python("import sys; print('halfcar: the report is r.md', file=sys.stderr)")).code == 0
    assert capfd.readouterr().err.endswith("Error in rule x\nhalfcar: the report is r.md\n")


def test_ctrl_c_is_one_line_and_no_traceback():
    """SIGINT to the process group, as the terminal sends it: the command's traceback is dropped, one line is said."""
    child = "import time, sys; print('started', file=sys.stderr, flush=True); time.sleep(30)"
    proc = subprocess.Popen([sys.executable, "-m", "halfcar.glue.step", sys.executable, "-c", child], cwd=ROOT,
                            stderr=subprocess.PIPE, text=True, start_new_session=True,
                            env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    line = proc.stderr.readline()
    assert line == "started\n"
    time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGINT)
    rest = proc.stderr.read()
    assert proc.wait(timeout=30) == INTERRUPTED
    assert rest == INTERRUPT_MESSAGE + "\n", rest


def make(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["make", "--no-print-directory", "-C", str(ROOT), *args], capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("args,phrases", [
    ([], ["make run: VEHICLE=:", "make run VEHICLE=my_car.yaml RUN=my_car"]),
    (["VEHICLE=data/paper/vehicle.yaml"], ["make run: RUN=:", "needs a name"]),
    (["VEHICLE=data/paper/vehicle.yaml", "RUN=paper"], ["RUN=paper:", "the paper replication's own run"]),
    (["VEHICLE=data/paper/vehicle.yaml", "RUN=mine", "SPEED=0"], ["SPEED=0:", "> 0"]),
    (["VEHICLE=no_such_car.yaml", "RUN=mine"], ["VEHICLE=no_such_car.yaml:", "no such file"]),
    (["VEHICLE=data/paper/vehicle.yaml", "RUN=mine", "ROAD=data/paper/bump.yaml"], ["ROAD=data/paper/bump.yaml:", "alpha"]),
])
def test_make_run_names_its_variables_in_one_line(args, phrases):
    proc = make("run", *args)
    assert proc.returncode == 2 and proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and "make: ***" not in lines[0] and "Traceback" not in lines[0], proc.stderr
    for phrase in phrases:
        assert phrase in lines[0], lines[0]
    assert not (ROOT / "report/runs/mine").exists()


def test_make_rebuild_is_a_listed_force_target():
    assert "make rebuild" in make("-s", "help").stdout
    dry = make("-n", "rebuild").stdout
    assert "halfcar.glue.step" in dry and "--forceall" in dry
