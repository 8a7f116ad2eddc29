"""Property tests on random, physically valid vehicles (hypothesis).

Each parameter of ``data/paper/vehicle.yaml`` is scaled independently by a
factor in [0.6, 1.4] (masses, inertia, stiffnesses, dampers, geometry, the
actuator filter), and the invariants below must hold for every such car:

* the passive car is asymptotically stable;
* the Riccati solution of every design is symmetric positive semidefinite and
  its closed loop is stable;
* the band RMS of every system in every evaluation mode agree with the
  hand-typed models of ``tests/support/independent.py`` (their own LQR, preview vector
  and closed-loop PSD, through ``tests/support/handmade.py``) on the same car,
  speed, preview time and grid, to a measured tolerance; on the pipeline's grid
  the spectra guards, the convergence check included, pass;
* on its own design model (the "paper" evaluation road of
  :func:`halfcar.analysis.evaluation.road_mode`), look-ahead preview never increases
  the cost ``J = E[x'Qx + u'Ru + 2x'Nu]`` the controller minimises. ``J``
  comes from the exact covariance (:mod:`halfcar.analysis.covariance`); ``J(0)`` is
  checked against its closed form ``W tr(D' P D)`` and ``J(t_p)`` against the
  closed form of LQ preview on the hand-typed design, itself checked at the
  paper's car against independent.py's wide-band PSD route, so that the
  monotonicity is not tested on a wrong ``J``. Windows up to 0.6 s (the
  slow-active one found the covariance route's old loss of accuracy over long
  windows).
"""

from __future__ import annotations

from dataclasses import asdict

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import DATA
from halfcar.model.case import frequency_grid
from halfcar.model.criteria import CRITERIA
from halfcar.analysis.evaluation import evaluate, road_mode
from halfcar.model.models import passive
from halfcar.analysis.moments import lq_cost
from halfcar.model.params import Vehicle
from halfcar.model.road import INDEPENDENT
from halfcar.control.synthesis import design
from support import independent as ind
from support import handmade

NOMINAL = yaml.safe_load((DATA / "vehicle.yaml").read_text())
SETTINGS = settings(max_examples=20, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow,
                                                                                           HealthCheck.function_scoped_fixture])


def _vehicle(factors: dict) -> Vehicle:
    values = {k: v * factors[k] for k, v in NOMINAL.items()}
    values["zeta_c"] = min(values["zeta_c"], 1.0)  # a damping ratio stays in (0, 1]
    return Vehicle(**values)


vehicles = st.fixed_dictionaries({k: st.floats(0.6, 1.4) for k in NOMINAL}).map(_vehicle)
speeds = st.floats(5.0, 30.0)


def case_of(car, case):
    return case.replace(vehicle=car)


@SETTINGS
@given(car=vehicles)
def test_passive_car_is_stable_with_the_hand_typed_model_s_eigenvalues(car):
    """Any car within +-40 % of the paper's: stable, and its eigenvalues those of tests/support/independent.py's
    hand-typed matrix to 1e-13 relative (measured 4.5e-15 at worst over 300 such cars)."""
    ours, theirs = ind.matched_eigenvalues(passive(car).A, ind.rigid(asdict(car))[0])
    assert np.max(np.abs(ours - theirs) / np.abs(theirs)) < 1e-13
    assert ours.real.max() < 0


@SETTINGS
@given(car=vehicles, speed=speeds, sid=st.sampled_from(["sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr", "fa_ic_crx"]))
def test_riccati_solution_is_symmetric_positive_semidefinite(case, car, speed, sid):
    d = design(sid, case_of(car, case).at(speed))
    P = d.P
    scale = np.abs(P).max()
    assert np.all(np.isfinite(P))
    assert np.linalg.eigvalsh(0.5 * (P + P.T))[0] >= -1e-9 * scale
    assert ind.riccati_residual(d.model.A, d.model.B, d.Q, d.R, d.N, P) < 1e-10
    assert np.linalg.eigvals(d.model.A - d.model.B @ d.K1).real.max() < 0


