"""The fair comparison: the weights study (trade-off fronts), its pareto table and the answers read from it."""

from __future__ import annotations

import copy

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import ROOT, copy_project, snakemake
from halfcar.analysis.fronts import (FRONT_CRITERIA, POWER, answers, compare, dominated, dominated_2d, evaluate_member, front_2d, gain_at,
                                     on_front, questions)
from halfcar.model.population import log_grid
from halfcar.evidence.wording import load_rules
from halfcar.glue.fair import fair_thresholds
from halfcar.glue.fronts import PARETO_COLUMNS
from halfcar.glue.studies import load_study
from halfcar.analysis.moments import actuator_cost
from halfcar.model.params import InputError
from halfcar.control.synthesis import design
from halfcar.model.systems import load_systems

CONFIG = yaml.safe_load((ROOT / "workflow/config.yaml").read_text())
SMOKE = yaml.safe_load((ROOT / "data/studies/fronts_smoke.yaml").read_text())
RULES = yaml.safe_load((ROOT / "data/paper/wording_rules.yaml").read_text())  # read here, not by the package's loader
THRESHOLDS = {"better": RULES["tie_pct"], "significant": RULES["rules"]["significant"]["threshold_pct"],
              "comparable": RULES["rules"]["comparable"]["tolerance_pct"]}


def test_the_fair_comparison_takes_its_thresholds_from_the_wording_rules():
    assert fair_thresholds(load_rules(ROOT / "data/paper/wording_rules.yaml")) == THRESHOLDS


def brute_force_front(rows: list[tuple[float, ...]]) -> list[bool]:
    """On the front: no other row at least as good on every criterion and better on one (plain loops)."""
    out = []
    for i, a in enumerate(rows):
        beaten = any(all(b[k] <= a[k] for k in range(len(a))) and any(b[k] < a[k] for k in range(len(a)))
                     for j, b in enumerate(rows) if j != i)
        out.append(not beaten)
    return out


def brute_force_best(rows, ride: str, axis: str, bound: str, limit: float, x: float) -> float:
    """The least ride among the rows (a DataFrame, or its records) with axis <= x and bound <= limit (a loop), NaN if
    none."""
    best = np.nan
    for r in (rows.to_dict("records") if isinstance(rows, pd.DataFrame) else rows):
        if r[axis] <= x and r[bound] <= limit and not r[ride] >= best:
            best = r[ride]
    return best


# --------------------------------------------------------------------------- the front functions


def test_dominated_against_brute_force_on_random_designs():
    rng = np.random.default_rng(7)
    values = rng.random((300, 3))
    values[10] = values[11]  # an exact tie: neither dominates the other
    values[20:25, 0] = values[19, 0]
    assert list(~dominated(values)) == brute_force_front([tuple(r) for r in values])


@pytest.mark.parametrize("seed", range(6))
def test_the_two_criteria_sweep_agrees_with_all_pairs(seed):
    """dominated_2d (one sort) against dominated (all pairs) and the plain loops: values on a coarse grid (ties in
    either criterion and whole duplicate rows), NaNs, infinities."""
    rng = np.random.default_rng(seed)
    values = rng.integers(0, 6 + 4 * seed, size=(120, 2)).astype(float)
    values[rng.random(120) < 0.05, rng.integers(0, 2)] = np.nan
    values[rng.random(120) < 0.03, 1] = np.inf
    values[:3] = values[3]
    expected = ~dominated(values)
    assert list(~dominated_2d(values)) == list(expected) == brute_force_front([tuple(r) for r in values])
    assert dominated_2d(np.empty((0, 2))).shape == (0,)


