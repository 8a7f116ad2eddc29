"""Beyond the paper: exact-delay preview, the Padé-order study, the Monte Carlo estimator and the actuators' cost."""

import numpy as np
import pandas as pd
import pytest

from halfcar.analysis import eom
from halfcar.analysis import montecarlo as mc
from halfcar.control.augment import truth_model
from halfcar.model.criteria import CRITERIA, scale
from halfcar.analysis.engine import ClosedLoop
from halfcar.analysis.evaluation import evaluate
from halfcar.analysis.intervals import t_interval, wilson_interval
from halfcar.analysis.moments import actuator_cost, lq_cost, spectral_actuator_cost
from halfcar.analysis.montecarlo import (ROUTES, MonteCarloSettings, Throttled, coverage_table, halfwidth, replicate_seed,
                                         run_eom_route, run_route, seed_label)
from halfcar.analysis.psd import system_loop
from halfcar.model.case import frequency_grid
from halfcar.model.readings import Readings
from halfcar.model.road import EXACT
from halfcar.control.synthesis import design
from halfcar.analysis.wheelbase import pade_order_table

SPEED = 20.0


@pytest.fixture(scope="module")
def designs(case, systems):
    return {sid: design(s, case.at(SPEED)) for sid, s in systems.items() if s.controlled}


@pytest.mark.parametrize("family", ["sa", "fa"])
def test_lq_cost_never_rises_with_the_preview_window(case, designs, family):
    d = designs[f"{family}_ic_crx_la"]
    costs = [lq_cost(case.at(SPEED), EXACT, d, tp) for tp in (0.0, 0.05, 0.1, 0.2, 0.4, 0.8)]
    assert np.all(np.diff(costs) <= 1e-9 * costs[0]), costs
    assert lq_cost(case.at(SPEED), EXACT, designs[f"{family}_ic"]) >= costs[0]  # the rear window tau helps too


@pytest.mark.parametrize("family", ["sa", "fa"])
def test_exact_delay_design_beats_the_pade_design_in_cost_on_the_exact_road(case, designs, family):
    for crx, cr, tp in ((f"{family}_ic_crx", f"{family}_ic_cr", 0.0), (f"{family}_ic_crx_la", f"{family}_ic_cr_la", 0.2)):
        assert lq_cost(case.at(SPEED), EXACT, designs[crx], tp) < lq_cost(case.at(SPEED), EXACT, designs[cr], tp), crx


def test_exact_delay_preview_tends_to_the_ic_design_as_the_window_vanishes(case, designs, omega):
    ic = system_loop(case.at(SPEED), designs["fa_ic"])
    crx = system_loop(case.at(SPEED), designs["fa_ic_crx"])
    previous = None
    for window in (1e-2, 1e-3, 1e-4):
        Y = crx.with_windows([0.0, window]).response(omega)
        gap = np.max(np.abs(Y - ic.response(omega))) / np.max(np.abs(ic.response(omega)))
        assert previous is None or gap < 0.3 * previous
        previous = gap
    assert previous < 1e-3


def test_pade_designs_converge_to_the_exact_delay_design(case, systems):
    table = pade_order_table(case.at(SPEED), systems, range(1, 7))
    for base, sub in table.groupby("system"):
        pade = sub[sub.kind == "pade"].sort_values("pade_order")
        exact = sub[sub.kind == "exact"].iloc[0]
        assert np.all(np.diff(pade.lq_cost.to_numpy()) < 0), base  # each order models the delay better
        assert pade.lq_cost.iloc[-1] > exact.lq_cost
        assert pade.lq_cost.iloc[-1] / exact.lq_cost - 1 < 0.015, base
        for c in CRITERIA:
            assert pade[c].iloc[-1] == pytest.approx(exact[c], rel=0.02), (base, c)


def test_the_actuators_power_ratio_by_a_second_route(case, designs):
    """The report's slow-active against fully active power ratio (mean |P|, both actuators), from the covariance,
    equals the cross-spectrum route's (the same closed loop integrated on a wide grid): measured 2e-7 apart."""
    wide = case.replace(omega=frequency_grid((1e-4, 1e4), 30000))
    ratio = {}
    for route, fn, c in (("covariance", actuator_cost, case), ("spectra", spectral_actuator_cost, wide)):
        sa = sum(r["power_abs_mean_W"] for r in fn(c.at(SPEED), designs["sa_ic"]))
        fa = sum(r["power_abs_mean_W"] for r in fn(c.at(SPEED), designs["fa_ic"]))
        ratio[route] = sa / fa
    assert ratio["covariance"] == pytest.approx(ratio["spectra"], rel=1e-5)


