"""Time response to the sine bump (paper section 4.2, eqs 48-51).

The truth model (see :mod:`halfcar.control.augment`) is driven by the white-noise
inputs that reproduce the bump exactly through the road shaping filters,
``xi = w' + alpha v w``: the front wheel meets the bump ``Lb1 / v`` after the
start, the rear wheel exactly ``tau = L / v`` later; the controller's Padé
states (wheelbase preview) are driven by the front input only.

The preview vector of eq 83, ``r(t) = sum_c int_0^T_c e^{A_c' s} P D_c xi_c(t + s) ds``
over each previewed channel's window, is evaluated by composite Simpson
quadrature on precomputed kernels ``e^{A_c' s_k} P D_c``, from the known road
ahead (the adjoint ODE ``r' = -A_c' r + ...`` is anti-stable and is never
integrated forward). The step is chosen from the fastest closed-loop eigenvalue and the
bump period, then checked against the RK4 stability region.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import scipy.linalg as sla

from ..model.case import OperatingPoint
from ..model.criteria import CRITERIA, scale
from .engine import ClosedLoop
from ..model.params import Bump
from .psd import simpson_weights, system_loop
from ..model.road import bump_profile, bump_white_noise
from ..control.synthesis import Design

# |lambda| * dt at the fastest closed-loop pole: well inside the RK4 stability
# region (which reaches 2.78 on the real axis), small enough for 1e-6 accuracy.
STEP_FACTOR = 0.25
STEPS_PER_BUMP = 200


class StepError(ValueError):
    """The integration step is outside the RK4 stability region."""


def rk4_amplification(z: np.ndarray) -> np.ndarray:
    """RK4 stability function ``R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24``."""
    return 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24


def check_step(A: np.ndarray, dt: float, context: str = "simulation") -> float:
    """Largest ``|R(lambda dt)|`` over the eigenvalues of ``A``; raise if any is >= 1."""
    lam = np.linalg.eigvals(A)
    amp = np.abs(rk4_amplification(lam * dt))
    worst = float(amp.max())
    if worst >= 1.0:
        fastest = float(np.abs(lam).max())
        raise StepError(
            f"{context}: RK4 step {dt:.3g} s is unstable for the fastest pole |lambda| = {fastest:.4g} 1/s "
            f"(|R(lambda dt)| = {worst:.4g}); use dt < {2.5 / fastest:.3g} s"
        )
    return worst


def rk4_matrices(A: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """One classical RK4 step of ``x' = A x + g(t)`` as ``x+ = Phi x + W0 g0 + Wm g_half + W1 g1``.

    For a linear system the four stages are linear in ``x`` and the samples of
    ``g`` at the step's start, middle and end; applying the stages to identity
    matrices gives the step's matrices, so a run is one matrix-vector product
    per step with exactly RK4's arithmetic.
    """
    n = A.shape[0]
    eye, zero = np.eye(n), np.zeros((n, n))
    h = 0.5 * dt

    def step(x, g0, gm, g1):
        k1 = A @ x + g0
        k2 = A @ (x + h * k1) + gm
        k3 = A @ (x + h * k2) + gm
        k4 = A @ (x + dt * k3) + g1
        return x + (dt / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)

    return step(eye, zero, zero, zero), step(zero, eye, zero, zero), step(zero, zero, eye, zero), step(zero, zero, zero, eye)


def recurse(Phi: np.ndarray, F: np.ndarray, x0: np.ndarray | None = None) -> np.ndarray:
    """``x[k+1] = Phi x[k] + F[k]`` from ``x[0] = x0`` (zero): states at the ``len(F) + 1`` steps."""
    out = np.empty((F.shape[0] + 1, Phi.shape[0]))
    out[0] = 0.0 if x0 is None else x0
    PhiT = Phi.T
    for k in range(F.shape[0]):
        out[k + 1] = out[k] @ PhiT + F[k]
    return out


def rk4(A: np.ndarray, forcing: np.ndarray, dt: float, x0: np.ndarray | None = None) -> np.ndarray:
    """Classical RK4 for ``x' = A x + g(t)`` with ``g`` sampled every ``dt / 2``.

    ``forcing`` has shape ``(2 N + 1, n)``: samples at ``t_0, t_0 + dt/2, ...``.
    Returns the states at the ``N + 1`` full steps, shape ``(N + 1, n)``.
    """
    if forcing.shape[0] % 2 != 1:
        raise ValueError("forcing must have 2 N + 1 samples (full and half steps)")
    Phi, W0, Wm, W1 = rk4_matrices(A, dt)
    F = forcing[:-1:2] @ W0.T + forcing[1::2] @ Wm.T + forcing[2::2] @ W1.T
    return recurse(Phi, F, x0)


def foh_discretise(A: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact discretisation of ``x' = A x + g`` with ``g`` linear between samples.

    Returns ``(Phi, G0, G1)`` with ``x[k+1] = Phi x[k] + G0 g[k] + G1 g[k+1]``.
    """
    n = A.shape[0]
    big = np.zeros((3 * n, 3 * n))
    big[:n, :n] = A * dt
    big[:n, n : 2 * n] = np.eye(n) * dt
    big[n : 2 * n, 2 * n :] = np.eye(n)
    E = sla.expm(big)
    Phi = E[:n, :n]
    Gamma1 = E[:n, n : 2 * n]  # int_0^dt e^{A s} ds
    Gamma2 = E[:n, 2 * n :]  # int_0^dt e^{A (dt - s)} s / dt ds
    return Phi, Gamma1 - Gamma2, Gamma2