def test_a_two_dimensional_front_is_a_falling_staircase():
    rng = np.random.default_rng(3)
    t = pd.DataFrame(rng.random((200, 3)), columns=["HPA", "RTD", "RSD"])
    f = front_2d(t, "HPA", "RTD", ("RSD", 0.5))
    assert (f.RSD <= 0.5).all() and np.all(np.diff(f.RTD) > 0) and np.all(np.diff(f.HPA) < 0)
    for x in np.linspace(0, 1, 41):
        got = gain_at(f, f.assign(HPA=f.HPA * 2), "HPA", "RTD", x)
        assert np.isnan(got) if x < f.RTD.iloc[0] else got == pytest.approx(50.0)
        best = brute_force_best(t, "HPA", "RTD", "RSD", 0.5, x)
        got = front_2d(t, "HPA", "RTD", ("RSD", 0.5))
        assert np.isnan(best) if x < got.RTD.iloc[0] else best == got[got.RTD <= x].HPA.min()


def test_comparing_two_hand_made_fronts():
    """Two staircases with known steps: the gain on each piece, its extremes, the log-weighted median and shares."""
    a = pd.DataFrame({"x": [1.0, 2.0, 4.0], "y": [3.0, 2.0, 1.0]})
    b = pd.DataFrame({"x": [1.0, 4.0], "y": [4.0, 2.0]})
    c = compare(a, b, "y", "x")
    assert (c.lo, c.hi) == (1.0, 4.0) and list(c.at) == [1.0, 2.0, 4.0]
    assert np.allclose(c.gain, [25.0, 50.0]) and np.allclose(c.widths, [np.log(2), np.log(2)])
    assert c.extremes() == (25.0, 50.0) and c.share(lambda g: g >= 40) == pytest.approx(0.5)
    assert c.median() in (25.0, 50.0)
    assert log_grid(0.5, 2.0, 3) == [0.5, 1.0, 2.0]


# --------------------------------------------------------------------------- the study file


def _changed(**changes):
    data = copy.deepcopy(SMOKE)
    for key, value in changes.items():
        where = data
        *path, last = key.split(".")
        for part in path:
            where = where[part]
        if value is None:
            del where[last]
        else:
            where[last] = value
    return data


@pytest.mark.parametrize("data,key,value", [
    (_changed(**{"population.grids.fully_active.rho1": {"decades": [-1, 1], "n": 3}}), "population.grids.fully_active.rho1",
     {"decades": [-1, 1], "n": 3}),
    (_changed(**{"population.systems": ["sa_ic", "passive"]}), "population.systems", "passive"),
    (_changed(**{"population.grids.slow_active.rho9": {"decades": [0, 1], "n": 2}}), "population.grids.slow_active.rho9",
     {"decades": [0, 1], "n": 2}),
    (_changed(**{"population.grids.slow_active.rhoR": {"decades": [1, 0], "n": 2}}), "population.grids.slow_active.rhoR.decades", [1, 0]),
    (_changed(**{"population.passive.damper_scale": {"factors": [0.0, 2.0], "n": 2}}), "population.passive.damper_scale.factors", [0.0, 2.0]),
    (_changed(**{"population.grids.fully_active": None}), "population.grids.fully_active", "<missing>"),
], ids=["a zero weight", "the passive car as a controlled system", "unknown weight", "decades reversed", "a zero factor",
        "a family without a grid"])
def test_a_bad_weights_study_names_the_file_key_and_value(tmp_path, data, key, value):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(InputError) as info:
        load_study(path, CONFIG)
    assert info.value.source == str(path) and info.value.key == key and info.value.value == value, str(info.value)