def test_exact_delay_preview_beats_the_pade_one_on_the_exact_road(case, designs):
    """The replication's finding, reversed by the exact delay: FA+IC+Cr+LA loses RTD on the exact road, Crx+LA does
    not. Both RMS against the hand-typed implementation (tests/support/independent.py: its exact-preview law, and its Padé
    design on the exact road), so the finding rests on two codes."""
    from dataclasses import asdict

    from support import independent as ind
    from support import handmade

    cr = evaluate("fa_ic_cr_la", case.at(SPEED), 0.2, ("exact",), designs["fa_ic_cr_la"])["exact"].rms
    crx = evaluate("fa_ic_crx_la", case.at(SPEED), 0.2, ("exact",), designs["fa_ic_crx_la"])["exact"].rms
    car, w = asdict(case.vehicle), case.weights["fully_active"]
    theirs_crx = ind.exact_preview_rms(car, asdict(w), case.road.alpha, case.road.sigma2, SPEED, 0.2)
    loop = handmade.independent_loop("fa_ic_cr_la", car, w, case.road.alpha, SPEED)
    f = np.geomspace(0.1, 30.0, 4000)
    theirs_cr = ind.rms(f, handmade.psd(loop, "exact", 0.2, case.road.alpha, case.road.sigma2, SPEED, f))
    for c in ("RTD", "HPA"):
        assert crx[c] == pytest.approx(theirs_crx[c], rel=1e-6) and cr[c] == pytest.approx(theirs_cr[c], rel=1e-6), c
    passive = evaluate("passive", case.at(SPEED), modes=("exact",))["exact"].rms
    assert cr["RTD"] > passive["RTD"] > crx["RTD"]  # the Padé model makes the rear tyre worse than passive; the exact delay better


# ----------------------------------------------------------------------------- the time-domain Monte Carlo

def _exact_rms(case, designs, systems, sid, tp=0.2, mode="exact"):
    """The frequency-domain RMS on the exact-delay road (the PSD chain), or in another evaluation ``mode``."""
    return evaluate(systems[sid], case.at(SPEED), tp, (mode,), designs.get(sid))[mode].rms


def _main_loop(case, designs, sid, tp=0.2, outputs=CRITERIA):
    """The main route's loop: the PSD chain's closed loop."""
    return system_loop(case.at(SPEED), designs.get(sid), tp, outputs)


def _eom_setup(case, designs, sid, tp=0.2):
    """What the EOM route runs: the parameters, the readings' strings and the design's control law."""
    return mc.eom_setup(designs.get(sid), case.at(SPEED), tp)


TEST_SEED = 1  # a root of the tests' own: they do not replay the build's paths


def _seeds(systems, sid, route):
    i, k = list(systems).index(sid), ROUTES.index(route)
    return lambda r: replicate_seed(TEST_SEED, i, k, r)


def _run(case, loop, settings, seed_of, pairs=()):
    point = case.at(SPEED)
    return run_route(loop, point.delay, point.intensity, case.band_hz, settings, seed_of,
                     CRITERIA if loop.outputs[:len(CRITERIA)] == CRITERIA else None, pairs)


def _run_eom(case, setup, settings, seed_of):
    return run_eom_route(setup, case.band_hz, settings, seed_of)


def _runs(case, designs, systems, sid, settings, tp=0.2):
    """Both routes of one system at ``settings``, each from its own seeds."""
    return {"main": _run(case, _main_loop(case, designs, sid, tp), settings, _seeds(systems, sid, "main")),
            "eom": _run_eom(case, _eom_setup(case, designs, sid, tp), settings, _seeds(systems, sid, "eom"))}


