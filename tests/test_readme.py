"""The README's two commands come first, its Python example runs as written, and every file it names exists."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_readme_opens_with_the_two_commands():
    first_block = re.search(r"```\n(.*?)```", README, re.S).group(1).splitlines()
    assert first_block[0].startswith("make ") or first_block[0] == "make"
    assert first_block[1].startswith("make test")


def test_python_example_runs(monkeypatch, capsys):
    blocks = re.findall(r"```python\n(.*?)```", README, re.S)
    assert blocks, "README has no python example"
    monkeypatch.chdir(ROOT)
    for code in blocks:
        exec(compile(code, "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert "body_heave" in out and "rad/s" in out and " g" in out


def test_paths_the_readme_names_exist():
    for path in re.findall(r"`((?:data|src|workflow|tests|report)/[\w./-]+?\.(?:yaml|py|csv|txt))`", README):
        if "<" in path or "my_" in path or path.startswith("report/"):
            continue
        assert (ROOT / path).exists(), path


def test_every_reference_to_the_design_notes_points_at_a_file_in_the_repository():
    for path in [p for p in ROOT.rglob("*") if p.is_file() and p.suffix in (".py", ".yaml", ".md", ".j2", ".smk", ".rst")
                 and ".venv" not in p.parts and ".git" not in p.parts and "data/derived" not in str(p)]:
        if path.name == "test_readme.py":
            continue
        assert "DESIGN.md" not in path.read_text(errors="ignore"), path


# --- the commands of the README, as a new user types them ---------------------------------------------

import os  # noqa: E402
import shlex  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402

import pytest  # noqa: E402

from support.project import ENV, copy_project  # noqa: E402

NEEDS_ACTIVATION = {"snakemake", "halfcar", "pytest", "python", "pip", "source"}


def commands(section: str | None = None) -> list[str]:
    """The command lines of the README's shell blocks (of ``section``, a ``## `` heading, if given), with their
    comments (two spaces or more, then ``#``) cut."""
    text = README if section is None else README.split(f"## {section}\n", 1)[1].split("\n## ", 1)[0]
    lines = []
    for block in re.findall(r"```\n(.*?)```", text, re.S):
        lines += [re.split(r"\s{2,}#", line)[0].rstrip() for line in block.splitlines() if line.strip()]
    return lines


def test_no_command_needs_an_activated_environment():
    for line in commands():
        program = shlex.split(line)[0]
        assert program not in NEEDS_ACTIVATION, f"README: {line!r} needs an activated environment: use .venv/bin/{program}"
        if program.startswith(".venv/bin/"):
            assert program.split("/")[-1] in {"halfcar", "snakemake", "python"}, line


@pytest.fixture(scope="module")
def fresh_clone(tmp_path_factory):
    """A scratch copy as a clone has it, with this checkout's environment as its .venv (made by `make venv`)."""
    project = copy_project(tmp_path_factory.mktemp("readme") / "project")
    for name in ("Makefile", "requirements.lock", "README.md"):
        shutil.copy2(ROOT / name, project / name)
    (project / ".venv").symlink_to(ROOT / ".venv")
    return project


def shell(project, line: str, timeout: float = 300) -> str:
    proc = subprocess.run(["bash", "-c", line], cwd=project, capture_output=True, text=True, timeout=timeout,
                          env={**os.environ, **ENV})
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, f"README command {line!r} failed:\n{text[-3000:]}"
    assert "Traceback" not in text, text[-3000:]
    return text


def dry(line: str) -> str:
    """The line as a dry run: `make -n ...`, `.venv/bin/snakemake -n ...`, `.venv/bin/halfcar run -n ...`."""
    program, rest = line.split(" ", 1)
    if program == ".venv/bin/halfcar" and rest.startswith("run "):
        return f"{program} run -n {rest[4:]}"
    return f"{program} -n {rest}"


@pytest.mark.workflow
def test_the_own_car_commands_work_as_written(fresh_clone):
    """Every line of "Your own car or road", in order: the checks and the evaluation for real, `make run` as its
    expansion and then that expansion as a dry run, the one-output Snakemake command for real."""
    lines = commands("Your own car or road")
    assert any(line.startswith("make run VEHICLE=my_car.yaml RUN=my_car") for line in lines), lines
    ran = []
    for line in lines:
        program = line.split()[0]
        if program == "make" and line.split()[1] == "run":
            expansion = shell(fresh_clone, dry(line))
            halfcar = next(x.strip() for x in expansion.splitlines() if x.strip().startswith(".venv/bin/halfcar run "))
            assert ' --name "my_car' in halfcar and ("ROAD=" not in line or '--road "rough.yaml"' in halfcar), halfcar
            out = shell(fresh_clone, dry(halfcar))  # the whole DAG of the named run, no job run
            assert "run=my_car" in out and "report" in out and "Nothing to be done" not in out
        elif program == ".venv/bin/snakemake":
            shell(fresh_clone, line)  # for real: one table of the named run
            assert (fresh_clone / "report/runs/my_car/tables/table5_passive_rms.csv").is_file()
        elif program == "make":
            shell(fresh_clone, dry(line))
        else:
            out = shell(fresh_clone, line)
            if " check " in line:
                assert out.startswith("ok: my_car.yaml: vehicle"), out
            if " evaluate " in line:
                assert "HPA" in out and "improvement_pct" in out, out
        ran.append(program)
    assert {"cp", "printf", ".venv/bin/halfcar", "make", ".venv/bin/snakemake"} <= set(ran), ran
    assert (fresh_clone / "rough.yaml").read_text() == "alpha: 0.15\niso8608_class: C\n"
    assert not (fresh_clone / "report/tables").exists()  # nothing of the paper run was built


@pytest.mark.workflow
def test_the_study_commands_work_as_written(fresh_clone):
    study = [line for line in commands() if line.split()[0] in (".venv/bin/snakemake", "make") and "study" in line]
    assert any("study_smoke" in line for line in study), commands()
    for line in study:
        out = shell(fresh_clone, dry(line))
        assert "study smoke: chunk 0" in out, out[-2000:]  # the chunk rule's message
    assert "`make study`" in README
    assert "halfcar.glue.snapshots table1_pm10" in shell(fresh_clone, "make -n study")  # from a clean tree, into the snapshot
