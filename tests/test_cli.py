"""The `halfcar` command line: each command's output, and bad input as one message on stderr with exit status 1."""

from __future__ import annotations

import os
import subprocess
import sys

import re

import numpy as np
import pandas as pd
import pytest
import yaml
from click.testing import CliRunner

from conftest import DATA, ROOT, copy_project
from halfcar.model.criteria import CRITERIA, METRICS
from halfcar.glue.cli import cli, guess_kind, run_command
from halfcar.model.params import PADE_PHASE_DEG, SPEED_RANGE_M_S, pade_phase_error, speed_caveat
from halfcar.model.systems import LABEL_PARTS, label_parts, load_systems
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


def test_systems_lists_every_row_of_the_systems_table_and_explains_each_part_of_a_label():
    result = invoke("systems")
    assert result.exit_code == 0
    table, legend = result.stdout.split("\n\nThe parts of a label:\n")
    lines = table.splitlines()
    assert lines[0].split() == ["id", "label", "plant", "wheelbase", "look-ahead"]
    ids = [line.split()[0] for line in lines[2:]]
    assert ids == list(load_systems())
    assert "sa_ic_cr_la   SA+IC+Cr+LA   slow_active   pade       yes" in lines
    explained = {line.split()[0]: line.split(None, 1)[1] for line in legend.splitlines()[2:]}
    labels = {part for s in load_systems().values() for part in s.label.split("+")}
    assert set(explained) == labels == {"Passive", "SA", "FA", "IC", "Cr", "Crx", "LA"}
    assert "Padé" in explained["Cr"] and "exact delay" in explained["Crx"] and "t_p" in explained["LA"]


def test_every_label_is_the_parts_its_columns_call_for():
    """The legend's parts are derived from a row's columns (plant, wheelbase, look-ahead): a label that says something
    else than its row is caught here."""
    for system in load_systems().values():
        assert system.label == "+".join(label_parts(system)), system
        assert all(part in LABEL_PARTS for part in label_parts(system))


def test_criteria_and_modes():
    text = invoke("criteria").stdout
    paper, beyond = text.split("\n\n")
    assert paper.startswith("The paper's criteria") and beyond.startswith("Beyond the paper")
    criteria = paper.splitlines()
    assert [line.split()[0] for line in criteria[3:]] == list(CRITERIA)
    assert criteria[-1].split()[-1] == "g" and "human perceived acceleration" in criteria[-1]
    assert [line.split()[0] for line in beyond.splitlines()[3:]] == [m for m in METRICS if m not in CRITERIA] == ["WK"]
    assert "ISO 2631-1" in beyond and "m/s^2" in beyond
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


def blocks(text: str) -> dict[str, dict[str, list[str]]]:
    """`halfcar evaluate`'s output: per system id, its table rows by criterion (value, unit, improvement)."""
    out = {}
    for block in text.strip().split("\n\n"):
        lines = block.splitlines()
        out[lines[0].split()[0]] = {line.split()[0]: line.split()[1:] for line in lines[3:]}
    return out


def test_evaluate_takes_several_systems_by_id_or_label(tmp_path):
    """SA+IC names sa_ic: two systems in one call print the tables each would print alone, and one CSV holds both."""
    out = tmp_path / "both.csv"
    both = invoke("evaluate", "SA+IC", "fa_ic", "--speed", "15", "--mode", "exact", "--csv", str(out))
    assert both.exit_code == 0, both.output
    assert "(%, positive is better)" in both.stdout.splitlines()[0]
    alone = {sid: blocks(invoke("evaluate", sid, "--speed", "15", "--mode", "exact").stdout)[sid] for sid in ("sa_ic", "fa_ic")}
    assert blocks(both.stdout) == alone
    table = pd.read_csv(out)
    assert list(dict.fromkeys(table.system)) == ["sa_ic", "fa_ic"] and len(table) == 2 * len(CRITERIA)
    assert blocks(invoke("evaluate", "sa+ic").stdout).keys() == {"sa_ic"}  # a label in any case


def test_evaluate_warns_of_a_speed_outside_the_papers_range_and_says_why():
    fast = invoke("evaluate", "sa_ic", "--speed", "1000")
    assert fast.exit_code == 0 and "FTD" in fast.stdout
    warning = fast.stderr.strip()
    assert len(warning.splitlines()) == 1 and warning.startswith("halfcar: warning: --speed 1000 m/s is above the speeds")
    slow = invoke("evaluate", "sa_ic", "--speed", "3").stderr
    assert "below the speeds the paper evaluates (5-30 m/s)" in slow and "Padé" in slow and " Hz" in slow
    assert invoke("evaluate", "sa_ic", "--speed", "20").stderr == ""


