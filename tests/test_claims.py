"""The claims ledger: rules before results, calibration apart from validation, whole sentences, computed verdicts."""

import copy
import shutil

import pandas as pd
import pytest
import yaml

from conftest import DATA, snakemake
from halfcar.evidence.calibration import best
from halfcar.evidence.claims import CHECKERS, CLAIM_COLUMNS, Tables, check_claims, verdict_counts
from halfcar.evidence.claims_file import KINDS, check_document
from halfcar.evidence.wording import NOT, PARTLY, REPRODUCED, judge_cases, judge_value, load_rules
from halfcar.params import InputError
from halfcar.systems import load_systems

DOCUMENT = yaml.safe_load((DATA / "claims.yaml").read_text())
RULES = load_rules(DATA / "wording_rules.yaml")


def tables_of(root):
    t = root / "report/tables"
    d = root / "data/derived"
    return Tables.from_files(load_systems(), t / "table4_passive_modes.csv", t / "table5_passive_rms.csv", t / "rms_v20.csv",
                             d / "spectra/psd_v20.csv", sorted((d / "sweeps").glob("speed_*.csv")),
                             sorted((d / "sweeps").glob("preview_*.csv")), t / "bump_peaks.csv")


@pytest.fixture(scope="module")
def ledger(built_project):
    return pd.read_csv(built_project / "report/tables/claims.csv")


def verdicts(df):
    return dict(zip(df.id, df.verdict))


# --- the rules themselves ------------------------------------------------------------------------------

def test_every_rule_is_written_down_with_its_reason():
    assert set(RULES.params) == {"printed_value", "about", "up_to", "in_range", "more_than", "significant", "negligible",
                                 "comparable", "marginally_greater", "better_than", "better_than_all", "limited_to", "mainly",
                                 "frequency_range", "peak_count"}
    raw = yaml.safe_load((DATA / "wording_rules.yaml").read_text())
    assert all(entry["reason"].strip() for entry in raw["rules"].values())


@pytest.mark.parametrize("rule,value,paper,expected,margin", [
    ("about", 12.0, 11.0, REPRODUCED, 1.2),          # band +-2.2
    ("about", 14.0, 11.0, PARTLY, -0.8),             # within twice the band
    ("about", 16.0, 11.0, NOT, -2.8),
    ("about", 0.5, 0.0, REPRODUCED, 0.5),            # the floor of one unit near zero
    ("more_than", 7.5, 7.0, REPRODUCED, 0.5),
    ("more_than", 4.0, 7.0, PARTLY, -3.0),           # half the threshold
    ("more_than", 0.04, 7.0, NOT, -6.96),            # a right sign is not enough
    ("in_range", 11.0, (7.0, 10.0), PARTLY, -1.0),   # the range widened by half its width each side
    ("in_range", 12.0, (7.0, 10.0), NOT, -2.0),
    ("printed_value", 0.0124, 0.0125, REPRODUCED, 0.00015),
])
def test_rule_examples(rule, value, paper, expected, margin):
    verdict, m, _, _ = judge_value(RULES, rule, value, paper)
    assert verdict == expected and m == pytest.approx(margin)


def test_partly_has_one_meaning_for_cases():
    j = judge_cases(RULES, "better_than", [("a", 5.0), ("b", 5.0), ("c", -5.0), ("d", -5.0)])
    assert j.verdict == PARTLY and j.holding == "2/4"  # at least half hold as stated
    j = judge_cases(RULES, "better_than", [("a", 5.0), ("b", -5.0), ("c", -5.0)])
    assert j.verdict == NOT
    j = judge_cases(RULES, "better_than", [("a", 5.0), ("b", 1.5)])  # the tie threshold halved
    assert j.verdict == PARTLY and j.margin == pytest.approx(-0.5)


def test_a_tie_is_not_an_order():
    assert judge_value(RULES, "better_than", 1.9)[0] != REPRODUCED
    assert judge_value(RULES, "better_than", 2.1)[0] == REPRODUCED


# --- the claims file -------------------------------------------------------------------------------------

def test_claims_name_known_kinds_and_rules():
    check_document(DOCUMENT, RULES, load_systems(), "claims.yaml")
    assert {c["kind"] for c in DOCUMENT["claims"]} == set(CHECKERS) == set(KINDS)
    assert "A1-rhoR" not in {c["id"] for c in DOCUMENT["claims"]}
    assert not any("tolerance" in c for c in DOCUMENT["claims"])  # tolerances come from the rules only


def test_a_claim_without_a_rule_is_refused_naming_the_file_the_claim_and_the_key():
    doc = copy.deepcopy(DOCUMENT)
    del doc["claims"][3]["rule"]
    with pytest.raises(InputError) as info:
        check_document(doc, RULES, load_systems(), "my_claims.yaml")
    assert info.value.source == "my_claims.yaml" and info.value.key == f"{doc['claims'][3]['id']}.rule"