def test_monte_carlo_estimator_on_a_process_of_known_variance():
    """An Ornstein-Uhlenbeck process x' = -a x + xi: its band-limited variance is known in closed form."""
    a, W, band = 6.0, 0.3, (0.1, 30.0)
    loop = ClosedLoop(np.array([[-a]]), np.array([[1.0, 0.0]]), np.array([[1.0]]), ("x",))
    settings = MonteCarloSettings(target_halfwidth=0.005)
    r = run_route(loop, 0.1, W, band, settings, lambda k: np.random.SeedSequence(7, spawn_key=(k,)))
    w1, w2 = 2 * np.pi * band[0], 2 * np.pi * band[1]
    exact = np.sqrt(W / (np.pi * a) * (np.arctan(w2 / a) - np.arctan(w1 / a)))
    rms, low, high = r.pooled(settings.confidence)["x"]
    assert low <= exact <= high
    assert halfwidth((rms, low, high)) <= settings.target_halfwidth
    inside = [lo <= exact <= hi for k in range(r.replicates) for _, lo, hi in r.replicate(k, settings.confidence).values()]
    assert 0.85 <= np.mean(inside) <= 1.0, (np.mean(inside), r.replicates)  # every replicate's own 95 % interval too


def test_monte_carlo_interval_shrinks_with_more_replicates(case, designs, systems):
    loop = _main_loop(case, designs, "sa_ic")
    short, long = (_run(case, loop, MonteCarloSettings(replicates=n, max_replicates=n), _seeds(systems, "sa_ic", "main"))
                   for n in (8, 32))
    assert (short.replicates, long.replicates) == (8, 32)
    ratio = halfwidth(long.pooled(0.95)["RSD"]) / halfwidth(short.pooled(0.95)["RSD"])
    assert 0.35 < ratio < 0.7, ratio  # one over the root of the paths: 0.5, give or take the variance estimates


def test_seeds_are_one_spawn_tree_distinct_per_system_route_and_replicate():
    root = MonteCarloSettings().seed
    tree = np.random.SeedSequence(root).spawn(13)[3].spawn(2)[1].spawn(6)[5]
    assert replicate_seed(root, 3, 1, 5).generate_state(4).tolist() == tree.generate_state(4).tolist()
    states = {tuple(replicate_seed(root, i, k, r).generate_state(4)) for i in range(13) for k in range(2) for r in range(8)}
    assert len(states) == 13 * 2 * 8
    assert seed_label(root, 3) == f"{root}/3"


def test_replicates_are_independent():
    """Neighbouring replicates' noise streams are uncorrelated (|r| within four standard errors of zero)."""
    root, n = MonteCarloSettings().seed, 20000
    streams = np.array([np.random.Generator(np.random.PCG64(replicate_seed(root, 0, 0, r))).standard_normal(n) for r in range(8)])
    corr = np.corrcoef(streams)[np.triu_indices(8, 1)]
    assert np.max(np.abs(corr)) < 4 / np.sqrt(n)


def test_monte_carlo_is_deterministic_and_its_seeds_are_what_it_draws(case, designs, systems):
    """The same seeds give the same paths, bit for bit, on either route; another system's seeds give other paths; and
    each set of eight replicates holds the frequency-domain RMS (the PSD chain) in its pooled 95 % interval, every
    criterion (with these seeds the largest distance is measured at 0.69 half-widths)."""
    settings = MonteCarloSettings(replicates=8, max_replicates=8)
    setup = _eom_setup(case, designs, "fa_ic_crx_la")
    e, f = (_run_eom(case, setup, settings, _seeds(systems, "fa_ic_crx_la", "eom")) for _ in range(2))
    assert np.array_equal(e.mean_squares, f.mean_squares)
    loop = _main_loop(case, designs, "fa_ic_crx_la")
    a, b = (_run(case, loop, settings, _seeds(systems, "fa_ic_crx_la", "main")) for _ in range(2))
    assert np.array_equal(a.mean_squares, b.mean_squares)
    other = _run(case, loop, settings, _seeds(systems, "fa_ic_cr_la", "main"))
    assert not np.any(np.isclose(other.mean_squares, a.mean_squares, rtol=1e-6, atol=0))
    other_eom = _run_eom(case, setup, settings, _seeds(systems, "fa_ic_cr_la", "eom"))
    assert not np.any(np.isclose(other_eom.mean_squares, e.mean_squares, rtol=1e-6, atol=0))
    exact = _exact_rms(case, designs, systems, "fa_ic_crx_la")
    for run in (a, other, e):
        for c, (rms, low, high) in run.pooled(0.95).items():
            assert abs(rms - exact[c]) <= 0.5 * (high - low), (c, rms, exact[c], low, high)


