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
    return [{"variant": variant, "id": rid, "verdict": v, "margin": m, "basis": "calibrated" if rid.startswith("c") else "validated"}
            for rid, (v, m) in rows.items()]


def made_up(calibrated_row_breaks: bool = False):
    """r1 fails and only the pair with the calibration A1 fixes it; r2 fails and A3 fixes it but breaks r3; r4 fails
    and nothing moves it; r3 is reproduced; c1 is a calibrated row, reproduced, which A3 breaks if asked."""
    pair = (A1, A3)
    c1_under_a3 = (NOT, -1.0) if calibrated_row_breaks else (REPRODUCED, 1.0)
    rows = {
        BASE: {"r1": (NOT, -2.0), "r2": (PARTLY, -0.5), "r3": (REPRODUCED, 1.0), "r4": (NOT, -5.0), "c1": (REPRODUCED, 1.0)},
        variant_name((A1,)): {"r1": (NOT, -1.0), "r2": (PARTLY, -0.5), "r3": (REPRODUCED, 1.0), "r4": (NOT, -5.0), "c1": (REPRODUCED, 1.0)},
        variant_name((A3,)): {"r1": (PARTLY, -0.2), "r2": (REPRODUCED, 0.3), "r3": (NOT, -1.0), "r4": (NOT, -5.0), "c1": c1_under_a3},
        variant_name((A5,)): {"r1": (NOT, -2.0), "r2": (PARTLY, -0.5), "r3": (REPRODUCED, 1.0), "r4": (NOT, -5.0), "c1": (REPRODUCED, 1.0)},
        variant_name(pair): {"r1": (REPRODUCED, 0.1), "r2": (REPRODUCED, 0.2), "r3": (NOT, -1.0), "r4": (NOT, -5.0), "c1": (REPRODUCED, 1.0)},
    }
    verdicts = pd.DataFrame([r for name, rs in rows.items() for r in ledger(name, rs)])
    members = pd.DataFrame([variant_record(v) for v in ((), (A1,), (A3,), (A5,), pair)])
    return verdicts, members


def test_a_calibration_explains_nothing_and_a_reading_explains_only_without_making_the_ledger_worse():
    d = diagnose(*made_up(), DOC)
    rows = d.rows.set_index("id")
    assert list(d.rows.id) == ["r1", "r2", "r3", "r4"]  # the validated rows; c1 is calibrated
    assert d.tried == 2 and (rows.readings_tried == 2).all()  # A3 and A5: A1 and its pair only profile the calibration
    # r1: only the pair with the calibration reproduces it: unexplained, and no eligible reading passes it
    assert rows.loc["r1", "class"] == UNEXPLAINED and rows.loc["r1", "passes_under"] == "" and rows.loc["r1", "explained_by"] == ""
    # r2: A3 reproduces it and breaks r3: net 0, enough
    assert rows.loc["r2", "class"] == EXPLAINED and rows.loc["r2", "explained_by"] == "A3=weighted_acceleration:a_d"
    assert rows.loc["r2", "best_net_rows"] == 0 and rows.loc["r2", "passes_under"] == "A3=weighted_acceleration:a_d"
    # r3 is reproduced but fragile: A3 turns it
    assert rows.loc["r3", "class"] == REPRODUCED and rows.loc["r3", "flips_under"] == "A3=weighted_acceleration:a_d"
    assert rows.loc["r4", "class"] == UNEXPLAINED and rows.loc["r4", "movers"] == 0


def test_a_reading_that_breaks_a_calibrated_row_makes_the_ledger_worse():
    """The net effect counts every row, the calibrated ones included: A3 now also breaks c1 (net -1), so it no longer
    explains r2, although it still reproduces it."""
    d = diagnose(*made_up(calibrated_row_breaks=True), DOC)
    rows = d.rows.set_index("id")
    e = d.effects.set_index("variant")
    a3 = e.loc[variant_name((A3,))]
    assert (a3.fixes, a3.breaks, a3.net, bool(a3.eligible)) == ("r2", "c1 r3", -1, True)
    assert rows.loc["r2", "class"] == UNEXPLAINED and rows.loc["r2", "passes_under"] == "A3=weighted_acceleration:a_d"
    assert not bool(e.loc[variant_name((A1,))].eligible) and not bool(e.loc[variant_name((A1, A3))].eligible)