def test_the_pade_phase_error_against_the_models_transfer_function():
    """pade_phase_error(x) is the phase lag of exp(-j x) less that of the second-order Padé model
    (1 - s/2 + s^2/12) / (1 + s/2 + s^2/12) at s = j x, computed here from the polynomials themselves."""
    x = np.linspace(0.01, 3.0, 50)
    s = 1j * x
    model = np.unwrap(np.angle((1 - s / 2 + s**2 / 12) / (1 + s / 2 + s**2 / 12)))
    assert np.allclose([pade_phase_error(v) for v in x], x + model, atol=1e-12)  # the delay lags by x, the model by -model
    caveat = speed_caveat(4.0, 2.5654)  # the quoted frequency is where the error reaches PADE_PHASE_DEG
    f_ok = float(re.search(r"below ([0-9.]+) Hz", caveat).group(1))
    tau = 2.5654 / 4.0
    assert np.degrees(pade_phase_error(2 * np.pi * f_ok * tau)) == pytest.approx(PADE_PHASE_DEG, rel=0.05)
    assert speed_caveat(SPEED_RANGE_M_S[0], 2.5654) is None and speed_caveat(SPEED_RANGE_M_S[1], 2.5654) is None


def test_csv_into_a_missing_folder_is_refused_and_no_folder_is_made(tmp_path):
    target = tmp_path / "nowhere" / "x.csv"
    one_error_line(invoke("evaluate", "sa_ic", "--csv", str(target)), "'--csv'", "does not exist")
    assert not (tmp_path / "nowhere").exists()


def test_check_refuses_the_pipelines_settings_with_a_clear_word():
    one_error_line(invoke("check", str(ROOT / "workflow/config.yaml")), "run settings", "not a data file")


def test_the_package_namespace_lists_only_public_names():
    import halfcar

    names = dir(halfcar)
    assert "importlib" not in names and not [n for n in names if n.startswith("_") and n != "__version__"]
    assert {"Case", "design", "evaluate", "spectra"} <= set(names)
    assert all(getattr(halfcar, n) is not None for n in names)


def test_evaluate_on_an_iso_road(tmp_path):
    road = tmp_path / "class_c.yaml"
    road.write_text("alpha: 0.15\niso8608_class: C\n")
    paper = invoke("evaluate", "passive").stdout
    rough = invoke("evaluate", "passive", "--road", str(road)).stdout
    ftd = lambda text: float(next(line for line in text.splitlines() if line.startswith("FTD")).split()[1])  # noqa: E731
    assert ftd(rough) / ftd(paper) == pytest.approx((3.14159265358979**2 * 256e-6 * 0.01 / 0.15 / 9e-6) ** 0.5, rel=1e-3)


@pytest.mark.parametrize("args,phrases", [
    (["evaluate", "sa_ic_lx"], ["system = 'sa_ic_lx'", "did you mean 'sa_ic_la'?"]),
    (["evaluate", "SA+IC+LX"], ["system = 'SA+IC+LX'", "did you mean 'SA+IC+LA'?"]),
    (["evaluate", "sa_ic", "sa_ic_lx"], ["system = 'sa_ic_lx'", "did you mean 'sa_ic_la'?"]),
    (["evaluate", "sa_ic", "--speed", "0"], ["speed = 0.0", "> 0 m/s"]),
    (["evaluate", "sa_ic", "--preview", "-0.1"], ["preview_time = -0.1", ">= 0 s"]),
    (["evaluate", "sa_ic", "--speed", "fast"], ["'--speed'", "'fast' is not a valid float"]),
    (["evaluate", "sa_ic", "--mode", "road"], ["'--mode'", "'road' is not one of"]),
    (["evaluate"], ["Missing argument 'SYSTEM...'"]),
    (["evaluate", "sa_ic", "--vehicle", "no_such_car.yaml"], ["'no_such_car.yaml' does not exist"]),
    (["run", "no_such_car.yaml", "--name", "mine"], ["halfcar run: VEHICLE 'no_such_car.yaml': no such file"]),
    (["run", str(DATA / "vehicle.yaml")], ["halfcar run: --name '': the run needs a name"]),
    (["run", str(DATA / "vehicle.yaml"), "--name", "paper"], ["--name 'paper'", "the paper replication's own run"]),
    (["run", str(DATA / "vehicle.yaml"), "--name", "mine", "--speed", "0"], ["--speed '0'", "> 0"]),
    (["run", str(DATA / "vehicle.yaml"), "--name", "mine", "--road", str(DATA / "weights.yaml")], ["--road", "alpha"]),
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
def test_run_with_a_bad_car_is_one_message_before_snakemake_starts(tmp_path):
    """`python -m halfcar run` in a project folder checks the car as the pipeline would, before Snakemake starts."""
    project = copy_project(tmp_path / "project")
    (project / "my_car.yaml").write_text((DATA / "vehicle.yaml").read_text().replace("kt2: 155900.0", "kt_2: 155900.0"))
    proc = subprocess.run([sys.executable, "-m", "halfcar", "run", "my_car.yaml", "--name", "mine"], cwd=project,
                          capture_output=True, text=True, env={**os.environ, **ENV}, timeout=120)
    assert proc.returncode == 1 and proc.stdout == "", proc.stdout + proc.stderr
    keys = sorted(yaml.safe_load((DATA / "vehicle.yaml").read_text()))  # the allowed keys are the paper car's
    assert proc.stderr.splitlines() == ["halfcar run: VEHICLE 'my_car.yaml': kt_2 = 155900.0: unknown key; did you mean 'kt2'? "
                                        f"allowed keys are {keys}"]
    assert not (project / "report/runs").exists() and not (project / "data/derived").exists()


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
