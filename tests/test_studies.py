"""Studies: populations of cars, their checks, the per-car evaluation and the study pipeline."""

from __future__ import annotations

from dataclasses import asdict

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import DATA, ROOT, copy_project, snakemake
from halfcar.model.case import frequency_grid
from halfcar.evidence.robustness import evaluate_cars, robustness
from halfcar.evidence.wording import load_rules
from halfcar.glue.dag import Plan
from halfcar.glue.studies import chunk, load_study
from halfcar.model.params import InputError, load_bump, load_vehicle
from halfcar.model.population import TABLE1
from halfcar.model.case import RunSettings

CONFIG = yaml.safe_load((ROOT / "workflow/config.yaml").read_text())
VEHICLE = DATA / "vehicle.yaml"
SMOKE = yaml.safe_load((ROOT / "data/studies/smoke.yaml").read_text())


def dump(data) -> str:
    return yaml.safe_dump(data, sort_keys=False)  # the order of cases is the order of the population


def test_the_shipped_studies():
    smoke = load_study(ROOT / "data/studies/smoke.yaml", CONFIG)
    assert len(smoke["cars"]) == 20 and smoke["chunks"] == 2
    assert sum(len(chunk(smoke, i)) for i in range(smoke["chunks"])) == 20
    big = load_study(ROOT / "data/studies/table1_pm10.yaml", CONFIG)
    assert len(big["cars"]) == 1000
    base = asdict(load_vehicle(VEHICLE))
    factors = np.array([[values[k] / base[k] for k in TABLE1] for _, values in big["cars"]])
    assert factors.min() >= 0.9 and factors.max() <= 1.1  # every Table 1 parameter within +-10 %
    assert factors.min() < 0.91 and factors.max() > 1.09  # and the whole range is used
    assert np.abs(np.corrcoef(factors.T) - np.eye(len(TABLE1))).max() < 0.1  # drawn independently
    again = load_study(ROOT / "data/studies/table1_pm10.yaml", CONFIG)
    assert again["cars"] == big["cars"]  # the seed fixes the population


def test_grid_and_cases_populations(tmp_path):
    grid = tmp_path / "grid.yaml"
    grid.write_text(dump({"population": {"kind": "grid", "parameters": {"m": [450.0, 600.0], "k1": [15000.0, 20000.0, 25000.0]}},
                                    "rho_r": "fixed", "chunk_size": 4, "n_freq": 400}))
    study = load_study(grid, CONFIG)
    assert len(study["cars"]) == 6 and study["chunks"] == 2
    assert {(v["m"], v["k1"]) for _, v in study["cars"]} == {(m, k) for m in (450.0, 600.0) for k in (15000.0, 20000.0, 25000.0)}
    cases = tmp_path / "cases.yaml"
    cases.write_text(dump({"population": {"kind": "cases", "cases": {"loaded": {"m": 700.0}, "empty": {}}},
                                     "rho_r": "recalibrate", "chunk_size": 1, "n_freq": 400}))
    study = load_study(cases, CONFIG)
    assert [name for name, _ in study["cars"]] == ["loaded", "empty"] and study["cars"][0][1]["m"] == 700.0
    assert study["cars"][1][1] == asdict(load_vehicle(VEHICLE))


def _changed(**changes):
    data = yaml.safe_load((ROOT / "data/studies/smoke.yaml").read_text())
    for key, value in changes.items():
        where = data
        *path, last = key.split(".")
        for part in path:
            where = where[part]
        where[last] = value
    return data


@pytest.mark.parametrize("data,key,value", [
    (_changed(**{"population.parameters": ["m", "mass"]}), "population.parameters", "mass"),
    (_changed(**{"population.spread": 1.5}), "population.spread", 1.5),
    (_changed(chunk_size=0), "chunk_size", 0),
    (_changed(**{"population.n": 0}), "population.n", 0),
    ({"population": {"kind": "cases", "cases": {}}, "rho_r": "fixed", "chunk_size": 1, "n_freq": 400}, "population.cases", {}),
    ({"population": {"kind": "grid", "parameters": {"m": [-1.0, 500.0]}}, "rho_r": "fixed", "chunk_size": 1, "n_freq": 400},
     "population.parameters.m", -1.0),
    (_changed(rho_r="per_car"), "rho_r", "per_car"),
    (_changed(colour="red"), "colour", "red"),
], ids=["unknown parameter", "spread makes a mass negative", "chunk size 0", "no cars", "no cases", "negative grid mass",
        "unknown rho_r", "unknown key"])
def test_a_bad_study_names_the_file_key_and_value(tmp_path, data, key, value):
    path = tmp_path / "bad.yaml"
    path.write_text(dump(data))
    with pytest.raises(InputError) as info:
        load_study(path, CONFIG)
    assert info.value.source == str(path) and info.value.key == key and info.value.value == value, str(info.value)
    assert str(path) in str(info.value) and key in str(info.value)