def foh_simulate(A: np.ndarray, forcing: np.ndarray, dt: float) -> np.ndarray:
    """States at every sample of ``forcing`` (spacing ``dt``) by the exact FOH recursion."""
    Phi, G0, G1 = foh_discretise(A, dt)
    return recurse(Phi, forcing[:-1] @ G0.T + forcing[1:] @ G1.T)


def choose_step(A: np.ndarray, bump_period: float) -> float:
    """Step ``dt`` (s): the smaller of ``STEP_FACTOR / max|lambda|`` and ``bump_period / STEPS_PER_BUMP``."""
    fastest = float(np.abs(np.linalg.eigvals(A)).max())
    return min(STEP_FACTOR / fastest, bump_period / STEPS_PER_BUMP)


def preview_kernels(K: np.ndarray, H: np.ndarray, window: float, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """Nodes ``s`` over ``[0, window]`` (an even number of intervals, about ``spacing`` apart) and the
    Simpson-weighted kernels ``w_k e^{K s_k} H`` of eq 83, shape (nodes, kernel states)."""
    intervals = max(2, int(np.ceil(window / spacing)))
    intervals += intervals % 2
    h = window / intervals
    step = sla.expm(K * h)
    kernels = np.empty((intervals + 1, H.size))
    kernels[0] = H
    for k in range(intervals):
        kernels[k + 1] = step @ kernels[k]
    nodes = np.arange(intervals + 1) * h
    return nodes, kernels * simpson_weights(nodes)[:, None]


def preview_signal(loop: ClosedLoop, noise: Callable[[int, np.ndarray], np.ndarray], t: np.ndarray, spacing: float,
                   support: Callable[[int, float], tuple[float, float]] | None = None) -> np.ndarray:
    """``r(t)`` of eq 83 at the times ``t`` from the known future white noises ``noise(channel, times)``.

    ``support(channel, window)`` may bound the times where the channel's
    previewed noise is nonzero (a bump), so the quadrature runs only there.
    """
    r = np.zeros((t.size, loop.K.shape[0]))
    for c in loop.previewed():
        window = float(loop.windows[c])
        s, kernels = preview_kernels(loop.K, loop.H[:, c], window, spacing)
        rows = np.arange(t.size)
        if support is not None:
            lo, hi = support(c, window)
            rows = np.nonzero((t >= lo - window) & (t <= hi))[0]
        if rows.size:
            r[rows] += noise(c, t[rows, None] + s[None, :]) @ kernels
    return r


@dataclass(frozen=True)
class BumpResponse:
    """Time histories on the full-step grid: time (s), road (m), outputs (reporting units: m, HPA in g).

    ``exit_time`` is when the bump has left the rear wheel (s).
    """

    system: str
    time: np.ndarray
    road_front: np.ndarray
    road_rear: np.ndarray
    outputs: dict
    dt: float
    exit_time: float


def bump_response(point: OperatingPoint, bump: Bump, duration: float, design: Design | None = None,
                  preview_time: float = 0.0, dt: float | None = None, method: str = "rk4",
                  outputs: tuple[str, ...] = CRITERIA, preview_spacing: float | None = None) -> BumpResponse:
    """Simulate the passive car (``design=None``) or a design over the bump at ``point`` for ``duration`` (s).

    The front wheel meets the bump ``Lb1 / v`` after the start, the rear one
    ``tau`` later; look-ahead systems preview ``preview_time`` (s). ``dt``
    overrides the chosen step (it is still checked); ``method`` is ``"rk4"``
    or ``"foh"`` (exact discretisation of a piecewise-linear forcing, for
    cross-checks). The preview quadrature's nodes are about ``preview_spacing``
    apart (default: half a step); a cross-check on a finer grid keeps the
    coarse run's spacing, so it compares the integrators alone.
    """
    speed, tau = point.speed, point.delay
    loop = system_loop(point, design, preview_time, outputs)
    sid = design.system.id if design is not None else "passive"
    step = choose_step(loop.A, bump.Lb / speed) if dt is None else float(dt)
    check_step(loop.A, step, f"{sid} at {speed:g} m/s, t_p = {preview_time:g} s")
    steps = int(np.ceil(duration / step))
    h = step / 2
    if method not in ("rk4", "foh"):
        raise ValueError(f"method {method!r} is not 'rk4' or 'foh'")
    # RK4 samples the forcing at half steps; the exact discretisation at the steps only
    t = np.arange(2 * steps + 1) * h if method == "rk4" else np.arange(steps + 1) * step
    delays = (0.0, tau)  # the front and rear channels meet the bump tau apart

    def noise(channel, times):
        return bump_white_noise(bump, point, times, delays[channel])

    def support(channel, window):
        start = bump.Lb1 / speed + delays[channel]
        return start, start + bump.Lb / speed

    forcing = np.stack([noise(0, t), noise(1, t)], axis=1) @ loop.D.T
    r = None
    if loop.has_preview:
        r = preview_signal(loop, noise, t, preview_spacing or h, support)
        forcing -= r @ loop.G.T
    X = rk4(loop.A, forcing, step) if method == "rk4" else foh_simulate(loop.A, forcing, step)
    if r is not None and method == "rk4":
        r = r[::2]
    Y = X @ loop.C.T
    if r is not None:
        Y -= r @ loop.Cr.T
    time = np.arange(X.shape[0]) * step
    out = {name: Y[:, i] * scale(name) for i, name in enumerate(outputs)}
    exit_time = (bump.Lb1 + bump.Lb) / speed + tau
    return BumpResponse(sid, time, bump_profile(bump, speed, time), bump_profile(bump, speed, time, tau), out, step, exit_time)


def peak_table(responses: list[BumpResponse], settle_fraction: float = 0.05, censor_fraction: float = 0.1) -> list[dict]:
    """Peak, time of peak, peak-to-peak, settling time and residual RMS of each output.

    The settling time is the last instant (s from the start of the run) at
    which the signal exceeds ``settle_fraction`` of its own peak; it is
    ``censored`` when that instant falls in the last ``censor_fraction`` of
    the run (the run, ``end_s`` long, ended before the signal settled). ``residual_rms`` is the
    RMS of the signal after the bump has left the rear wheel.
    """
    rows = []
    for resp in responses:
        end = float(resp.time[-1])
        after = resp.time >= resp.exit_time
        for name, y in resp.outputs.items():
            peak_idx = int(np.argmax(np.abs(y)))
            peak = float(np.abs(y[peak_idx]))
            above = np.nonzero(np.abs(y) > settle_fraction * peak)[0]
            settle = float(resp.time[above[-1]]) if above.size else 0.0
            rows.append({
                "system": resp.system,
                "signal": name,
                "peak": peak,
                "t_peak_s": float(resp.time[peak_idx]),
                "peak_to_peak": float(y.max() - y.min()),
                "settle_time_s": settle,
                "censored": bool(settle >= (1.0 - censor_fraction) * end),
                "end_s": end,
                "residual_rms": float(np.sqrt(np.mean(y[after] ** 2))) if after.any() else 0.0,
                "final_abs": float(abs(y[-1])),
            })
    return rows


# The RK4 check: the first CHECK_SECONDS of the run (the bump and its aftermath) against an exact
# discretisation of the same forcing on a grid REFINE times finer.
CHECK_SECONDS = 3.0
CHECK_REFINE = 8


def integrator_check(point: OperatingPoint, bump: Bump, design: Design | None, preview_time: float,
                     seconds: float = CHECK_SECONDS, refine: int = CHECK_REFINE) -> list[dict]:
    """How far the RK4 run over the bump is from an exact (first-order-hold) discretisation on a grid ``refine``
    times finer: per output, the largest difference relative to the output's peak (rows ``system, signal, dt_s,
    reference_dt_s, max_abs_diff_rel``). The preview nodes stay those of the RK4 run, so only the integrators differ."""
    short = bump_response(point, bump, seconds, design, preview_time)
    exact = bump_response(point, bump, seconds, design, preview_time, dt=short.dt / refine, method="foh",
                          preview_spacing=short.dt / 2)
    rows = []
    for name in CRITERIA:
        ref = exact.outputs[name][::refine][: short.time.size]
        rows.append({"system": short.system, "signal": name, "dt_s": short.dt, "reference_dt_s": short.dt / refine,
                     "max_abs_diff_rel": float(np.abs(short.outputs[name] - ref).max() / np.abs(ref).max())})
    return rows
