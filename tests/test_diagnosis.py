"""The reading search's diagnosis (halfcar.evidence.diagnosis) on small made-up ledgers, the register's search
entries, and the study through the pipeline."""

from __future__ import annotations

import pandas as pd
import pytest
import yaml

from conftest import DATA, ROOT, snakemake
from halfcar.evidence.diagnosis import (BASE, EXPLAINED, UNEXPLAINED, Alternative, alternatives, apply, diagnose,
                                        joint_rho_r, matched_to_ledger, variant_name, variant_record, variants)
from halfcar.evidence.wording import NOT, PARTLY, REPRODUCED
from halfcar.model.params import InputError

CONFIG = yaml.safe_load((ROOT / "workflow/config.yaml").read_text())
REGISTER = yaml.safe_load((DATA / "ambiguities.yaml").read_text())
DOC = {"claims": [], "calibrations": [{"entry": "A1", "parameter": "slow_active.rhoR", "how": "", "fit": []}]}

A1 = Alternative("A1", "weights.slow_active.rhoR", 1.0)
A3 = Alternative("A3", "readings.weighted_acceleration", "a_d")
A5 = Alternative("A5", "readings.pade_order", 1)


def ledger(variant, rows):
    return [{"variant": variant, "id": rid, "verdict": v, "margin": m, "basis": "validated"} for rid, (v, m) in rows.items()]


def made_up():
    """r1 fails and only the pair fixes it (both singles move it); r2 fails and A3 fixes it but breaks r3;
    r4 fails and nothing moves it; r3 is reproduced."""
    pair = (A1, A3)
    rows = {
        BASE: {"r1": (NOT, -2.0), "r2": (PARTLY, -0.5), "r3": (REPRODUCED, 1.0), "r4": (NOT, -5.0)},
        variant_name((A1,)): {"r1": (NOT, -1.0), "r2": (PARTLY, -0.5), "r3": (REPRODUCED, 1.0), "r4": (NOT, -5.0)},
        variant_name((A3,)): {"r1": (PARTLY, -0.2), "r2": (REPRODUCED, 0.3), "r3": (NOT, -1.0), "r4": (NOT, -5.0)},
        variant_name((A5,)): {"r1": (NOT, -2.0), "r2": (PARTLY, -0.5), "r3": (REPRODUCED, 1.0), "r4": (NOT, -5.0)},
        variant_name(pair): {"r1": (REPRODUCED, 0.1), "r2": (REPRODUCED, 0.2), "r3": (NOT, -1.0), "r4": (NOT, -5.0)},
    }
    verdicts = pd.DataFrame([r for name, rs in rows.items() for r in ledger(name, rs)])
    members = pd.DataFrame([variant_record(v) for v in ((), (A1,), (A3,), (A5,), pair)])
    return verdicts, members


def test_every_failing_row_gets_a_class_and_its_readings_are_counted():
    d = diagnose(*made_up(), DOC)
    rows = d.rows.set_index("id")
    assert list(d.rows.id) == ["r1", "r2", "r3", "r4"]
    assert rows.loc["r3", "class"] == REPRODUCED
    # r1: fixed only by the pair of its two movers; 3 singles + 1 pair tried
    assert rows.loc["r1", "class"] == EXPLAINED and rows.loc["r1", "readings_tried"] == 4
    assert rows.loc["r1", "explained_by"] == "A1=slow_active.rhoR:1; A3=weighted_acceleration:a_d"
    assert rows.loc["r1", "verdict_under_best"] == REPRODUCED and rows.loc["r1", "margin_under_best"] == 0.1
    # r2: only A3 moves it, so no pair is tried for it; A3 explains it
    assert rows.loc["r2", "class"] == EXPLAINED and rows.loc["r2", "readings_tried"] == 3
    assert rows.loc["r2", "explained_by"] == "A3=weighted_acceleration:a_d" and rows.loc["r2", "best_net_rows"] == 0
    # r4: nothing moves it
    assert rows.loc["r4", "class"] == UNEXPLAINED and rows.loc["r4", "explained_by"] == "" and rows.loc["r4", "movers"] == 0
    assert rows.loc["r1", "depends_on"] == "" and rows.loc["r2", "depends_on"] == ""  # A1 alone changes no verdict


def test_a_reading_that_explains_one_row_by_breaking_another_shows_it():
    d = diagnose(*made_up(), DOC)
    e = d.effects.set_index("variant")
    a3 = e.loc[variant_name((A3,))]
    assert (a3.fixes, a3.breaks, a3.net) == ("r2", "r3", 0)
    pair = e.loc[variant_name((A1, A3))]
    assert (pair.fixes, pair.breaks, pair.net, pair.reproduced) == ("r1 r2", "r3", 1, 2)
    assert d.joint["variant"] == variant_name((A1, A3)) and d.joint["reproduced"] == 2 and d.joint["base_reproduced"] == 1


def test_variants_are_singles_and_pairs_of_two_entries():
    alts = [A1, Alternative("A1", "weights.slow_active.rhoR", 3.0), A3]
    v = variants(alts)
    assert v[0] == () and len(v) == 1 + 3 + 2  # no pair of two rho_R values
    case = apply(pytest.importorskip("halfcar.model.case").Case.from_files(DATA / "vehicle.yaml", DATA / "road.yaml", DATA / "weights.yaml"),
                 (A1, A3))
    assert case.weights["slow_active"].rhoR == 1.0 and case.readings.weighted_acceleration == "a_d"


