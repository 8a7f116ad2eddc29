"""The claims ledger: rules before results, calibration apart from validation, whole sentences, computed verdicts."""

import copy
import shutil

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import DATA, snakemake
from halfcar.model.case import Case
from halfcar.evidence.calibration import best
from halfcar.evidence.diagnosis import slow_active_claims
from halfcar.evidence.robustness import evaluate_car
from halfcar.model.params import load_bump
from halfcar.model.case import RunSettings
from support import ledger_check
from halfcar.evidence.claims import CHECKERS, CLAIM_COLUMNS, Tables, check_claims
from halfcar.evidence.claims_file import KINDS, check_document
from halfcar.evidence.claims import frequency_range_case
from halfcar.evidence.claims import check_peak_count, relation_holds
from halfcar.evidence.wording import NOT, PARTLY, REPRODUCED, combine, judge_cases, judge_value, load_rules
from halfcar.model.params import InputError
from halfcar.model.systems import load_systems

DOCUMENT = yaml.safe_load((DATA / "claims.yaml").read_text())
RULES = load_rules(DATA / "wording_rules.yaml")


def tables_of(root):
    t = root / "report/tables"
    d = root / "data/derived"
    return Tables.from_files(load_systems(), t / "table4_passive_modes.csv", t / "table5_passive_rms.csv", t / "rms_v20.csv",
                             d / "spectra/psd_v20.npz", sorted((d / "sweeps").glob("speed_*.csv")),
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
    """As the rules file says: partly when the half-as-demanding test passes in every case, never because
    half of the cases pass as stated."""
    j = judge_cases(RULES, "better_than", [("a", 5.0), ("b", 5.0), ("c", -5.0), ("d", -5.0)])
    assert j.verdict == NOT and j.holding == "2 of 4"
    assert j.deciding().label in ("c", "d") and "needed more than 2 %" in j.deciding().need
    j = judge_cases(RULES, "better_than", [("a", 5.0), ("b", 1.5)])  # the tie threshold halved
    assert j.verdict == PARTLY and j.margin == pytest.approx(-0.5) and j.holding == "1 of 2"
    j = judge_cases(RULES, "better_than", [("a", 5.0), ("b", 0.5)])
    assert j.verdict == NOT


def test_a_frequency_range_is_one_test_of_coverage_and_edges():
    """The coverage of the band and its stated edges are one case (the rule's test): an edge far off makes the
    case fail, however well the band is covered."""
    f = np.geomspace(0.1, 30.0, 2000)
    below = lambda lo, hi: ((f >= lo) & (f <= hi)).astype(float) * -0.5 + 1.0  # noqa: E731  (ratio < 1 inside [lo, hi])
    band = (0.6, 2.0)
    right = frequency_range_case("S", f, below(0.6, 2.0) < 1, band, True, (0.1, 30.0), RULES)
    assert right.verdict == REPRODUCED and len(right.parts) == 3
    far = frequency_range_case("S", f, below(0.1, 2.0) < 1, band, True, (0.1, 30.0), RULES)  # the 0.6 Hz edge at 0.1 Hz
    assert far.verdict == NOT and [p.verdict for p in far.parts] == [REPRODUCED, NOT, REPRODUCED]
    assert combine([far])[0] == NOT and far.deciding().label == "S edge 0.6 Hz" and far.deciding().value == pytest.approx(0.1)
    near = frequency_range_case("S", f, below(0.35, 2.0) < 1, band, True, (0.1, 30.0), RULES)  # factor 1.7: within 1.5^2
    assert near.verdict == PARTLY


def test_the_rules_apply_their_latest_revision_and_know_the_one_before():
    raw = yaml.safe_load((DATA / "wording_rules.yaml").read_text())
    assert RULES.revision == raw["history"][-1]["revision"] == 3 and RULES.previous().revision == 2
    assert RULES.plots_as_read and not RULES.previous().plots_as_read
    assert RULES.visibility_pct() == RULES["negligible"]["tolerance_pct"] == 2.0
    assert RULES.visibility_pct(significant=True) == RULES["significant"]["threshold_pct"] == 5.0
    assert RULES.previous().visibility_pct() == 0.0 == RULES.previous().visibility_pct(significant=True)
    assert raw["history"][-1]["why"].strip() and raw["history"][-1]["known"].strip()


def test_a_revision_number_out_of_order_is_refused(tmp_path):
    raw = yaml.safe_load((DATA / "wording_rules.yaml").read_text())
    raw["history"][-1]["revision"] = 5
    path = tmp_path / "rules.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(InputError) as info:
        load_rules(path)
    assert info.value.key == "history[2].revision" and info.value.value == 5


def test_the_visible_relation_ignores_a_difference_thinner_than_a_line():
    """Revision 3: 'below' holds where the amplitude spectra differ by more than the negligible tolerance (2 %), or
    the significant threshold (5 %) where the sentence says significant; revision 2 took any difference."""
    ratio = np.array([0.997, 0.99, 0.95, 0.90, 1.003]) ** 2  # PSD ratios of these amplitude ratios
    assert list(relation_holds(ratio, "below", RULES, "x", RULES.visibility_pct())) == [False, False, True, True, False]
    assert list(relation_holds(ratio, "below", RULES, "x", RULES.visibility_pct(True))) == [False, False, False, True, False]
    assert list(relation_holds(ratio, "below", RULES, "x", RULES.previous().visibility_pct())) == [True, True, True, True, False]
    assert list(relation_holds(1 / ratio, "above", RULES, "x", RULES.visibility_pct())) == [False, False, True, True, False]


def _peak_tables(f, spectra):
    """Tables holding only PSDs (``spectra``: system -> HPA PSD on ``f``), for the peak-count checker."""
    systems = load_systems()
    rows = [{"system": sid, "mode": "paper", "f_hz": x, **{c: 1.0 for c in ("FTD", "RTD", "FSD", "RSD")}, "HPA": y}
            for sid, psd in spectra.items() for x, y in zip(f, psd)]
    return Tables.from_frames(systems, psd=pd.DataFrame(rows))


def test_peaks_are_counted_over_the_analysis_band_and_dominance_is_read_off_the_whole_plot():
    """Revision 3: a claim's window no longer hides a peak (revision 2 counted in the claim's band only); peaks_in
    counts only the peaks where the sentence places them; dominant needs the counted peak to be the highest point."""
    f = np.geomspace(0.1, 30.0, 3000)
    bump = lambda fc, height, width: height * np.exp(-0.5 * (np.log(f / fc) / width) ** 2)  # noqa: E731
    low_and_high = 1e-3 * (1.0 + bump(1.5, 30.0, 0.15) + bump(9.0, 300.0, 0.1))  # a peak at 1.5 Hz, a higher one at 9 Hz
    tables = _peak_tables(f, {"sa_ic": low_and_high, "fa_ic": low_and_high, "passive": low_and_high})
    one = {"id": "x", "where": "", "claim": "", "kind": "peak_count", "rule": "peak_count", "systems": ["sa_ic"], "criterion": "HPA",
           "band": "below_wheel_hop", "count": 1}
    assert check_peak_count(one, tables, RULES.previous(), "paper")["verdict"] == REPRODUCED  # only 1.5 Hz in the window
    assert check_peak_count(one, tables, RULES, "paper")["verdict"] == NOT  # two peaks over the analysis band
    placed = dict(one, peaks_in="body_resonance")
    assert check_peak_count(placed, tables, RULES, "paper")["verdict"] == REPRODUCED  # one peak where the sentence puts it
    dominant = dict(placed, dominant=True)
    row = check_peak_count(dominant, tables, RULES, "paper")
    assert row["verdict"] == NOT and "below the spectrum's highest point" in row["evidence"] and row["evidence_unit"] == "dB"
    assert row["evidence_value"] == pytest.approx(10 * np.log10(301 / 31), abs=0.05)  # 9.9 dB under the 9 Hz peak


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


def test_a_claim_may_name_the_paper_s_criteria_only():
    """WK is reported beside the five, but it is not one of the paper's criteria: no claim may read it."""
    doc = copy.deepcopy(DOCUMENT)
    claim = next(c for c in doc["claims"] if c["id"] == "C1-comparable")
    claim["criteria"] = ["HPA", "WK"]
    with pytest.raises(InputError) as info:
        check_document(doc, RULES, load_systems(), "my_claims.yaml")
    assert info.value.key == "C1-comparable.criteria" and info.value.value == "WK"
    assert "the paper's criteria ['FTD', 'RTD', 'FSD', 'RSD', 'HPA']" in str(info.value)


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
    assert calibrated == {cid for cal in DOCUMENT["calibrations"] for cid in cal["fit"]}
    assert {"T5-HPA", "F6-peak-49"} <= calibrated  # the seat side (A2) and rho_R (A1) are declared fits
    assert ledger.margin.notna().all()


@pytest.mark.workflow
def test_the_statements_are_the_claims_judged_in_paper_mode(built_project, ledger):
    """One row per claim; its verdict the @paper row's (or the only row's); Pd and E the other roads; calibrated as the
    claims file says; the verdict under the previous revision the paper-mode row's verdict_previous."""
    st = pd.read_csv(built_project / "report/tables/statements.csv", keep_default_na=False).set_index("id")
    rows = ledger.set_index("id")
    assert list(st.index) == [c["id"] for c in DOCUMENT["claims"]]
    for cid, r in st.iterrows():
        main = rows.loc[f"{cid}@paper"] if f"{cid}@paper" in rows.index else rows.loc[cid]
        assert (r.verdict, r.verdict_previous, r.evidence) == (main.verdict, main.verdict_previous, main.evidence), cid
        for road in ("pade", "exact"):
            assert r[f"verdict_{road}"] == (rows.loc[f"{cid}@{road}"].verdict if f"{cid}@{road}" in rows.index else ""), cid
        assert (r["class"] == "calibrated") == (main.basis == "calibrated"), cid
        assert (r["class"] == "reproduced") == (main.basis == "validated" and main.verdict == REPRODUCED), cid
        if r["class"] != "reproduced":
            assert r.evidence and r.evidence_unit is not None, cid


@pytest.mark.workflow
@pytest.mark.parametrize("cid,criteria", [("F5-handling", ("FTD", "RTD")), ("F5-packaging", ("FSD", "RSD"))])
def test_fig5_statements_are_tested_over_every_pair(built_project, ledger, cid, criteria):
    """Recompute over every SA/FA pair of Fig 5 (matched by preview configuration) from rms_v20.csv."""
    rms = pd.read_csv(built_project / "report/tables/rms_v20.csv").set_index(["system", "mode"])
    systems = load_systems()
    rows = yaml.safe_load((built_project / "workflow/figures.yaml").read_text())
    fig5 = [systems[sid] for sid in next(r for r in rows if r["id"] == "fig5")["systems"]]
    pairs = [(sa.id, fa.id) for sa in fig5 if sa.plant == "slow_active" for fa in fig5
             if fa.plant == "fully_active" and (fa.wheelbase, fa.look_ahead) == (sa.wheelbase, sa.look_ahead)]
    assert len(pairs) == 3
    for mode in ("paper", "pade", "exact"):
        gains = [100 * (1 - rms.loc[(sa, mode), c] / rms.loc[(fa, mode), c]) for sa, fa in pairs for c in criteria]
        holds = [g > RULES.tie_pct for g in gains]
        expected = REPRODUCED if all(holds) else PARTLY if all(g > RULES.tie_pct / 2 for g in gains) else NOT
        row = ledger.set_index("id").loc[f"{cid}@{mode}"]
        assert row.verdict == expected and row.cases == f"{sum(holds)} of {len(holds)}", mode


@pytest.mark.workflow
def test_ledger_rows_recomputed_by_separate_code(built_project, ledger):
    """tests/support/ledger_check.py reads the rules file and the raw tables and imports nothing from halfcar:
    every row of the kinds it covers (about 100 of them, the frequency ranges included) gets the same verdict
    and margin (to rounding: the two codes differ only in the order of their arithmetic)."""
    rules = ledger_check.Rules(DATA / "wording_rules.yaml")
    tables = ledger_check.load_tables(built_project)
    rows = ledger.set_index("id")
    checked = set()
    for claim in DOCUMENT["claims"]:
        per_mode = claim["kind"] not in ("table_value", "bump")
        for mode in ("paper", "pade", "exact") if per_mode else (None,):
            got = ledger_check.recompute(claim, rules, tables, mode)
            if got is None:
                continue
            rid = claim["id"] + (f"@{mode}" if per_mode else "")
            assert got[0] == rows.loc[rid, "verdict"], rid
            assert got[1] == pytest.approx(rows.loc[rid, "margin"], rel=1e-9, abs=1e-12), rid
            checked.add(claim["kind"])
    assert checked == {"table_value", "rms_pairs", "preview_gain", "psd_band", "speed_metric"}
    assert rows.loc["F4a-SA-attenuates@exact", "verdict"] == NOT  # one case: its 0.6 Hz edge is found at 0.1 Hz


@pytest.mark.workflow
def test_weights_in_use_are_the_calibration_s_best(built_project):
    """The score of each candidate recomputed by hand from its rows' margins (sum of -margin / half-width, the
    half-width written out from the rules file), and the rho_R in weights.yaml is its minimum."""
    search = pd.read_csv(built_project / "report/tables/rho_r_search.csv")
    rows = pd.read_csv(built_project / "report/tables/calibration_rows.csv")
    weights = yaml.safe_load((DATA / "weights.yaml").read_text())
    rules = yaml.safe_load((DATA / "wording_rules.yaml").read_text())["rules"]
    claims = {c["id"]: c for c in DOCUMENT["claims"]}
    fit = next(c for c in DOCUMENT["calibrations"] if c["parameter"] == "slow_active.rhoR")["fit"]

    def half_width(claim):
        if claim["rule"] == "in_range":
            return (claim["range"][1] - claim["range"][0]) / 2
        r = rules[claim["rule"]]
        return max(r["tolerance_rel"] * abs(claim["paper_value"]), r["floor"])

    by_hand = {}
    for rho, sub in rows[rows.id.str.split("@").str[0].isin(fit)].groupby("rhoR"):
        by_hand[rho] = sum(-r.margin / half_width(claims[r.id.split("@")[0]]) for r in sub.itertuples())
    table = search[search.subset == "fit"].set_index("rhoR").score
    assert set(by_hand) == set(table.index)
    for rho, score in by_hand.items():
        assert table[rho] == pytest.approx(score, rel=1e-8)  # the CSV keeps 10 significant digits
    assert min(by_hand, key=lambda r: (by_hand[r], r)) == weights["slow_active"]["rhoR"] == best(search, "fit")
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
    after_table = pd.read_csv(root / "report/tables/claims.csv")
    after = verdicts(after_table)
    changed = {k for k in before if before[k] != after[k]}
    # A second route: the same car evaluated in one process, as a study evaluates a car, with the changed weight.
    case = Case.from_files(DATA / "vehicle.yaml", DATA / "road.yaml", DATA / "weights.yaml").with_weight("slow_active", rhoR=0.01)
    config = yaml.safe_load((root / "workflow/config.yaml").read_text())
    in_process, _ = evaluate_car(case, load_bump(DATA / "bump.yaml"), RunSettings.from_config(config), load_systems(), DOCUMENT, RULES)
    assert verdicts(in_process) == after
    assert np.allclose(in_process.set_index("id").margin, after_table.set_index("id").margin.loc[in_process.id], rtol=1e-6, atol=1e-9)
    slow_active = set(slow_active_claims(DOCUMENT, load_systems()))
    assert changed and all(k.split("@")[0] in slow_active for k in changed)  # only the slow-active rows can move
    from support.repro import compare_golden

    problems = compare_golden(root)
    assert problems and all("rms_v20.csv" in p or "bump_peaks.csv" in p for p in problems)
    assert any("('sa_ic', 'exact') HPA: golden" in p and "rel diff" in p for p in problems)
    assert compare_golden(built_project) == []


@pytest.mark.workflow
def test_a_new_reported_metric_changes_no_claim_s_evidence(built_project, case, tmp_path):
    """The claims read the paper's five criteria only: with one more reported metric (the body heave acceleration
    a_heave, m/s^2) in every table the ledger reads (the RMS table, the PSDs, the speed and preview sweeps, recomputed
    through the library and written as the pipeline writes them), the ledger is the pipeline's, row by row."""
    from halfcar.model.criteria import CRITERIA, METRICS
    from halfcar.analysis.evaluation import nominal_results, preview_sweep, speed_sweep
    from halfcar.glue.dag import Plan
    from halfcar.glue.io import write_table
    from halfcar.model.frames import read_table

    config = yaml.safe_load((built_project / "workflow/config.yaml").read_text())
    plan = Plan(config, str(built_project / "workflow/figures.yaml"))
    metrics = METRICS + ("a_heave",)
    systems = load_systems()

    def as_written(name, df):  # the pipeline's CSV tables keep 10 significant digits: read them back the same way
        write_table(tmp_path / name, df)
        return read_table(tmp_path / name)

    rms, psd = (as_written(n, df) for n, df in zip(("rms.csv", "psd.npz"), nominal_results(
        systems.values(), case.at(config["speed"]), config["preview_time"], metrics=metrics)))
    speed = {s: as_written(f"speed_{s}.csv", speed_sweep(s, case, config["speeds"], config["preview_time"], metrics=metrics))
             for s in plan.speed_systems}
    preview = pd.concat([as_written(f"preview_{s}.csv", preview_sweep(s, case.at(config["speed"]), config["preview_times"], metrics=metrics))
                         for s in plan.preview_systems], ignore_index=True)
    assert {"a_heave", "a_heave_impr_pct", "WK"} <= set(rms.columns) and "a_heave" in psd and "a_heave" in preview
    assert set(CRITERIA) < set(METRICS) and "a_heave" not in METRICS
    t = built_project / "report/tables"
    tables = Tables.from_frames(systems, pd.read_csv(t / "table4_passive_modes.csv"), pd.read_csv(t / "table5_passive_rms.csv"),
                                rms, psd, speed, preview, pd.read_csv(t / "bump_peaks.csv"))
    ours = check_claims(DOCUMENT, tables, RULES).set_index("id")
    theirs = pd.read_csv(t / "claims.csv").set_index("id")
    assert list(ours.index) == list(theirs.index)
    for column in ("verdict", "basis", "cases", "evidence"):
        assert (ours[column] == theirs[column]).all(), column
    # The margins to the tables' last digit: measured 4e-10 relative at most (one more output changes the response's
    # arithmetic at 1e-13, enough to round a table's tenth digit the other way now and then).
    assert np.allclose(ours.margin.astype(float), theirs.margin, rtol=1e-8, atol=1e-12)