def test_a_rules_file_with_an_unknown_key_is_refused(tmp_path):
    raw = yaml.safe_load((DATA / "wording_rules.yaml").read_text())
    raw["rules"]["about"]["tolerance"] = 0.3
    path = tmp_path / "rules.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(InputError) as info:
        load_rules(path)
    assert info.value.key == "rules.about.tolerance" and str(path) in str(info.value)


# --- the pipeline's ledger ---------------------------------------------------------------------------------

@pytest.mark.workflow
def test_ledger_columns_modes_and_bases(ledger):
    assert list(ledger.columns) == CLAIM_COLUMNS
    modes = {i.split("@")[1] for i in ledger.id if "@" in i}
    assert modes == {"paper", "pade", "exact"}
    assert not ledger.id.str.startswith("A1-rhoR").any()
    assert set(ledger.basis) == {"calibrated", "validated"}
    calibrated = {i.split("@")[0] for i in ledger[ledger.basis == "calibrated"].id}
    assert calibrated == set(DOCUMENT["calibration"]["fit"])
    assert ledger.margin.notna().all()


@pytest.mark.workflow
def test_report_headline_counts_validated_rows_only(built_project, ledger):
    text = (built_project / "report/report.md").read_text()
    counts = verdict_counts(ledger, "validated")
    n = int((ledger.basis == "validated").sum())
    assert f"{n} validated rows:\n{counts['reproduced']} reproduced, {counts['partly']} partly,\n{counts['not reproduced']} not reproduced" in text


@pytest.mark.workflow
@pytest.mark.parametrize("cid,criteria", [("F5-handling", ("FTD", "RTD")), ("F5-packaging", ("FSD", "RSD"))])
def test_fig5_statements_are_tested_over_every_pair(built_project, ledger, cid, criteria):
    """Recompute over every SA/FA pair of Fig 5 (matched by preview configuration) from rms_v20.csv."""
    rms = pd.read_csv(built_project / "report/tables/rms_v20.csv").set_index(["system", "mode"])
    systems = load_systems()
    fig5 = [s for s in systems.values() if "fig5" in s.figures]
    pairs = [(sa.id, fa.id) for sa in fig5 if sa.plant == "slow_active" for fa in fig5
             if fa.plant == "fully_active" and (fa.wheelbase, fa.look_ahead) == (sa.wheelbase, sa.look_ahead)]
    assert len(pairs) == 3
    for mode in ("paper", "pade", "exact"):
        holds = [100 * (1 - rms.loc[(sa, mode), c] / rms.loc[(fa, mode), c]) > RULES.tie_pct for sa, fa in pairs for c in criteria]
        expected = REPRODUCED if all(holds) else PARTLY if 2 * sum(holds) >= len(holds) else NOT
        row = ledger.set_index("id").loc[f"{cid}@{mode}"]
        assert row.verdict == expected and row.cases == f"{sum(holds)}/{len(holds)}", mode


@pytest.mark.workflow
def test_ledger_is_recomputable_from_the_tables(built_project, ledger):
    again = check_claims(DOCUMENT, tables_of(built_project), RULES)
    assert verdicts(again) == verdicts(ledger)


@pytest.mark.workflow
def test_weights_in_use_are_the_calibration_s_best(built_project):
    search = pd.read_csv(built_project / "report/tables/rho_r_search.csv")
    weights = yaml.safe_load((DATA / "weights.yaml").read_text())
    assert best(search, "fit") == weights["slow_active"]["rhoR"]
    check = pd.read_csv(built_project / "report/tables/calibration_check.csv")
    assert set(check.fitted_on) == {"fit", "held_out"} and set(check.role) == {"fitted", "predicted"}


@pytest.mark.workflow
def test_a_changed_paper_value_changes_its_verdict(built_project):
    doc = copy.deepcopy(DOCUMENT)
    base = verdicts(check_claims(doc, tables_of(built_project), RULES))
    assert base["T5-FTD"] == REPRODUCED
    next(c for c in doc["claims"] if c["id"] == "T5-FTD")["paper_value"] = 0.0015
    assert verdicts(check_claims(doc, tables_of(built_project), RULES))["T5-FTD"] == NOT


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
    changed = {k for k in before if before[k] != after[k]}
    assert len(changed) >= 3
    assert all(before[k] == after[k] for k in before if k.startswith(("T4-", "T5-")))  # the passive car has no weights
    from repro import compare_golden

    problems = compare_golden(root)
    assert problems and all("rms_v20.csv" in p or "bump_peaks.csv" in p for p in problems)
    assert any("('sa_ic', 'exact') HPA: golden" in p and "rel diff" in p for p in problems)
    assert compare_golden(built_project) == []