def test_the_best_joint_reading_is_an_eligible_one():
    d = diagnose(*made_up(), DOC)
    e = d.effects.set_index("variant")
    pair = e.loc[variant_name((A1, A3))]
    assert (pair.fixes, pair.breaks, pair.net, pair.reproduced) == ("r1 r2", "r3", 1, 2)  # the best rows, but a calibration's
    assert d.joint["variant"] in (BASE, variant_name((A3,)), variant_name((A5,)))
    assert d.joint["statements_reproduced"] == int(e.loc[d.joint["variant"], "statements_reproduced"])


def test_variants_are_singles_and_pairs_of_two_entries_none_of_a_calibration():
    alts = [A1, Alternative("A1", "weights.slow_active.rhoR", 3.0), A3, A5]
    v = variants(alts, {"A1"})
    assert v[0] == () and len(v) == 1 + 4 + 1  # the singles, and only the pair A3, A5
    assert variants(alts)[5:] == [(A1, A3), (A1, A5), (alts[1], A3), (alts[1], A5), (A3, A5)]  # without calibrations: every pair
    case = apply(pytest.importorskip("halfcar.model.case").Case.from_files(DATA / "vehicle.yaml", DATA / "road.yaml", DATA / "weights.yaml"),
                 (A1, A3))
    assert case.weights["slow_active"].rhoR == 1.0 and case.readings.weighted_acceleration == "a_d"


def test_the_register_lists_what_the_search_tries():
    from halfcar.glue.studies import base_case

    tried, excluded = alternatives(REGISTER, "ambiguities.yaml", CONFIG, base_case(CONFIG))
    labels = {a.label for a in tried}
    assert "A2=driver_side:front" in labels and "A2=driver_side:eq56_literal" not in labels
    # reviewed against the text: the first-order Padé model, the actuator stroke and a fully active rho_1 contradict it
    assert [a.label for a in excluded] == ["A2=driver_side:eq56_literal", "A5=pade_order:1", "A6=integral_signal:actuator_stroke",
                                           "A8=fully_active.rho1:0.0075"]
    assert all("contradicted by the text" in a.why for a in excluded[1:])
    assert excluded[0].text == "A2: eq 56 as printed (pitch plus d times heave)"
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
    # Recounted here from the long verdict table: each variant's counts on the validated rows, and what it fixes and
    # breaks against the base over every row (the calibrated ones included); each failing row explained exactly when
    # an eligible variant of net effect >= 0 reproduces it (with these two entries no pair reproduces a row its
    # parts do not).
    verdicts = pd.read_csv(out / "verdicts.csv")
    every = verdicts.pivot(index="id", columns="variant", values="verdict")
    validated = every.loc[verdicts[(verdicts.variant == "base") & (verdicts.basis == "validated")].id]
    effects = pd.read_csv(out / "diagnosis_readings.csv").set_index("variant")
    for name in variants_table.variant:
        ok, base_ok = validated[name] == REPRODUCED, validated["base"] == REPRODUCED
        assert effects.loc[name, ["reproduced", "partly", "not_reproduced"]].tolist() == \
            [int(ok.sum()), int((validated[name] == PARTLY).sum()), int((validated[name] == NOT).sum())], name
        ok_all, base_all = every[name] == REPRODUCED, every["base"] == REPRODUCED
        assert (effects.loc[name, "fixes_n"], effects.loc[name, "breaks_n"]) == (int((ok_all & ~base_all).sum()),
                                                                               int((base_all & ~ok_all).sum()))
        assert effects.loc[name, "net"] == effects.loc[name, "fixes_n"] - effects.loc[name, "breaks_n"]
    diagnosis = pd.read_csv(out / "diagnosis.csv").set_index("id")
    assert list(diagnosis.index) == list(validated.index)
    assert (diagnosis.verdict == validated["base"]).all()
    assert (diagnosis.readings_tried == int(effects.drop(index=BASE).eligible.sum())).all()
    harmless = [n for n in effects.index if n != BASE and effects.loc[n, "eligible"] and effects.loc[n, "net"] >= 0]
    base_ok = validated["base"] == REPRODUCED
    explained = (validated[harmless] == REPRODUCED).any(axis=1) & ~base_ok
    expected = pd.Series(UNEXPLAINED, index=validated.index).where(~explained, EXPLAINED).where(~base_ok, REPRODUCED)
    assert (diagnosis["class"] == expected).all()
    with open(out / "rho_r_profile.png", "rb") as png:
        assert png.read(8) == b"\x89PNG\r\n\x1a\n"
    assert "reading search" in (out / "report.md").read_text()
