"""Beyond the paper: exact-delay preview, the Padé-order study, the Monte Carlo estimator and the actuators' cost."""

import numpy as np
import pytest

from halfcar.criteria import CRITERIA
from halfcar.engine import ClosedLoop
from halfcar.evaluation import evaluate
from halfcar.moments import actuator_cost, lq_cost, spectral_actuator_cost
from halfcar.montecarlo import MonteCarloSettings, random_road_run, run_loop
from halfcar.psd import system_loop
from halfcar.case import frequency_grid
from halfcar.synthesis import design
from halfcar.wheelbase import pade_order_table

SPEED = 20.0


@pytest.fixture(scope="module")
def designs(case, systems):
    return {sid: design(s, case, SPEED) for sid, s in systems.items() if s.controlled}


@pytest.mark.parametrize("family", ["sa", "fa"])
def test_lq_cost_never_rises_with_the_preview_window(case, designs, family):
    d = designs[f"{family}_ic_crx_la"]
    costs = [lq_cost(case, SPEED, "exact", d, tp) for tp in (0.0, 0.05, 0.1, 0.2, 0.4, 0.8)]
    assert np.all(np.diff(costs) <= 1e-9 * costs[0]), costs
    assert lq_cost(case, SPEED, "exact", designs[f"{family}_ic"]) >= costs[0]  # the rear window tau helps too


@pytest.mark.parametrize("family", ["sa", "fa"])
def test_exact_delay_design_beats_the_pade_design_in_cost_on_the_exact_road(case, designs, family):
    for crx, cr, tp in ((f"{family}_ic_crx", f"{family}_ic_cr", 0.0), (f"{family}_ic_crx_la", f"{family}_ic_cr_la", 0.2)):
        assert lq_cost(case, SPEED, "exact", designs[crx], tp) < lq_cost(case, SPEED, "exact", designs[cr], tp), crx


def test_exact_delay_preview_tends_to_the_ic_design_as_the_window_vanishes(case, designs, omega):
    ic = system_loop(case, SPEED, designs["fa_ic"])
    crx = system_loop(case, SPEED, designs["fa_ic_crx"])
    previous = None
    for window in (1e-2, 1e-3, 1e-4):
        Y = crx.with_windows([0.0, window]).response(omega)
        gap = np.max(np.abs(Y - ic.response(omega))) / np.max(np.abs(ic.response(omega)))
        assert previous is None or gap < 0.3 * previous
        previous = gap
    assert previous < 1e-3


def test_pade_designs_converge_to_the_exact_delay_design(case, systems):
    table = pade_order_table(case, SPEED, systems, range(1, 7))
    for base, sub in table.groupby("system"):
        pade = sub[sub.kind == "pade"].sort_values("pade_order")
        exact = sub[sub.kind == "exact"].iloc[0]
        assert np.all(np.diff(pade.lq_cost.to_numpy()) < 0), base  # each order models the delay better
        assert pade.lq_cost.iloc[-1] > exact.lq_cost
        assert pade.lq_cost.iloc[-1] / exact.lq_cost - 1 < 0.015, base
        for c in CRITERIA:
            assert pade[c].iloc[-1] == pytest.approx(exact[c], rel=0.02), (base, c)


def test_monte_carlo_estimator_on_a_process_of_known_variance():
    """An Ornstein-Uhlenbeck process x' = -a x + xi: its band-limited variance is known in closed form."""
    a, W, band = 6.0, 0.3, (0.1, 30.0)
    loop = ClosedLoop(np.array([[-a]]), np.array([[1.0, 0.0]]), np.array([[1.0]]), ("x",))
    settings = MonteCarloSettings(min_batches=20, max_batches=400, target_halfwidth=0.01, seed=7)
    r = run_loop(loop, 0.1, W, (1.0,), (), settings, band)
    w1, w2 = 2 * np.pi * band[0], 2 * np.pi * band[1]
    exact = np.sqrt(W / (np.pi * a) * (np.arctan(w2 / a) - np.arctan(w1 / a)))
    low, high = r.ci["x"]
    assert low <= exact <= high
    assert (high - low) / r.rms["x"] <= 0.021
    assert r.rms["x"] == pytest.approx(exact, rel=0.01)


def test_monte_carlo_interval_shrinks_with_more_batches(case, designs):
    d = designs["sa_ic"]
    short = random_road_run(case, SPEED, d, 0.0, ("RSD",), settings=MonteCarloSettings(min_batches=4, max_batches=4))
    long = random_road_run(case, SPEED, d, 0.0, ("RSD",), settings=MonteCarloSettings(min_batches=16, max_batches=16))
    width = lambda r: r.ci["RSD"][1] - r.ci["RSD"][0]  # noqa: E731
    assert width(long) < 0.7 * width(short)


@pytest.mark.parametrize("sid", ["sa_ic", "fa_ic_cr_la", "fa_ic_crx_la"])
def test_actuator_cost_three_routes_agree(case, designs, systems, sid):
    """Covariance (time domain, exact), the frequency engine's cross-spectra (a wide grid) and the simulation."""
    tp = 0.2 if systems[sid].look_ahead else 0.0
    cov = actuator_cost(case, SPEED, designs[sid], tp)
    spec = spectral_actuator_cost(case.replace(omega=frequency_grid((1e-4, 1e4), 30000)), SPEED, designs[sid], tp)
    pairs = (("act_force1", "act_rate1"), ("act_force2", "act_rate2"))
    outputs = ("act_force1", "act_rate1", "act_force2", "act_rate2")
    mc = random_road_run(case, SPEED, designs[sid], tp, outputs, pairs, MonteCarloSettings(min_batches=12, max_batches=12))
    for row_c, row_s, pair in zip(cov, spec, pairs):
        for key in ("force_rms_N", "stroke_rate_rms_m_s", "power_rms_W"):
            assert row_s[key] == pytest.approx(row_c[key], rel=1e-4), key
        assert row_s["power_mean_W"] == pytest.approx(row_c["power_mean_W"], rel=1e-4, abs=1e-5 * row_c["power_rms_W"])
        low, high = mc.product_ci[pair]
        assert low - 0.02 * row_c["power_rms_W"] <= row_c["power_mean_W"] <= high + 0.02 * row_c["power_rms_W"]
        assert np.sqrt(mc.product_square[pair][0]) == pytest.approx(row_c["power_rms_W"], rel=0.08)


def test_slow_active_actuators_draw_less_than_fully_active_ones(case, designs):
    sa = sum(r["power_abs_mean_W"] for r in actuator_cost(case, SPEED, designs["sa_ic"]))
    fa = sum(r["power_abs_mean_W"] for r in actuator_cost(case, SPEED, designs["fa_ic"]))
    assert 0 < sa < fa


def test_exact_delay_preview_beats_the_pade_one_on_the_exact_road(case, designs):
    """The replication's finding, reversed by the exact delay: FA+IC+Cr+LA loses RTD on the exact road, Crx+LA does not."""
    cr = evaluate("fa_ic_cr_la", case, SPEED, 0.2, ("exact",), designs["fa_ic_cr_la"])["exact"].rms
    crx = evaluate("fa_ic_crx_la", case, SPEED, 0.2, ("exact",), designs["fa_ic_crx_la"])["exact"].rms
    assert crx["RTD"] < 0.7 * cr["RTD"] and crx["HPA"] < cr["HPA"]