def test_the_shipped_weights_studies_hold_table_6_and_enough_designs():
    systems = load_systems()
    full = load_study(ROOT / "data/studies/fronts.yaml", CONFIG)
    weights = yaml.safe_load((ROOT / "data/paper/weights.yaml").read_text())
    members = pd.DataFrame([m for _, m in full["cars"]])
    per = members.groupby("system").size()
    assert set(per.index) == {"passive", "sa_ic", "sa_ic_cr", "sa_ic_la", "sa_ic_crx", "fa_ic", "fa_ic_cr", "fa_ic_la", "fa_ic_crx"}
    assert (per.drop("passive") >= 400).all()
    for sid, sub in members[members.system != "passive"].groupby("system"):
        table6 = weights[systems[sid].plant]
        assert ((sub[list(table6)[:5]] == pd.Series({k: table6[k] for k in ("rho1", "rho2", "rho3", "rho4", "rhoR")})).all(axis=1)).sum() == 1
        assert set(sub.rho4) == {weights["slow_active"]["rho4"], weights["fully_active"]["rho4"]}  # one grid for both families
        assert (sub.rhoR == table6["rhoR"]).all()
        assert sub.rho1.nunique() >= 11 and sub.rho2.nunique() >= 9 and sub.rho3.nunique() >= 9
        if systems[sid].plant == "fully_active":  # its ride weight swept too, from Table 6's 0
            assert sub.rho1.min() == 0 and sub.rho1.max() >= 1e12
    passive = members[members.system == "passive"]
    assert ((passive.spring_scale == 1.0) & (passive.damper_scale == 1.0)).sum() == 1


# --------------------------------------------------------------------------- the smoke study through the pipeline


@pytest.fixture(scope="module")
def smoke_study(tmp_path_factory):
    """`snakemake study_fronts_smoke` in a scratch copy of the project (it needs no other output)."""
    project = copy_project(tmp_path_factory.mktemp("fronts") / "project")
    snakemake(project, "study_fronts_smoke", "-c2")
    return project / "report/studies/fronts_smoke", project


@pytest.mark.workflow
def test_the_smoke_study_writes_its_tables(smoke_study, case):
    """The pareto table's shape (4 designs a slow-active system, 6 a fully active one with rho1 in {0, 100, 1000},
    4 passive cars); the point designs' actuator power recomputed for every system by
    halfcar.analysis.moments.actuator_cost directly (to 1e-9); the study's 400-point grid against the pipeline's
    4000 points within 2e-5 (measured 1.2e-5) on every checked design, none failing; and the convergence table's
    coarse values of the point designs those of the points table (evaluated on the study's grid)."""
    out, _ = smoke_study
    assert {p.name for p in out.iterdir()} == {"pareto_v20.csv", "points_v20.csv", "designs.csv", "convergence.csv", "resolution.csv", "fronts.png",
                                               "fronts.pdf", "report.md", "provenance.json"}
    pareto = pd.read_csv(out / "pareto_v20.csv")
    assert list(pareto.columns) == PARETO_COLUMNS
    sizes = pareto.groupby("system").size()
    assert (sizes[[s for s in sizes.index if s.startswith("sa_")]] == 4).all() and (sizes[[s for s in sizes.index if s.startswith("fa_")]] == 6).all()
    assert set(pareto[pareto.system == "fa_ic"].rho1) == {0.0, 100.0, 1000.0}
    passive = pareto[pareto.system == "passive"]
    assert len(passive) == 4 and (passive[POWER] == 0).all() and passive[["rho1", "rhoR"]].isna().all().all()
    points = pd.read_csv(out / "points_v20.csv").set_index("system")
    systems = load_systems()
    for sid in SMOKE["population"]["systems"]:
        d = design(sid, case.at(20.0))
        tp = CONFIG["preview_time"] if systems[sid].look_ahead else 0.0
        assert points.loc[sid, POWER] == pytest.approx(sum(r["power_abs_mean_W"] for r in actuator_cost(case.at(20.0), d, tp)),
                                                       rel=1e-9), sid
    grid = pd.read_csv(out / "convergence.csv")
    assert grid.rel_diff.notna().all() and grid.note.isna().all(), grid[grid.rel_diff.isna()]
    assert grid.rel_diff.abs().max() < 2e-5  # 1.2e-5 measured: the fully active least-HPA designs (rho1 = 1000), RTD
    assert np.allclose(grid.rel_diff, grid.rms_coarse / grid.rms_fine - 1.0, rtol=0, atol=1e-9)  # two values of 10 digits
    at_points = grid[grid.design == "point design"]
    assert set(at_points.system) == set(points.index)
    for r in at_points.itertuples():
        assert points.loc[r.system, "n_freq"] == SMOKE["n_freq"], r.system  # the point designs converge on the study's grid
        assert r.rms_coarse == pytest.approx(points.loc[r.system, r.metric], rel=1e-9), (r.system, r.metric)