# Every system the hand-typed models of tests/support/independent.py cover (the whole systems table at the default
# readings: Padé order 2, HPA weighted), listed here rather than read from the package.
HAND_MADE = ["passive", "sa_ic", "sa_ic_la", "sa_ic_cr", "sa_ic_cr_la", "sa_ic_crx", "sa_ic_crx_la",
             "fa_ic", "fa_ic_la", "fa_ic_cr", "fa_ic_cr_la", "fa_ic_crx", "fa_ic_crx_la"]
# The independent preview vector is one expm per frequency, so the band RMS are compared on a coarser grid than the
# pipeline's (same band); the package's convergence guard passes on it for every car measured (650 random cars).
COARSE_N = 500
# Worst relative disagreement of a band RMS, measured over 400 random cars, speeds, preview times, systems and modes
# drawn like the strategies below: 1.3e-12; over 250 corner cases (every factor 0.6 or 1.4, v = 5 or 30 m/s,
# t_p = 0.01 or 0.5 s): 1.0e-11 (Padé designs at 30 m/s, whose delay states are fast). Bound: 5 times the corner value.
RMS_TOLERANCE = 5e-11


@pytest.mark.parametrize("sid", HAND_MADE)
@settings(SETTINGS, max_examples=4)  # 4 per system, 52 in all: about 6 s
@given(car=vehicles, speed=speeds, preview_time=st.floats(0.01, 0.5), mode=st.sampled_from(["paper", "pade", "exact"]))
def test_band_rms_agrees_with_the_hand_typed_models(case, car, speed, preview_time, sid, mode):
    """Band RMS (0.1-30 Hz) of ``evaluate`` against tests/support/independent.py on the same car, speed and grid: the
    hand-typed models, independent.py's LQR, its preview vector (expm per frequency) and closed-loop PSD on the
    road of the evaluation mode (tests/support/handmade.py). On the pipeline's grid the spectra guards, the
    convergence check included, must pass too."""
    c = case_of(car, case)
    evaluate(sid, c.at(speed), preview_time, (mode,))  # guards on the pipeline's grid
    coarse = c.replace(omega=frequency_grid(c.band_hz, COARSE_N))
    ours = evaluate(sid, coarse.at(speed), preview_time, (mode,))[mode].rms
    s = handmade.spec(sid)
    loop = handmade.independent_loop(sid, asdict(car), c.weights[s.plant] if s.controlled else None, c.road.alpha, speed)
    f_hz = coarse.omega / (2.0 * np.pi)
    theirs = ind.rms(f_hz, handmade.psd(loop, handmade.road_of(s, mode), preview_time, c.road.alpha, c.road.sigma2,
                                        speed, f_hz))
    for crit in CRITERIA:
        assert ours[crit] == pytest.approx(theirs[crit], rel=RMS_TOLERANCE, abs=0), (sid, mode, crit)


# J(t_p) of the package (its covariance route) against the closed form of tests/support/handmade.preview_cost on
# independent.py's design, for t_p up to 0.6 s. Worst relative disagreement measured over cars within +-30 %, 10 and
# 25 m/s, t_p 0.2 and 0.6 s: slow-active 5e-12, fully active 1e-12; the bound is 5e-11. (The covariance route integrates
# each preview window with decaying exponentials only; it once carried the window with e^{-A_c' s}, whose rounding
# grew like e^{|lambda_min(A_c)| t_p} and cost the slow-active design 5.8e-3 at t_p = 0.6 s.)
COST_CASES = [("sa_ic_la", 0.6, 5e-11), ("fa_ic_la", 0.6, 5e-11)]