# The EOM route: its equations against the chain's, its integrator, its road, its preview, its estimator.

def _assert_typed_loop_is_the_chains(system, d, point, setup):
    """The EOM route's linear system (``setup``: :func:`halfcar.analysis.montecarlo.eom_setup`) against the PSD chain's
    closed loop of ``system`` with design ``d`` (None: passive) at ``point``, state by state by name, to rounding."""
    truth = truth_model(system if system.controlled else None, point)
    mine = eom.linear_system(setup)
    Cx, Cu, _ = truth.output_matrices(CRITERIA)
    A, C = (truth.A, Cx) if d is None else (truth.A - truth.B @ d.K1, Cx - Cu @ d.K1)
    rows = [truth.states.index(n) for n in mine.states]
    road = [truth.states.index(n) for n in eom.ROAD]
    assert set(truth.states) == set(mine.states) | set(eom.ROAD)
    close = lambda a, b: np.max(np.abs(a - b)) <= 1e-12 * max(1.0, np.max(np.abs(b)))  # noqa: E731
    assert close(mine.A, A[np.ix_(rows, rows)]) and close(mine.B[:, :2], A[np.ix_(rows, road)])
    assert close(mine.C, C[:, rows]) and close(mine.D[:, :2], C[:, road])
    assert close(mine.B[:, 2], truth.D[rows, truth.disturbances.index("xi_f")])  # the Padé states' input, zero without them
    if d is not None:  # the feed-forward v = K2 r enters as u = -K1 x - v
        assert close(mine.B[:, 3:], -truth.B[rows])


@pytest.mark.parametrize("sid", ["passive", "sa_ic", "sa_ic_cr_la", "fa_ic_cr", "sa_ic_crx_la", "fa_ic_crx"])
def test_the_typed_equations_give_the_chains_closed_loop(case, designs, systems, sid):
    """Two codes for one car: the EOM route's rates, typed from the parameters (imports nothing of halfcar), against
    the PSD chain's closed loop assembled from halfcar.model and halfcar.control.augment, state by state by name.
    The road under each wheel is the route's input and the chain's state: its columns are the chain's road columns.
    Each plant, each wheelbase kind, with and without look-ahead; measured to rounding (1e-12)."""
    _assert_typed_loop_is_the_chains(systems[sid], designs.get(sid), case.at(SPEED), _eom_setup(case, designs, sid))


def test_the_typed_equations_follow_the_readings(case, systems):
    """Another driver's side, the actuator stroke integrated and a third-order Padé model: still the chain's loop,
    every matrix."""
    other = case.replace(readings=Readings(driver_side="front", integral_signal="actuator_stroke", pade_order=3))
    d = design(systems["sa_ic_cr_la"], other.at(SPEED))
    _assert_typed_loop_is_the_chains(systems["sa_ic_cr_la"], d, other.at(SPEED), mc.eom_setup(d, other.at(SPEED), 0.2))


@pytest.mark.parametrize("order", range(1, 7))
def test_the_controllers_pade_model_has_the_designs_coordinates(order):
    """K1 multiplies the Padé states by name, so the route's internal model must be the design's realisation:
    its rates against halfcar.model.road's state space, every order; order 2 is eq 65 (a0 = 12/tau^2, a1 = 6/tau)."""
    from halfcar.model.road import pade_state_space

    tau = 0.128
    A, B, C, D = pade_state_space(tau, order)
    names = [f"pade{i}" for i in range(1, order + 1)]
    probe = np.eye(order + 1)
    rates = eom._pade_rates(dict(zip(names, probe[:order])), tau, order, probe[order])
    M = np.array([rates[n] for n in names])
    assert np.allclose(M[:, :order], A, rtol=1e-12, atol=1e-9) and np.allclose(M[:, order], B, rtol=1e-12)
    if order == 2:
        assert eom.pade_sections(tau, 2) == [pytest.approx((6 / tau, 12 / tau**2), rel=1e-12)]


