"""The `halfcar` command line: each command's output, and bad input as one message on stderr with exit status 1."""

from __future__ import annotations

import os
import subprocess
import sys

import pandas as pd
import pytest
from click.testing import CliRunner

from conftest import DATA, ROOT, copy_project
from halfcar.model.criteria import CRITERIA
from halfcar.glue.cli import cli, guess_kind, run_command
from halfcar.model.systems import load_systems
from support.project import ENV


def invoke(*args: str):
    return CliRunner().invoke(cli, list(args), catch_exceptions=False)


def one_error_line(result, *phrases: str) -> str:
    """Exit status 1, nothing on stdout, one line on stderr holding ``phrases``, no traceback."""
    assert result.exit_code == 1, (result.exit_code, result.output)
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and result.stdout == "", result.output
    assert "Traceback" not in result.output
    for phrase in phrases:
        assert phrase in lines[0], lines[0]
    return lines[0]


def test_systems_lists_every_row_of_the_systems_table():
    result = invoke("systems")
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    assert lines[0].split() == ["id", "label", "plant", "wheelbase", "look-ahead"]
    ids = [line.split()[0] for line in lines[2:]]
    assert ids == list(load_systems())
    assert "sa_ic_cr_la   SA+IC+Cr+LA   slow_active   pade       yes" in lines


def test_criteria_and_modes():
    criteria = invoke("criteria").stdout.splitlines()
    assert [line.split()[0] for line in criteria[2:]] == list(CRITERIA)
    assert criteria[-1].split()[-1] == "g" and "human perceived acceleration" in criteria[-1]
    modes = invoke("modes").stdout
    assert [line.split()[0] for line in modes.splitlines() if not line.startswith(" ")] == ["mode", "paper", "pade", "exact"]
    assert "delayed by exactly L / v" in modes


def test_help_texts_give_units():
    assert "m/s" in invoke("evaluate", "--help").stdout and "t_p, s" in invoke("evaluate", "--help").stdout
    assert "Gd_n0 (m^3)" in invoke("run", "--help").stdout
    assert invoke("--help").stdout.count("halfcar ") >= 4  # the examples


def test_evaluate_matches_the_pipelines_rms_table(tmp_path):
    """The nominal table's row (reviewed golden values) for SA+IC+Cr+LA, exact road, 20 m/s, t_p = 0.2 s."""
    out = tmp_path / "rms.csv"
    result = invoke("evaluate", "sa_ic_cr_la", "--speed", "20", "--mode", "exact", "--preview", "0.2", "--csv", str(out))
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0].startswith("sa_ic_cr_la (SA+IC+Cr+LA) at 20 m/s, t_p = 0.2 s, exact mode")
    assert lines[1].split() == ["criterion", "value", "unit", "improvement_pct"]
    golden = pd.read_csv(ROOT / "tests/test_golden/rms_v20.csv").set_index(["system", "mode"]).loc[("sa_ic_cr_la", "exact")]
    table = pd.read_csv(out).set_index("criterion")
    for c in CRITERIA:
        assert table.loc[c, "value"] == pytest.approx(golden[c], rel=1e-8)
        assert table.loc[c, "improvement_pct"] == pytest.approx(golden[f"{c}_impr_pct"], rel=1e-6)
    assert list(table.unit) == ["m", "m", "m", "m", "g"] and set(table["mode"]) == {"exact"}
    assert "HPA        0.01889   g     +12.7" in lines


def test_evaluate_on_an_iso_road(tmp_path):
    road = tmp_path / "class_c.yaml"
    road.write_text("alpha: 0.15\niso8608_class: C\n")
    paper = invoke("evaluate", "passive").stdout
    rough = invoke("evaluate", "passive", "--road", str(road)).stdout
    ftd = lambda text: float(next(line for line in text.splitlines() if line.startswith("FTD")).split()[1])  # noqa: E731
    assert ftd(rough) / ftd(paper) == pytest.approx((3.14159265358979**2 * 256e-6 * 0.01 / 0.15 / 9e-6) ** 0.5, rel=1e-3)


@pytest.mark.parametrize("args,phrases", [
    (["evaluate", "sa_ic_lx"], ["system = 'sa_ic_lx'", "did you mean 'sa_ic_la'?"]),
    (["evaluate", "sa_ic", "--speed", "0"], ["speed = 0.0", "> 0 m/s"]),
    (["evaluate", "sa_ic", "--preview", "-0.1"], ["preview_time = -0.1", ">= 0 s"]),
    (["evaluate", "sa_ic", "--speed", "fast"], ["'--speed'", "'fast' is not a valid float"]),
    (["evaluate", "sa_ic", "--mode", "road"], ["'--mode'", "'road' is not one of"]),
    (["evaluate"], ["Missing argument 'SYSTEM'"]),
    (["evaluate", "sa_ic", "--vehicle", "no_such_car.yaml"], ["'no_such_car.yaml' does not exist"]),
    (["run", "no_such_car.yaml", "--name", "mine"], ["'no_such_car.yaml' does not exist"]),
    (["run", str(DATA / "vehicle.yaml")], ["Missing option '--name'"]),
    (["frobnicate"], ["No such command 'frobnicate'"]),
])
def test_bad_options_are_one_message_and_exit_1(args, phrases):
    one_error_line(invoke(*args), *phrases)