@pytest.mark.parametrize("sid,longest,tolerance", COST_CASES)
@SETTINGS
@given(car=vehicles, speed=speeds, data=st.data())
def test_preview_never_increases_the_design_cost(case, car, speed, data, sid, longest, tolerance):
    """On its own design road, look-ahead preview never raises the cost J of eq 74 the controller minimises.
    J(0) is checked against its closed form W tr(D' P D) with the package's P, J(t_p) against the closed form of
    LQ preview of white noise on independent.py's design (handmade.preview_cost), so that the monotonicity is not
    tested on a wrong J."""
    preview_time = data.draw(st.floats(0.01, longest), label="preview_time")
    c = case_of(car, case)
    d = design(sid, c.at(speed))
    road = road_mode(d.system, "paper", c.readings.pade_order)
    assert road == INDEPENDENT  # the design road of a look-ahead design without wheelbase preview
    intensity = c.at(speed).intensity
    j0 = lq_cost(c.at(speed), road, d, 0.0)
    closed_form = intensity * float(np.trace(d.model.D.T @ d.P @ d.model.D))
    assert j0 == pytest.approx(closed_form, rel=1e-8)
    jp = lq_cost(c.at(speed), road, d, preview_time)
    loop = handmade.independent_loop(sid, asdict(car), c.weights[d.system.plant], c.road.alpha, speed)
    assert jp == pytest.approx(handmade.preview_cost(loop, preview_time, intensity), rel=tolerance, abs=0)
    assert jp <= j0 * (1 + 1e-9)


# At the paper's car, v = 20 m/s, t_p = 0.2 s, the package's J and the closed form of handmade.preview_cost against
# independent.lq_cost of the hand-typed loop's PSDs on 2000 log-spaced points over 1e-6 to 1e4 Hz (plus the 1/w^2 tail):
# measured 6.2e-9 (sa_ic_la) and 4.2e-9 (fa_ic_la), the grid's error (1000 points: 2e-7); bound 3e-8.
WIDE_F_HZ = np.geomspace(1e-6, 1e4, 2000)
WIDE_TOLERANCE = 3e-8


@pytest.mark.parametrize("sid", ["sa_ic_la", "fa_ic_la"])
def test_design_cost_with_preview_agrees_with_the_wide_band_psd(case, sid):
    """J(t_p) of eq 74 with 0.2 s of preview: the package's covariance route, and the closed form used above, against
    the frequency-domain route of tests/support/independent.py (closed_loop_psd of the weighted signals and both inputs with
    the preview vector by expm per frequency, integrated by lq_cost over a wide band), on independent.py's design."""
    speed, tp = 20.0, 0.2
    d = design(sid, case.at(speed))
    w = case.weights[d.system.plant]
    loop = handmade.independent_loop(sid, asdict(case.vehicle), w, case.road.alpha, speed)
    theirs = handmade.wide_band_lq_cost(loop, "independent", tp, case.road.alpha, case.road.sigma2, speed, w, WIDE_F_HZ)
    assert lq_cost(case.at(speed), INDEPENDENT, d, tp) == pytest.approx(theirs, rel=WIDE_TOLERANCE, abs=0)
    closed = handmade.preview_cost(loop, tp, case.at(speed).intensity)
    assert closed == pytest.approx(theirs, rel=WIDE_TOLERANCE, abs=0)


def test_slow_active_design_cost_over_a_long_window(case):
    """The case that found the covariance route's loss of accuracy over long windows (5.8e-3 off, and J < 0 at
    t_p = 1 s): sa_ic_la at the paper's car, v = 20 m/s, t_p = 0.6 and 1.0 s, against the closed form."""
    for tp in (0.6, 1.0):
        check_long_window(case, tp)


def check_long_window(case, tp):
    speed = 20.0
    d = design("sa_ic_la", case.at(speed))
    loop = handmade.independent_loop("sa_ic_la", asdict(case.vehicle), case.weights["slow_active"], case.road.alpha, speed)
    closed = handmade.preview_cost(loop, tp, case.at(speed).intensity)
    assert lq_cost(case.at(speed), INDEPENDENT, d, tp) == pytest.approx(closed, rel=COST_CASES[0][2], abs=0)


def test_nominal_preview_cost_drops_measurably(case):
    """The property above is not vacuous: at the paper's values, 0.2 s of preview lowers J by several per cent."""
    for sid in ("sa_ic_la", "fa_ic_la"):
        d = design(sid, case.at(20.0))
        road = road_mode(d.system, "paper", case.readings.pade_order)
        assert lq_cost(case.at(20.0), road, d, 0.2) < 0.95 * lq_cost(case.at(20.0), road, d, 0.0)