@pytest.mark.workflow
def test_on_front_recomputed_by_brute_force(smoke_study):
    pareto = pd.read_csv(smoke_study[0] / "pareto_v20.csv")
    for sid, sub in pareto.groupby("system"):
        assert list(sub.on_front) == brute_force_front(list(sub[list(FRONT_CRITERIA)].itertuples(index=False))), sid
    assert list(on_front(pareto)) == list(pareto.on_front)


@pytest.mark.workflow
def test_a_design_of_the_table_recomputed_alone(smoke_study, case):
    """One slow-active and one fully active design of the pareto table evaluated again: its metrics through the
    library on the pipeline's grid (to 1e-6: the table's 400 points), its power from actuator_cost directly."""
    pareto = pd.read_csv(smoke_study[0] / "pareto_v20.csv")
    systems = load_systems()
    for sid in ("sa_ic_la", "fa_ic_crx"):
        row = pareto[pareto.system == sid].iloc[-1]
        weights = {k: float(row[k]) for k in ("rho1", "rho2", "rho3", "rho4", "rhoR")}
        mine = case.with_weight(systems[sid].plant, **weights)
        d = design(sid, mine.at(20.0))
        tp = CONFIG["preview_time"] if systems[sid].look_ahead else 0.0
        power = sum(r["power_abs_mean_W"] for r in actuator_cost(mine.at(20.0), d, tp))
        assert row[POWER] == pytest.approx(power, rel=1e-9)
        again = evaluate_member({"system": sid, **weights}, case, 20.0, CONFIG["preview_time"])
        for m in ("FTD", "RTD", "FSD", "RSD", "HPA", "WK"):
            assert row[m] == pytest.approx(again[m], rel=1e-6), (sid, m)


@pytest.mark.workflow
def test_the_drawn_fronts_against_brute_force(smoke_study):
    """The fronts the fair comparison's figure draws (halfcar.analysis.fronts.staircases), on the smoke study's tables:
    each step is the least HPA a loop finds among the system's designs with the axis at most the step's value and
    the bound at most the passive car's; just left of each step the loop finds the step before it (none left of the
    first), so the staircase misses no drop; and every system with a design under the bound has its staircase."""
    from halfcar.analysis.fronts import staircases

    out = smoke_study[0]
    pareto, points = pd.read_csv(out / "pareto_v20.csv"), pd.read_csv(out / "points_v20.csv")
    drawn = staircases(pareto, points)
    passive = points.set_index("system").loc["passive"]
    assert set(zip(drawn.axis, drawn.bound)) == {("RTD", "RSD"), ("RSD", "RTD")}
    for axis, bound in (("RTD", "RSD"), ("RSD", "RTD")):
        limit = passive[bound]
        under = set(pareto[pareto[bound] <= limit].system)
        assert set(drawn[drawn.axis == axis].system) == under and len(under) >= 5, (axis, under)
        for sid in under:
            rows, steps = pareto[pareto.system == sid], drawn[(drawn.system == sid) & (drawn.axis == axis)]
            assert (steps.bound == bound).all() and (steps.bound_value == limit).all()
            assert np.all(np.diff(steps.axis_value) > 0) and np.all(np.diff(steps.HPA) < 0), steps
            before = np.nan
            for r in steps.itertuples():
                assert r.HPA == brute_force_best(rows, "HPA", axis, bound, limit, r.axis_value), (sid, r)
                left = brute_force_best(rows, "HPA", axis, bound, limit, np.nextafter(r.axis_value, -np.inf))
                assert (np.isnan(left) and np.isnan(before)) or left == before, (sid, r, left, before)
                before = r.HPA