def test_evaluate_with_a_bad_vehicle_file_names_its_key(tmp_path):
    bad = tmp_path / "my_car.yaml"
    bad.write_text((DATA / "vehicle.yaml").read_text().replace("m: 505.1 ", "m: -505.1 "))
    one_error_line(invoke("evaluate", "sa_ic", "--vehicle", str(bad)), f"halfcar: {bad}: m = -505.1: must be > 0 (sprung mass, kg)")


@pytest.mark.parametrize("name,kind", [("vehicle", "vehicle"), ("road", "road"), ("weights", "weights"), ("bump", "bump")])
def test_check_accepts_the_papers_files_and_guesses_their_kind(name, kind):
    result = invoke("check", str(DATA / f"{name}.yaml"))
    assert result.exit_code == 0 and result.stdout.startswith("ok: ") and f": {kind}" in result.stdout, result.output


def test_check_reads_a_study_and_an_iso_road(tmp_path):
    assert invoke("check", str(ROOT / "data/studies/smoke.yaml")).stdout.startswith("ok: ")
    road = tmp_path / "anything.yaml"
    road.write_text("alpha: 0.15\niso8608_class: D\n")
    assert "ISO 8608 class D" in invoke("check", str(road)).stdout


@pytest.mark.parametrize("text,kind,phrases", [
    ("m: 505.1\n", "vehicle", ["a = '<missing>': required key is missing"]),  # too few keys to tell: the name (my_car.yaml)
    ("alpha: 0.15\nsigma2: 1.0e-5\nGd_n0: 1.0e-4\n", None, ["Gd_n0 = 0.0001", "exactly one of"]),
    ("alpha: 0.15\nsigma_2: 1.0e-5\n", None, ["did you mean 'sigma2'?"]),
    ("a: [1, 2\nb: 3\n", "vehicle", ["not valid YAML at line 1"]),
    ("colour: red\n", None, ["cannot tell what kind of data file this is: give --kind"]),
])
def test_check_refuses_a_bad_file_in_one_line(tmp_path, text, kind, phrases):
    path = tmp_path / "my_car.yaml" if kind == "vehicle" else tmp_path / "file.yaml"
    path.write_text(text)
    one_error_line(invoke("check", str(path)), str(path), *phrases)


def test_the_kind_comes_from_the_keys_before_the_name(tmp_path):
    assert guess_kind(tmp_path / "road.yaml", {"h": 0.05, "Lb": 2.5, "Lb1": 3.0}) == "bump"
    assert guess_kind(tmp_path / "my_road.yaml", {}) == "road"
    assert guess_kind(tmp_path / "x.yaml", {"population": {}, "rho_r": "fixed"}) == "study"


def test_run_puts_the_target_before_the_config(tmp_path):
    command = run_command(ROOT, ROOT / "my_car.yaml", "my_car", road=tmp_path / "rough.yaml", speed=15.0, cores=1)
    assert command[:2] == [sys.executable, "-m"] and command[2] == "snakemake"
    i = command.index("--config")
    assert command[3:i] == ["-c1", "all"]  # plain Snakemake, no profile
    assert command[i + 1:] == ["vehicle=my_car.yaml", "run=my_car", f"road={(tmp_path / 'rough.yaml').resolve()}", "speed=15"]


@pytest.mark.workflow
def test_run_with_a_bad_car_is_one_message_before_any_job(tmp_path):
    """`python -m halfcar run` in a project folder: Snakemake starts, the start-up check refuses the car."""
    project = copy_project(tmp_path / "project")
    (project / "my_car.yaml").write_text((DATA / "vehicle.yaml").read_text().replace("kt2: 155900.0", "kt_2: 155900.0"))
    proc = subprocess.run([sys.executable, "-m", "halfcar", "run", "my_car.yaml", "--name", "mine"], cwd=project,
                          capture_output=True, text=True, env={**os.environ, **ENV}, timeout=120)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 1, text
    assert "Traceback" not in text and 'File "' not in text, text
    assert "halfcar: my_car.yaml: kt_2 = 155900.0: unknown key; did you mean 'kt2'?" in text
    assert "running snakemake -c2 all --config vehicle=my_car.yaml run=mine" in text
    assert not (project / "report/runs").exists() and not (project / "data/derived").exists()


@pytest.mark.parametrize("args,message", [
    ([], "make run needs RUN=<name>"),
    (["RUN=my_car"], "make run needs VEHICLE=<file>"),
])
def test_make_run_needs_a_name_and_a_car(args, message):
    proc = subprocess.run(["make", "--no-print-directory", "-C", str(ROOT), "run", *args], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode != 0
    ours = [line for line in proc.stderr.splitlines() if line.startswith("halfcar: ")]
    assert len(ours) == 1 and message in ours[0], proc.stderr


def test_make_clean_keeps_the_named_runs_and_clean_runs_removes_them():
    def planned(target):
        return subprocess.run(["make", "--no-print-directory", "-n", "-C", str(ROOT), target], capture_output=True, text=True,
                              timeout=60, check=True).stdout

    clean = planned("clean")
    assert "report/tables" in clean and "report/runs" not in clean and "report/studies" not in clean
    assert "data/derived/runs" not in clean and "data/derived/studies" not in clean
    runs = planned("clean-runs")
    assert "rm -rf report/runs report/studies data/derived/runs data/derived/studies" in runs and "removing every named run" in runs
    assert "make clean-runs" in subprocess.run(["make", "-s", "-C", str(ROOT), "help"], capture_output=True, text=True).stdout