def test_rk4_as_a_matrix_step_is_plain_rk4_on_the_equations(case, designs):
    """The matrix step against plain stage-by-stage RK4 on the typed rates (the named-state dict code), over 40 steps
    of random inputs; the lifted recursion's step averages against the matrix step's, step by step."""
    setup = _eom_setup(case, designs, "sa_ic_cr_la")
    system = eom.linear_system(setup)
    h, steps, n = 0.005, 40, len(system.states)
    rng = np.random.default_rng(3)
    e = rng.standard_normal((3, len(eom.INPUTS), steps))
    e[2, :, :-1] = e[0, :, 1:]  # a step's end is the next one's start
    f = eom.vector_rates(setup)
    x, plain = np.zeros(n), []
    for k in range(steps):
        plain.append(x)
        x = eom.rk4_step(f, x, e[0, :, k], e[1, :, k], e[2, :, k], h)
    plain = np.array(plain)
    Phi, G, Phi_y, Gy = eom.rk4_matrices(system, h)
    x, matrix = np.zeros(n), []
    for k in range(steps):
        matrix.append(x)
        x = Phi @ x + sum(g @ e[i, :, k] for i, g in enumerate(G))
    assert np.max(np.abs(np.array(matrix) - plain)) <= 1e-12 * np.max(np.abs(plain))
    lifted = eom.Lifted.of(system, h, np.arange(3 * len(eom.INPUTS)))
    E = e.reshape(3 * len(eom.INPUTS), steps)
    s, Y = np.zeros(n), []
    for b in range(steps // eom.LIFT):
        block = E[:, b * eom.LIFT:(b + 1) * eom.LIFT].T.reshape(-1)
        Y.append((lifted.O @ s + lifted.T @ block).reshape(eom.LIFT, -1))
        s = lifted.PhiL @ s + lifted.H @ block
    Y = np.concatenate(Y)
    direct = np.array([Phi_y @ plain[k] + sum(g @ e[i, :, k] for i, g in enumerate(Gy)) for k in range(steps)])
    assert np.max(np.abs(Y - direct)) <= 1e-11 * np.max(np.abs(direct))


def test_the_road_is_exact_over_a_step_and_the_rear_wheel_reads_it_tau_later(case, designs):
    """Held noise through eq 39: the profile against its closed form at every step's start and middle; its
    stationary variance (the road starts in it) against 200 000 draws; the rear input is the front input
    ``shift`` steps earlier, to the bit."""
    setup = _eom_setup(case, designs, "sa_ic_crx")
    h, shift = eom.step(setup, 0.005)
    assert shift * h == pytest.approx(setup.delay, rel=1e-15) and h <= 0.005
    p = setup.road_pole
    xi = np.random.default_rng(4).standard_normal((500, 3))
    at, mid = eom.front_road(xi, np.array([0.1, 0.0, -0.2]), p, h)
    x = np.array([0.1, 0.0, -0.2])
    for k in range(500):
        assert np.allclose(mid[k], np.exp(-p * h / 2) * x + (1 - np.exp(-p * h / 2)) / p * xi[k], rtol=1e-12, atol=1e-15)
        x = np.exp(-p * h) * x + (1 - np.exp(-p * h)) / p * xi[k]
        assert np.allclose(at[k + 1], x, rtol=1e-12, atol=1e-15)
    plan = eom.schedule(setup, 0.005, 0.0, 2000 * h)
    eta = np.random.default_rng(5).standard_normal((plan.samples, 100))
    for at in eom._inputs(setup, plan, eta):  # the steps' starts and middles
        assert np.array_equal(at[1, shift:], at[0, :-shift])
    std = eom.stationary_road_std(setup, h)
    assert std == pytest.approx(np.sqrt(case.road.sigma2), rel=1e-4)
    sample = eom.front_road(np.sqrt(setup.intensity / h) * np.random.default_rng(6).standard_normal((1, 200000)),
                            std * np.random.default_rng(7).standard_normal(200000), p, h)[0]
    assert np.std(sample[1]) == pytest.approx(std, rel=0.01)  # one step on: still stationary


def test_the_preview_taps_integrate_the_kernel_over_each_step():
    """A kernel of known integral, exp(-b s), sampled 0.25 ms apart: the taps at a step's start and middle are its
    integrals over the pieces of the window each step covers. The kernel is linear between its samples, which costs
    the trapezoid rule's (b delta)^2 / 12 = 4.7e-6 of the integral (measured: 4.7e-6)."""
    b, T, h = 30.0, 0.2, 0.00493
    s = np.linspace(0.0, T, 801)
    preview = eom.Preview("xi_f", T, np.vstack([np.exp(-b * s), 2 * np.exp(-b * s)]))
    primitive = lambda u: (1 - np.exp(-b * np.clip(u, 0, T))) / b  # noqa: E731
    for offset in (0.0, 0.5 * h):
        taps = eom.preview_taps(preview, h, offset)
        edges = np.arange(taps.shape[1] + 1) * h - offset
        assert np.allclose(taps[0], np.diff(primitive(edges)), rtol=0, atol=1e-6 * primitive(T))
        assert np.allclose(taps[1], 2 * taps[0]) and taps[0].sum() == pytest.approx(primitive(T), rel=6e-6)


def _eom_expected_rms(case, setup, dt, record=2**15):
    """What the EOM route's estimator tends to, without sampling noise: its response to one noise sample (road at
    rest), through the estimator, as a PSD of unit white noise."""
    plan = eom.schedule(setup, dt, 0.0, record * eom.step(setup, dt)[0])
    eta = np.zeros((plan.samples, 1))
    eta[1 + plan.shift + plan.ahead + 5, 0] = 1.0  # after the preview's look-ahead: the whole response is recorded
    y = eom.simulate(setup, plan, eta)[:, :, 0]
    spectrum = np.abs(np.fft.rfft(y, axis=1)) ** 2
    ms = y.shape[1] * (spectrum @ eom.band_weights(y.shape[1], plan.h, case.band_hz))
    return dict(zip(CRITERIA, np.sqrt(ms) * np.array([scale(c) for c in CRITERIA])))


@pytest.mark.parametrize("sid", ["passive", "sa_ic", "sa_ic_cr_la", "fa_ic_la", "fa_ic_cr", "sa_ic_crx_la", "fa_ic_crx_la"])
def test_the_eom_route_converges_to_the_frequency_domain_rms(case, designs, systems, sid):
    """The convergence check of the EOM route's step, without sampling noise. At the build's step (tau / 26,
    4.93 ms) halving it moves no band RMS by more than 0.05 % (measured: FTD of the fully active look-ahead
    designs, 0.048 %; the others 0.03 % or less); from 7 ms it moves them by up to 0.19 %. At the build's step
    the route meets the PSD chain's exact-road RMS to the same 0.05 %."""
    truth = _exact_rms(case, designs, systems, sid)
    setup = _eom_setup(case, designs, sid)
    dt = MonteCarloSettings().eom_dt
    coarse, fine = (_eom_expected_rms(case, setup, step) for step in (dt, dt / 2))
    for c in CRITERIA:
        assert coarse[c] == pytest.approx(fine[c], rel=5e-4), (c, coarse[c] / fine[c] - 1)
        assert coarse[c] == pytest.approx(truth[c], rel=5e-4), (c, coarse[c] / truth[c] - 1)
        assert fine[c] == pytest.approx(truth[c], rel=1e-4), (c, fine[c] / truth[c] - 1)


def _expected_band_rms(loop, case, settings=MonteCarloSettings()):
    """What the main route's estimator tends to: the recursion's response to one noise sample, squared and summed
    over the band."""
    d = mc.discretise(loop, case.at(SPEED).delay, settings.dt, len(CRITERIA))
    steps = 8192 * mc.LIFT
    rows, base = mc._noise_rows(d, steps)
    impulse = np.zeros((rows, 1))
    impulse[base + 100, 0] = 1.0
    y = mc._simulate(d, mc._signals(d, impulse, steps, base, 1.0), 0)[:len(CRITERIA), :, 0]
    H = np.fft.rfft(y, axis=1)
    weights = mc.band_weights(steps, d.dt, case.band_hz) * steps**2 / 2  # |H|^2 weighted as a PSD of unit white noise
    W = case.at(SPEED).intensity
    ms = 2 * W / (steps * d.dt) * (np.abs(H) ** 2 @ weights)
    return dict(zip(CRITERIA, np.sqrt(ms) * np.array([scale(c) for c in CRITERIA])))


@pytest.mark.parametrize("sid", ["passive", "fa_ic_la", "sa_ic_crx_la", "fa_ic_cr_la"])
def test_the_simulation_tends_to_the_frequency_domain_rms(case, designs, systems, sid):
    """No noise: the main route's impulse response through its estimator (held noise, quadratic preview, step
    averages) against the PSD chain. Measured at dt = 7 ms: the tyre deflections low by up to 0.07 % (aliasing
    the step average leaves), the others within 0.01 %."""
    truth = _exact_rms(case, designs, systems, sid)
    expected = _expected_band_rms(_main_loop(case, designs, sid), case)
    for c in CRITERIA:
        tol = 1.0e-3 if c in ("FTD", "RTD") else 1.5e-4
        assert expected[c] == pytest.approx(truth[c], rel=tol), (c, expected[c] / truth[c] - 1)


@pytest.mark.parametrize("sid", ["sa_ic_crx_la", "fa_ic_cr"])
def test_pooled_intervals_hold_the_frequency_value(case, designs, systems, sid):
    """Both routes at the build's settings: every pooled interval within the target, and (at 99.9 %, so that
    twenty intervals do not fail by chance) holding the frequency-domain RMS."""
    truth = _exact_rms(case, designs, systems, sid)
    settings = MonteCarloSettings()
    for route, r in _runs(case, designs, systems, sid, settings).items():
        assert r.replicates >= settings.replicates
        assert r.worst_halfwidth(settings.confidence) <= settings.target_halfwidth
        for c, (rms, low, high) in r.pooled(0.999).items():
            assert low <= truth[c] <= high, (route, c, rms / truth[c] - 1)


def test_the_eom_route_sees_the_pade_error_on_the_true_delay(case, designs, systems):
    """FA+IC+Cr+LA (designed on the Padé model) on the true delay: the route's RMS differs from the design's own road
    (mode paper) by the Padé error the PSD chain computes, exact minus paper, within the route's 99.9 % interval;
    where that error is large (RTD +85 %, RSD +38 %, HPA +49 %) the interval excludes the design's own road."""
    sid = "fa_ic_cr_la"
    exact, paper = _exact_rms(case, designs, systems, sid), _exact_rms(case, designs, systems, sid, mode="paper")
    r = _run_eom(case, _eom_setup(case, designs, sid), MonteCarloSettings(), _seeds(systems, sid, "eom"))
    pade_error = {"RTD": 0.85, "RSD": 0.38, "HPA": 0.49}  # exact / paper - 1, measured 0.847, 0.375, 0.493
    for c, (rms, low, high) in r.pooled(0.999).items():
        assert low <= exact[c] <= high, (c, rms, exact[c], paper[c])
        if c in pade_error:
            assert exact[c] / paper[c] - 1 == pytest.approx(pade_error[c], abs=0.01) and not low <= paper[c] <= high, c


@pytest.mark.slow
def test_no_bias_at_a_tenth_of_a_percent(case, designs, systems):
    """Many more paths (half-width 0.4 %): each route agrees with the PSD chain within its 99.9 % interval widened by
    the discretisation's known bias (the main route's 0.1 %, test_the_simulation_tends_to_the_frequency_domain_rms;
    the EOM route's 0.05 %, test_the_eom_route_converges_to_the_frequency_domain_rms)."""
    sid = "fa_ic_crx_la"
    truth = _exact_rms(case, designs, systems, sid)
    for route, r in _runs(case, designs, systems, sid, MonteCarloSettings(target_halfwidth=0.004)).items():
        bias = {"main": 1e-3, "eom": 5e-4}[route]
        for c, (rms, low, high) in r.pooled(0.999).items():
            assert low * (1 - bias) <= truth[c] <= high * (1 + bias), (route, c, rms / truth[c] - 1)


def test_the_eom_route_refuses_a_law_on_states_its_car_has_not():
    car = eom.Car(*range(1, 16))
    law = eom.Law(("x", "x_dot", "lpf1"), np.zeros((2, 3)))
    with pytest.raises(ValueError, match="lpf1"):
        eom.Setup("fully_active", car, 20.0, 0.15, 9e-6, law=law)
    with pytest.raises(ValueError, match="needs"):
        eom.Setup("slow_active", car, 20.0, 0.15, 9e-6)


def test_progress_is_reported_while_a_route_runs(case, designs, systems):
    texts = []
    loop = _main_loop(case, designs, "sa_ic")
    settings = MonteCarloSettings(replicates=40, max_replicates=40)
    run_route(loop, case.at(SPEED).delay, case.at(SPEED).intensity, case.band_hz, settings,
              _seeds(systems, "sa_ic", "main"), CRITERIA, progress=Throttled(texts.append, interval=0.0), label="sa_ic main")
    assert len(texts) >= 40 // (mc.MAX_PATHS // settings.paths) and texts[-1] == "sa_ic main: 40 replicates so far"
    calls = []
    throttled = Throttled(calls.append, interval=3600.0)
    throttled("not yet")
    throttled("now", force=True)
    assert calls == ["now"]


def test_wilson_interval_by_hand():
    """8 of 10 at 95 %: z = 1.959964, centre (0.8 + z^2/20) / (1 + z^2/10) = 0.7167402, half-width
    z sqrt(0.016 + z^2/400) / (1 + z^2/10) = 0.2265777: (0.4901625, 0.9433179)."""
    low, high = wilson_interval(8, 10, 0.95)
    assert low == pytest.approx(0.4901625, abs=1e-7) and high == pytest.approx(0.9433179, abs=1e-7)
    assert wilson_interval(0, 20)[0] == 0.0 and wilson_interval(20, 20)[1] == 1.0
    assert t_interval([1.0, 2.0, 3.0], 0.95) == pytest.approx((2.0, 2.0 - 4.302653 / np.sqrt(3), 2.0 + 4.302653 / np.sqrt(3)))


def test_coverage_table_counts_the_replicate_intervals():
    rows = [{"route": route, "inside": k < hits} for route, hits in (("main", 19), ("eom", 17)) for k in range(20)]
    table = coverage_table(pd.DataFrame(rows), 0.95).set_index("route")
    assert table.loc["main", "inside"] == 19 and table.loc["eom", "coverage"] == pytest.approx(0.85)
    assert (table.loc["eom", "wilson_low"], table.loc["eom", "wilson_high"]) == pytest.approx(wilson_interval(17, 20))


@pytest.mark.parametrize("sid", ["sa_ic", "fa_ic_cr_la", "fa_ic_crx_la"])
def test_actuator_cost_three_routes_agree(case, designs, systems, sid):
    """Covariance (time domain, exact), the frequency engine's cross-spectra (a wide grid) and the simulation's
    point samples (full band, 64 paths). Measured over 6 x 1024 paths of FA+IC+Crx+LA at dt = 7 ms, the simulated
    mean power of the front actuator sits 0.07 % of the RMS power above the covariance's (the held noise's own high
    frequencies), so the check is the 99.9 % interval (six checks at 95 % would fail by chance one run in four)
    widened by 0.1 % of the RMS power; the RMS power (a fourth moment: its paths scatter widely) by its own 99.9 %
    interval widened by 0.1 %. The earlier check (95 % interval widened by 2 %, RMS power within 8 %) was looser."""
    tp = 0.2 if systems[sid].look_ahead else 0.0
    cov = actuator_cost(case.at(SPEED), designs[sid], tp)
    spec = spectral_actuator_cost(case.replace(omega=frequency_grid((1e-4, 1e4), 30000)).at(SPEED), designs[sid], tp)
    pairs = tuple(pair for _, pair in mc.ACTUATORS)
    loop = system_loop(case.at(SPEED), designs[sid], tp, CRITERIA + mc.ACTUATOR_SIGNALS)
    sim = _run(case, loop, MonteCarloSettings(replicates=16, max_replicates=16), _seeds(systems, sid, "main"), pairs)
    power = {row["actuator"]: row for row in mc._power_rows(sid, sim, 0.999)}
    for row_c, row_s in zip(cov, spec):
        for key in ("force_rms_N", "stroke_rate_rms_m_s", "power_rms_W"):
            assert row_s[key] == pytest.approx(row_c[key], rel=1e-4), key
        assert row_s["power_mean_W"] == pytest.approx(row_c["power_mean_W"], rel=1e-4, abs=1e-5 * row_c["power_rms_W"])
        p = power[row_c["actuator"]]
        allowance = 0.001 * row_c["power_rms_W"]
        assert p["ci_low"] - allowance <= row_c["power_mean_W"] <= p["ci_high"] + allowance, (p, row_c)
        assert p["rms_ci_low"] * (1 - 1e-3) <= row_c["power_rms_W"] <= p["rms_ci_high"] * (1 + 1e-3), (p, row_c)