@pytest.mark.workflow
def test_the_answers_against_brute_force(smoke_study):
    """The fair comparison's answers on the smoke study's tables: the gain at the reference's point design recomputed
    by a loop over the designs; a gain between point designs from the points table."""
    out = smoke_study[0]
    pareto, points = pd.read_csv(out / "pareto_v20.csv"), pd.read_csv(out / "points_v20.csv")
    systems = load_systems()
    table = answers(pareto, points, THRESHOLDS, systems)
    assert len(table) == len(questions(systems, list(dict.fromkeys(pareto.system)))) > 20
    assert set(table.question) == {"fa_buys_ride", "preview_buys", "comparable", "rear_station", "power"}
    pts = points.set_index("system")
    for r in table.itertuples(index=False):
        power = r.question == "power"  # road holding at most the reference design's, packaging at most the passive car's
        limit = pts.loc[r.reference if power else "passive", r.bound]
        x = pts.loc[r.reference, r.axis]
        rows = pareto[pareto.RSD <= pts.loc["passive", "RSD"]] if power else pareto
        a = brute_force_best(rows[rows.system == r.candidate], r.criterion, r.axis, r.bound, limit, x)
        b = brute_force_best(rows[rows.system == r.reference], r.criterion, r.axis, r.bound, limit, x)
        expected = 100 * (1 - a / b)
        assert (np.isnan(r.gain_at_point_pct) and np.isnan(expected)) or r.gain_at_point_pct == pytest.approx(expected), r
        assert r.gain_points_pct == pytest.approx(100 * (1 - pts.loc[r.candidate, r.criterion] / pts.loc[r.reference, r.criterion]))
        if np.isfinite(r.gain_min_pct) and r.range_hi > r.range_lo:  # the share (in log of the axis) of the common range
            xs = np.geomspace(r.range_lo, r.range_hi, 402)[1:-1]                # where the test holds, by sampling it
            cand, ref = (rows[rows.system == s].to_dict("records") for s in (r.candidate, r.reference))
            gains = np.array([100 * (1 - brute_force_best(cand, r.criterion, r.axis, r.bound, limit, x)
                                     / brute_force_best(ref, r.criterion, r.axis, r.bound, limit, x)) for x in xs])
            holds = {"better": lambda g: g > r.threshold_pct, "significant": lambda g: g >= r.threshold_pct,
                     "comparable": lambda g: abs(g) <= r.threshold_pct}[r.test]
            assert r.holds_share == pytest.approx(np.mean(holds(gains)), abs=0.02), r
            assert r.at_most_share == pytest.approx(np.mean(gains >= 0), abs=0.02), r
            assert gains.min() >= r.gain_min_pct - 1e-9 and gains.max() <= r.gain_max_pct + 1e-9, r


def test_scaling_every_weight_by_one_factor_changes_no_controller(case):
    """Why the weights study holds rhoR at Table 6: J scaled by c has the same minimiser, so K1 (and K2 r, with P
    scaled by c and K2 by 1/c) stay the same, and so does every RMS; sweeping rho1-rho3 against a fixed rhoR sweeps
    rhoR too."""
    from halfcar.analysis.psd import spectra
    from halfcar.model.road import EXACT

    for sid in ("sa_ic_la", "fa_ic_crx"):
        family = load_systems()[sid].plant
        w = case.weights[family]
        scaled = case.with_weight(family, **{k: 37.0 * getattr(w, k) for k in ("rho1", "rho2", "rho3", "rho4", "rhoR")})
        a, b = design(sid, case.at(20.0)), design(sid, scaled.at(20.0))
        assert np.allclose(a.K1, b.K1, rtol=1e-7, atol=1e-9 * np.abs(a.K1).max()), sid
        assert np.allclose(a.P * 37.0, b.P, rtol=1e-7, atol=1e-9 * np.abs(b.P).max()), sid
        ra, rb = spectra(case.at(20.0), EXACT, a, 0.2).rms, spectra(scaled.at(20.0), EXACT, b, 0.2).rms
        assert all(ra[m] == pytest.approx(rb[m], rel=1e-8) for m in ("FTD", "RTD", "FSD", "RSD", "HPA")), sid


