"""Time domain: RK4 order, exact discretisation, step checks, the bump response."""

import numpy as np
import pytest
import scipy.linalg as sla

from halfcar.analysis.psd import system_loop
from halfcar.model.criteria import CRITERIA
from halfcar.analysis.simulate import StepError, bump_response, check_step, foh_simulate, integrator_check, peak_table, preview_signal, rk4
from halfcar.control.synthesis import design


@pytest.fixture(scope="module")
def closed_loop_A(case):
    d = design("sa_ic", case.at(10.0))
    return d.Ac, d.model.D[:, 0]


def exact_sine_response(A, b, w, t):
    """x' = A x + b sin(w t), x(0) = 0, in closed form."""
    z = np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, b)
    xp = lambda tt: np.imag(np.outer(np.exp(1j * w * tt), z))  # noqa: E731
    return xp(t) - np.array([sla.expm(A * tk) @ xp(np.array([0.0]))[0] for tk in t])


def test_rk4_converges_at_fourth_order(closed_loop_A):
    A, b = closed_loop_A
    w, T = 2 * np.pi * 1.5, 0.5
    errors = []
    for steps in (200, 400, 800):
        dt = T / steps
        t_half = np.arange(2 * steps + 1) * dt / 2
        X = rk4(A, np.outer(np.sin(w * t_half), b), dt)
        exact = exact_sine_response(A, b, w, np.array([T]))[0]
        errors.append(np.abs(X[-1] - exact).max() / np.abs(exact).max())
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 3.85) and np.all(orders < 4.15), orders


def test_foh_is_exact_for_piecewise_linear_input(closed_loop_A):
    A, b = closed_loop_A
    dt, n = 0.01, 60
    ramp = np.minimum(np.arange(n + 1) * dt, 0.3)  # linear then constant, breakpoint on the grid
    X = foh_simulate(A, np.outer(ramp, b), dt)
    # reference: the same recursion with a 10x finer grid of the same piecewise-linear input
    fine = np.minimum(np.arange(10 * n + 1) * dt / 10, 0.3)
    Xf = foh_simulate(A, np.outer(fine, b), dt / 10)[::10]
    assert np.abs(X - Xf).max() <= 1e-10 * np.abs(Xf).max()


def test_step_outside_the_stability_region_is_refused(closed_loop_A):
    A, _ = closed_loop_A
    fastest = np.abs(np.linalg.eigvals(A)).max()
    assert check_step(A, 0.5 / fastest) < 1.0
    with pytest.raises(StepError, match="unstable"):
        check_step(A, 3.0 / fastest)


@pytest.mark.parametrize("sid", [None, "sa_ic", "sa_ic_cr_la", "fa_ic_cr_la", "fa_ic_crx_la"])
def test_bump_rk4_matches_a_fine_exact_discretisation(case, bump, sid):
    """The pipeline's integrator check (bump_integrator_check.csv). The bump's white noise has kinks (bump start
    and end) off the grid, which limit RK4 to about 1e-4 relative at the chosen step. The FOH reference at dt/8
    is good to a few 1e-6 of the peak: at dt/16 the check reports the same difference within 4e-6 (measured:
    at most 1.9e-6, SA+IC RTD), well below the 1e-4 it checks."""
    d = design(sid, case.at(10.0)) if sid else None
    rows = integrator_check(case.at(10.0), bump, d, 0.3)
    finer = integrator_check(case.at(10.0), bump, d, 0.3, refine=16)
    assert [r["signal"] for r in rows] == list(CRITERIA) and {r["system"] for r in rows} == {sid or "passive"}
    for row, other in zip(rows, finer, strict=True):
        assert 1e-7 < row["max_abs_diff_rel"] <= 1e-4, row
        assert abs(other["max_abs_diff_rel"] - row["max_abs_diff_rel"]) <= 4e-6, row["signal"]
        assert row["reference_dt_s"] == pytest.approx(row["dt_s"] / 8)


def test_bump_response_returns_to_rest_and_settles(case, bump):
    d = design("sa_ic_cr_la", case.at(10.0))
    r = bump_response(case.at(10.0), bump, 10.0, d, 0.3)
    for name, y in r.outputs.items():
        assert abs(y[-1]) < 1e-4 * np.abs(y).max(), name
    # the rear wheel meets the bump tau = L / v after the front
    tau = case.at(10.0).delay
    assert r.time[np.argmax(r.road_rear)] - r.time[np.argmax(r.road_front)] == pytest.approx(tau, abs=r.dt)
    rows = peak_table([r])
    assert not any(row["censored"] for row in rows)
    short = peak_table([bump_response(case.at(10.0), bump, 1.2, None)])
    assert any(row["censored"] for row in short)  # the passive car has not settled 1.2 s into the run


def test_preview_quadrature_converges(case, bump):
    d = design("sa_ic_cr_la", case.at(10.0))
    coarse = bump_response(case.at(10.0), bump, 2.0, d, 0.3)
    finer = bump_response(case.at(10.0), bump, 2.0, d, 0.3, dt=coarse.dt / 2)
    y, z = coarse.outputs["FSD"], finer.outputs["FSD"][::2][: coarse.outputs["FSD"].size]
    assert np.abs(y - z).max() < 1e-4 * np.abs(z).max()


@pytest.mark.parametrize("sid", ["sa_ic_cr_la", "fa_ic_crx_la"])
def test_time_domain_sine_matches_the_frequency_response(case, sid):
    """A sinusoidal front white noise (the rear one the same, delayed by tau): after the transient, the RK4
    response with the preview computed from the known road ahead equals the frequency engine's response."""
    speed, tp, f = 20.0, 0.2, 1.7
    w = 2 * np.pi * f
    d = design(sid, case.at(speed))
    loop = system_loop(case.at(speed), d, tp)
    tau = case.at(speed).delay
    delays = (0.0, tau)
    dt = 1e-3
    t = np.arange(2 * 12000 + 1) * dt / 2

    def noise(c, times):
        return np.sin(w * (times - delays[c]))

    r = preview_signal(loop, noise, t, dt / 2)
    forcing = np.stack([noise(0, t), noise(1, t)], axis=1) @ loop.D.T - r @ loop.G.T
    X = rk4(loop.A, forcing, dt)
    Y = X @ loop.C.T - r[::2] @ loop.Cr.T
    resp = loop.response(np.array([w]))[0]  # per unit noise, channels (front, rear)
    H = resp[:, 0] + resp[:, 1] * np.exp(-1j * w * tau)
    tt = t[::2][-2000:]
    expected = np.imag(np.outer(np.exp(1j * w * tt), H))
    assert np.abs(Y[-2000:] - expected).max() <= 2e-4 * np.abs(expected).max()