def test_the_register_lists_what_the_search_tries():
    from halfcar.glue.studies import base_case

    tried, excluded = alternatives(REGISTER, "ambiguities.yaml", CONFIG, base_case(CONFIG))
    labels = {a.label for a in tried}
    assert "A2=driver_side:front" in labels and "A2=driver_side:eq56_literal" not in labels
    assert [a.label for a in excluded] == ["A2=driver_side:eq56_literal"]
    assert [a.text for a in excluded] == ["A2: eq 56 as printed (pitch plus d times heave)"]
    in_use = yaml.safe_load((DATA / "weights.yaml").read_text())["slow_active"]["rhoR"]
    rho = [a.value for a in tried if a.key == "slow_active.rhoR"]
    assert sorted(rho) == sorted(v for v in CONFIG["rho_r_candidates"] if v != in_use)
    for entry in REGISTER:
        assert ("search" in entry) != ("not_searched" in entry), entry["id"]


def test_a_bad_search_entry_names_the_file_entry_and_key():
    from halfcar.evidence.diagnosis import check_search

    bad = [dict(REGISTER[2], search=[{"reading": "seat_side", "value": "front", "plausible": True, "why": ""}])]
    with pytest.raises(InputError) as info:
        check_search(bad, "my_register.yaml", CONFIG)
    assert info.value.source == "my_register.yaml" and info.value.key == f"{bad[0]['id']}.search[0].reading"


def test_a_stale_diagnosis_is_not_carried_over():
    snapshot = pd.DataFrame([{"id": "r1", "verdict": NOT, "class": EXPLAINED, "explained_by": "A3 x = 1"},
                             {"id": "r2", "verdict": NOT, "class": UNEXPLAINED, "explained_by": ""}])
    today = pd.DataFrame([{"id": "r1", "verdict": NOT, "margin": -1.0, "basis": "validated"},
                          {"id": "r2", "verdict": PARTLY, "margin": -0.1, "basis": "validated"},
                          {"id": "r3", "verdict": REPRODUCED, "margin": 1.0, "basis": "validated"},
                          {"id": "r4", "verdict": NOT, "margin": -1.0, "basis": "calibrated"}])
    m = matched_to_ledger(snapshot, today).set_index("id")
    assert list(m.index) == ["r1", "r2", "r3"]
    assert m.loc["r1", "class"] == EXPLAINED and m.loc["r2", "class"] == "not diagnosed" and m.loc["r3", "class"] == REPRODUCED


def test_one_rho_r_for_two_groups():
    profile = pd.DataFrame([
        {"id": "f@exact", "claim": "f", "mode": "exact", "rhoR": 0.1, "verdict": REPRODUCED},
        {"id": "f@exact", "claim": "f", "mode": "exact", "rhoR": 1.0, "verdict": REPRODUCED},
        {"id": "h@exact", "claim": "h", "mode": "exact", "rhoR": 0.1, "verdict": NOT},
        {"id": "h@exact", "claim": "h", "mode": "exact", "rhoR": 1.0, "verdict": REPRODUCED},
    ])
    j = joint_rho_r(profile, {"fit": ["f"], "held out": ["h"]}).set_index("group")
    assert j.loc["fit", "rhoR_all_reproduced"] == "0.1 1" and j.loc["fit and held out", "rhoR_all_reproduced"] == "1"


@pytest.mark.workflow
def test_the_reading_search_runs_as_a_study(tmp_path):
    """`snakemake study_readings_smoke`: two entries alone and as a pair, through the studies machinery."""
    from conftest import copy_project

    project = copy_project(tmp_path / "project")
    snakemake(project, "-c2", "study_readings_smoke")
    out = project / "report/studies/readings_smoke"
    variants_table = pd.read_csv(out / "variants.csv")
    assert list(variants_table["size"]) == [0, 1, 1, 2] and (variants_table.status == "ok").all()
    # Recounted here from the long verdict table: each variant's counts on the validated rows and what it fixes and
    # breaks against the base; each failing row explained exactly when a variant reproduces it (with these two
    # entries no pair reproduces a row its parts do not).
    verdicts = pd.read_csv(out / "verdicts.csv")
    validated = verdicts[verdicts.basis == "validated"].pivot(index="id", columns="variant", values="verdict")
    base_ok = validated["base"] == REPRODUCED
    effects = pd.read_csv(out / "diagnosis_readings.csv").set_index("variant")
    for name in variants_table.variant:
        ok = validated[name] == REPRODUCED
        assert effects.loc[name, ["reproduced", "partly", "not_reproduced"]].tolist() == \
            [int(ok.sum()), int((validated[name] == "partly").sum()), int((validated[name] == "not reproduced").sum())], name
        assert (effects.loc[name, "fixes_n"], effects.loc[name, "breaks_n"]) == (int((ok & ~base_ok).sum()), int((base_ok & ~ok).sum()))
        assert effects.loc[name, "net"] == effects.loc[name, "fixes_n"] - effects.loc[name, "breaks_n"]
    diagnosis = pd.read_csv(out / "diagnosis.csv").set_index("id")
    assert set(diagnosis.index) == set(validated.index) and len(diagnosis) == len(validated)
    assert (diagnosis.verdict == validated.loc[diagnosis.index, "base"]).all()
    explained = (validated.drop(columns="base") == REPRODUCED).any(axis=1) & ~base_ok
    expected = pd.Series(UNEXPLAINED, index=validated.index).where(~explained, EXPLAINED).where(~base_ok, REPRODUCED)
    assert (diagnosis["class"] == expected.loc[diagnosis.index]).all()
    assert "reading search" in (out / "report.md").read_text()