def test_half_step_neighbours_lie_between_the_grid_values():
    from halfcar.analysis.fronts import neighbours

    grids = {"rho1": [0.0, 1.0, 10.0, 100.0], "rho2": [1.0, 100.0]}
    near = neighbours({"system": "fa_ic", "rho1": 0.0, "rho2": 1.0, "rho3": 5.0, "rho4": 1.0, "rhoR": 1.0}, grids)
    assert sorted({m["rho1"] for m in near}) == pytest.approx([0.0, 1.0 / np.sqrt(10.0)])  # below 1: the step above it, halved
    assert sorted({m["rho2"] for m in near}) == pytest.approx([1.0, 10.0])
    assert len(near) == 3 and all(m["rho3"] == 5.0 for m in near)  # the design itself left out
    inner = neighbours({"system": "fa_ic", "rho1": 10.0, "rho2": 100.0, "rho3": 5.0, "rho4": 1.0, "rhoR": 1.0}, grids)
    assert sorted({m["rho1"] for m in inner}) == pytest.approx([np.sqrt(10.0), 10.0, np.sqrt(1000.0)])


EXACT_MODEL = {"sa_ic": "fa_ic", "sa_ic_la": "fa_ic_la", "sa_ic_crx": "fa_ic_crx"}  # the pairs whose design model is exact


@pytest.mark.workflow
def test_where_its_model_is_exact_fully_active_rides_at_least_as_well(built_project):
    """An ideal force actuator with full-state feedback can realise the slow-active closed loop, so where the design
    model is exact on the evaluation road (IC, LA, Crx) the fully active front lies at or below the slow-active one: at
    the slow-active point design's RTD (RSD at most the passive car's) its least HPA is at most the slow-active
    front's, within the grid's measured resolution there (pareto_resolution: how much the half-step neighbours of
    the deciding designs lower either front). Recomputed here from the pareto table by a loop."""
    tables = built_project / "report/tables"
    if not (tables / "pareto_v20.csv").is_file():
        pytest.skip("no weights-study snapshot in this checkout (make fronts)")
    pareto, points = pd.read_csv(tables / "pareto_v20.csv"), pd.read_csv(tables / "pareto_points_v20.csv").set_index("system")
    finer = pd.read_csv(tables / "pareto_resolution_v20.csv").set_index("system")
    bound = points.loc["passive", "RSD"]
    for sa, fa in EXACT_MODEL.items():
        at = points.loc[sa, "RTD"]
        sa_front = brute_force_best(pareto[pareto.system == sa], "HPA", "RTD", "RSD", bound, at)
        fa_front = brute_force_best(pareto[pareto.system == fa], "HPA", "RTD", "RSD", bound, at)
        assert finer.loc[sa, "grid"] == pytest.approx(sa_front) and finer.loc[fa, "grid"] == pytest.approx(fa_front)
        resolution = max(finer.loc[sa, "resolution_pct"], finer.loc[fa, "resolution_pct"], 0.0) / 100.0
        assert fa_front <= sa_front * (1.0 + resolution), (sa, fa_front, sa_front, resolution)
        # and with the rear weighted apart (which the shared weights include), fully active reaches below slow-active
        assert finer.loc[fa, "apart"] <= min(finer.loc[sa, "apart"], finer.loc[sa, "search"]), (sa, finer.loc[[sa, fa]])