@pytest.mark.workflow
def test_a_bad_study_stops_the_pipeline_before_any_job(tmp_path):
    project = copy_project(tmp_path / "project")
    (project / "data/studies/bad.yaml").write_text(dump(_changed(chunk_size=0)))
    proc = snakemake(project, "-c1", "study_smoke", check=False)
    assert proc.returncode != 0
    assert "data/studies/bad.yaml: chunk_size = 0" in proc.stdout + proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr and proc.returncode == 1
    assert not (project / "data/derived").exists() and not (project / "report/studies").exists()


def _evaluate(cases, progress=None):
    plan = Plan(CONFIG, str(ROOT / "workflow/figures.yaml"))
    settings = RunSettings.from_config(CONFIG)
    return evaluate_cars(cases, load_bump(DATA / "bump.yaml"), settings, plan.systems,
                         yaml.safe_load((DATA / "claims.yaml").read_text()), load_rules(DATA / "wording_rules.yaml"),
                         progress=progress)


def test_a_failing_car_is_reported_and_the_others_go_on(case):
    unsolvable = case.with_weight("slow_active", rhoR=1e-30)  # no stabilising LQR solution (the preflight's case)
    cheap = case.replace(omega=frequency_grid(tuple(CONFIG["band_hz"]), 400))
    reported = []
    verdicts, cars = _evaluate([("bad", unsolvable.replace(omega=cheap.omega)), ("paper", cheap)],
                               progress=lambda *args: reported.append(args))
    assert reported == [(1, 2, "bad", "failed"), (2, 2, "paper", "ok")]  # after each car, failed or not
    assert list(cars.car) == ["bad", "paper"] and list(cars.status) == ["failed", "ok"]
    assert cars.reason[0] and "Error" in cars.reason[0]
    assert set(verdicts.car) == {"paper"}
    table = robustness(verdicts)
    assert (table.n == 1).all() and {"id", "n", "holds", "fraction", "rule"} <= set(table.columns)


@pytest.mark.workflow
def test_the_paper_car_in_a_study_gets_the_ledger_verdicts(built_project, case):
    """The same checker code: evaluated as a study car, the paper's car gets the pipeline ledger's verdicts."""
    verdicts, cars = _evaluate([("paper", case.replace(omega=frequency_grid(tuple(CONFIG["band_hz"]), CONFIG["n_freq"])))])
    assert list(cars.status) == ["ok"]
    ledger = pd.read_csv(built_project / "report/tables/claims.csv").set_index("id")
    ours = verdicts.set_index("id")
    assert set(ours.index) == set(ledger.index)
    assert (ours.verdict == ledger.loc[ours.index, "verdict"]).all()
    assert np.allclose(ours.margin, ledger.loc[ours.index, "margin"], rtol=1e-6, atol=1e-9, equal_nan=True)


@pytest.mark.workflow
def test_study_smoke_from_the_pipeline(built_project, tmp_path):
    """`snakemake study_smoke`: a row for every validated ledger claim, each with n = the study size, and its report."""
    import shutil

    project = tmp_path / "study"
    shutil.copytree(built_project, project, symlinks=True)
    snakemake(project, "-c2", "study_smoke")
    out = project / "report/studies/smoke"
    table = pd.read_csv(out / "claims_robustness.csv")
    ledger = pd.read_csv(built_project / "report/tables/claims.csv")
    validated = ledger[ledger.basis == "validated"].id.tolist()
    assert table.id.tolist() == validated
    assert (table.n == SMOKE["population"]["n"]).all()
    # recounted from the chunks' verdicts, car by car: the cars for which each validated row is reproduced
    chunks = pd.concat([pd.read_csv(p) for p in sorted((project / "data/derived/studies/smoke").glob("chunk_*_verdicts.csv"))])
    assert chunks.car.nunique() == SMOKE["population"]["n"] and len(chunks) == SMOKE["population"]["n"] * len(ledger)
    recount = chunks[chunks.basis == "validated"].groupby("id").verdict.apply(lambda v: int((v == "reproduced").sum()))
    assert table.set_index("id").holds.to_dict() == recount.to_dict() and np.allclose(table.fraction, table.holds / table.n)
    z = 1.959963984540054  # the Wilson score interval at 95 %, by its formula
    p, n = table.fraction, table.n
    centre, half = (p + z * z / (2 * n)) / (1 + z * z / n), z / (1 + z * z / n) * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    assert np.allclose(table.ci_low, centre - half, atol=1e-9) and np.allclose(table.ci_high, centre + half, atol=1e-9)
    cars = pd.read_csv(out / "cars.csv")
    assert len(cars) == SMOKE["population"]["n"] and (cars.status == "ok").all()
    assert {p.name for p in out.iterdir()} >= {"distributions.csv", "convergence.csv", "fractions.png", "fractions.pdf", "report.md",
                                               "provenance.json"}
    assert "smoke.yaml" in (out / "report.md").read_text()
