"""The claims ledger: verdicts are computed, and change when their inputs change."""

import copy
import shutil

import pandas as pd
import pytest
import yaml

from conftest import DATA, snakemake
from halfcar.claims import CHECKERS, check_claims
from halfcar.params import load_weights

CLAIMS = yaml.safe_load((DATA / "claims.yaml").read_text())["claims"]


def tables_of(root):
    t = root / "report/tables"
    d = root / "data/derived"
    speed = {s: pd.read_csv(d / f"sweeps/speed_{s}.csv") for s in ("passive", "sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr")}
    return {"table4": pd.read_csv(t / "table4_passive_modes.csv"), "table5": pd.read_csv(t / "table5_passive_rms.csv"),
            "rms": pd.read_csv(t / "rms_v20.csv"), "psd": pd.read_csv(d / "spectra/psd_nominal.csv"), "speed": speed,
            "preview": pd.read_csv(d / "sweeps/preview_sa_ic_cr_la.csv"), "bump": pd.read_csv(t / "bump_peaks.csv"),
            "rho_search": pd.read_csv(t / "rho_r_search.csv"), "weights": load_weights(root / "data/paper/weights.yaml")}


@pytest.fixture(scope="module")
def tables(built_project):
    return tables_of(built_project)


def verdicts(ledger):
    return dict(zip(ledger.id, ledger.verdict))


def test_ledger_covers_every_kind_and_enough_claims(built_project):
    ledger = pd.read_csv(built_project / "report/tables/claims.csv")
    assert len(CLAIMS) >= 15 and len(ledger) >= len(CLAIMS)
    assert {c["kind"] for c in CLAIMS} == set(CHECKERS)
    assert set(ledger.verdict) <= {"reproduced", "partly", "not reproduced"}


@pytest.mark.workflow
def test_pipeline_ledger_is_recomputable(built_project, tables):
    ledger = pd.read_csv(built_project / "report/tables/claims.csv")
    again = check_claims(CLAIMS, tables)
    assert verdicts(again) == verdicts(ledger)


@pytest.mark.workflow
def test_a_changed_paper_value_changes_its_verdict(tables):
    claims = copy.deepcopy(CLAIMS)
    base = verdicts(check_claims(claims, tables))
    assert base["T5-FTD"] == "reproduced"
    next(c for c in claims if c["id"] == "T5-FTD")["paper_value"] = 0.0015
    assert verdicts(check_claims(claims, tables))["T5-FTD"] == "not reproduced"


@pytest.mark.workflow
def test_a_changed_result_changes_the_qualitative_verdicts(tables):
    changed = dict(tables)
    rms = tables["rms"].copy()
    sa = rms.system == "sa_ic"
    rms.loc[sa, "HPA_impr_pct"] = 60.0  # pretend the slow-active car beat the fully active one on ride
    changed["rms"] = rms
    base, after = verdicts(check_claims(CLAIMS, tables)), verdicts(check_claims(CLAIMS, changed))
    assert base["F5-ride@exact"] == "reproduced" and after["F5-ride@exact"] != "reproduced"
    assert all(after[k] == v for k, v in base.items() if not k.startswith(("F5-ride", "F5-marginal")))


@pytest.mark.workflow
def test_a_changed_weight_changes_the_affected_verdicts(built_project, tmp_path):
    root = tmp_path / "changed"
    shutil.copytree(built_project, root, symlinks=True)
    weights = yaml.safe_load((root / "data/paper/weights.yaml").read_text())
    weights["slow_active"]["rhoR"] = 0.01
    (root / "data/paper/weights.yaml").write_text(yaml.safe_dump(weights))
    snakemake(root, "report/tables/claims.csv", "-c2", "--quiet")
    before = verdicts(pd.read_csv(built_project / "report/tables/claims.csv"))
    after = verdicts(pd.read_csv(root / "report/tables/claims.csv"))
    assert after["A1-rhoR"] == "not reproduced"
    changed = {k for k in before if before[k] != after[k]}
    assert len(changed) >= 3
    # the passive car does not depend on the weights
    assert all(before[k] == after[k] for k in before if k.startswith(("T4-", "T5-")))
    # and `make repro`'s golden comparison names what moved, row by row
    from repro import compare_golden

    problems = compare_golden(root)
    assert problems and all("rms_v20.csv" in p or "bump_peaks.csv" in p for p in problems)
    assert any("('sa_ic', 'exact') HPA: golden" in p and "rel diff" in p for p in problems)
    assert compare_golden(built_project) == []
