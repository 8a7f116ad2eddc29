"""Time response to the sine bump (paper section 4.2, eqs 48-51).

The truth model (see :mod:`halfcar.augment`) is driven by the white-noise
inputs that reproduce the bump exactly through the road shaping filters,
``xi = w' + alpha v w``: the front wheel meets the bump ``Lb1 / v`` after the
start, the rear wheel exactly ``tau = L / v`` later; the controller's Padé
states (wheelbase preview) are driven by the front input only.

The look-ahead preview vector of eq 83,
``r(t) = int_0^tp e^{A_c' s} P D_prev xi_prev(t + s) ds``, is evaluated by
composite Simpson quadrature on precomputed kernels ``e^{A_c' s_k} P D_prev``
(the adjoint ODE ``r' = -A_c' r + ...`` is anti-stable and is never integrated
forward). The step is chosen from the fastest closed-loop eigenvalue and the
bump period, then checked against the RK4 stability region.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .augment import truth_model
from .params import Bump, Road, Vehicle, check_preview_time, check_speed
from .road import bump_profile, bump_white_noise
from .frequency import GRAVITY
from .synthesis import Design

SIM_OUTPUTS = ("FTD", "RTD", "FSD", "RSD", "HPA")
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


def rk4(A: np.ndarray, forcing: np.ndarray, dt: float, x0: np.ndarray | None = None) -> np.ndarray:
    """Classical RK4 for ``x' = A x + g(t)`` with ``g`` sampled every ``dt / 2``.

    ``forcing`` has shape ``(2 N + 1, n)``: samples at ``t_0, t_0 + dt/2, ...``.
    Returns the states at the ``N + 1`` full steps, shape ``(N + 1, n)``.
    """
    n_half = forcing.shape[0]
    if n_half % 2 != 1:
        raise ValueError("forcing must have 2 N + 1 samples (full and half steps)")
    steps = (n_half - 1) // 2
    n = A.shape[0]
    x = np.zeros(n) if x0 is None else np.asarray(x0, dtype=float).copy()
    out = np.empty((steps + 1, n))
    out[0] = x
    h = 0.5 * dt
    for k in range(steps):
        g0, gm, g1 = forcing[2 * k], forcing[2 * k + 1], forcing[2 * k + 2]
        k1 = A @ x + g0
        k2 = A @ (x + h * k1) + gm
        k3 = A @ (x + h * k2) + gm
        k4 = A @ (x + dt * k3) + g1
        x = x + (dt / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
        out[k + 1] = x
    return out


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
    out = np.zeros((forcing.shape[0], A.shape[0]))
    for k in range(forcing.shape[0] - 1):
        out[k + 1] = Phi @ out[k] + G0 @ forcing[k] + G1 @ forcing[k + 1]
    return out


def choose_step(A: np.ndarray, bump_period: float, preview_time: float) -> tuple[float, int]:
    """Step ``dt`` and preview quadrature intervals ``M`` (even, ``t_p = M dt / 2``).

    ``dt`` is the smaller of ``STEP_FACTOR / max|lambda|`` and
    ``bump_period / STEPS_PER_BUMP``, shrunk so the preview window is an even
    number of half steps (Simpson's rule on the half-step grid).
    """
    fastest = float(np.abs(np.linalg.eigvals(A)).max())
    dt = min(STEP_FACTOR / fastest, bump_period / STEPS_PER_BUMP)
    if preview_time <= 0:
        return dt, 0
    intervals = int(np.ceil(2.0 * preview_time / dt))
    intervals += intervals % 2
    return 2.0 * preview_time / intervals, intervals


def simpson_weights(intervals: int, h: float) -> np.ndarray:
    w = np.ones(intervals + 1)
    w[1:-1:2], w[2:-1:2] = 4.0, 2.0
    return w * h / 3.0


@dataclass(frozen=True)
class BumpResponse:
    """Time histories on the full-step grid: time (s), road (m), outputs (SI; HPA in g)."""

    system: str
    time: np.ndarray
    road_front: np.ndarray
    road_rear: np.ndarray
    outputs: dict
    inputs: np.ndarray
    dt: float


def bump_response(
    vehicle: Vehicle,
    road: Road,
    bump: Bump,
    speed: float,
    duration: float,
    design: Design | None = None,
    preview_time: float | None = None,
    dt: float | None = None,
    method: str = "rk4",
) -> BumpResponse:
    """Simulate the passive car (``design=None``) or a design over the bump.

    ``preview_time`` (s) overrides the design's; ``dt`` overrides the chosen
    step (it is still checked); ``method`` is ``"rk4"`` or ``"foh"`` (exact
    discretisation, for cross-checks).
    """
    speed = check_speed(speed)
    sid = design.system.id if design is not None else "passive"
    truth = truth_model(vehicle, road, speed, design)
    Cx, Cu, _ = truth.output_matrices(SIM_OUTPUTS)
    A = truth.A if design is None else truth.A - truth.B @ design.K1
    tp = 0.0
    if design is not None and design.system.la:
        tp = design.preview_time if preview_time is None else check_preview_time(preview_time)
    tau = vehicle.delay(speed)
    step, intervals = choose_step(A, bump.Lb / speed, tp)
    if dt is not None:
        step, intervals = dt, (int(round(2 * tp / dt)) if tp > 0 else 0)
        if tp > 0 and (intervals % 2 or not np.isclose(intervals * dt / 2, tp)):
            raise StepError(f"{sid}: dt = {dt:g} s must divide the preview window {tp:g} s into an even number of half steps")
    check_step(A, step, f"{sid} at {speed:g} m/s, t_p = {tp:g} s")
    steps = int(np.ceil(duration / step))
    h = step / 2
    t_half = np.arange(2 * steps + 1 + intervals) * h
    xi = np.stack([bump_white_noise(bump, road, speed, t_half), bump_white_noise(bump, road, speed, t_half, tau)], axis=1)
    forcing = xi[: 2 * steps + 1] @ truth.D.T
    r = None
    if tp > 0:
        prev_cols = [truth.disturbances.index(d) for d in design.model.disturbances]
        kernels = np.empty((intervals + 1, truth.n, len(prev_cols)))
        kernels[0] = design.P @ design.model.D
        Eh = sla.expm(design.Ac.T * h)
        for k in range(intervals):
            kernels[k + 1] = Eh @ kernels[k]
        from scipy.signal import fftconvolve  # heavy import, only needed with preview

        weighted = kernels * simpson_weights(intervals, h)[:, None, None]
        # r[j] = sum_k weighted[k] xi_prev[j + k]: a correlation along time, done by FFT
        r = fftconvolve(xi[:, None, prev_cols], weighted[::-1], mode="valid", axes=0).sum(axis=2)[: 2 * steps + 1]
        forcing = forcing - r @ (truth.B @ design.K2).T
    if method == "rk4":
        X = rk4(A, forcing, step)
        r_full = r[::2] if r is not None else None
    elif method == "foh":
        X = foh_simulate(A, forcing[::2], step)
        r_full = r[::2] if r is not None else None
    else:
        raise ValueError(f"method {method!r} is not 'rk4' or 'foh'")
    u = np.zeros((X.shape[0], len(truth.inputs)))
    if design is not None:
        u = -X @ design.K1.T
        if r_full is not None:
            u -= r_full @ design.K2.T
    Y = X @ Cx.T + u @ Cu.T
    time = np.arange(X.shape[0]) * step
    outputs = {name: Y[:, i] / (GRAVITY if name == "HPA" else 1.0) for i, name in enumerate(SIM_OUTPUTS)}
    return BumpResponse(
        sid, time, bump_profile(bump, speed, time), bump_profile(bump, speed, time, tau), outputs, u, step
    )


def peak_table(responses: list[BumpResponse], settle_fraction: float = 0.05) -> list[dict]:
    """Peak, time of peak, peak-to-peak and settling time of each output.

    The settling time is the last instant (s from the start of the run) at
    which the signal exceeds ``settle_fraction`` of its own peak.
    """
    rows = []
    for resp in responses:
        for name, y in resp.outputs.items():
            peak_idx = int(np.argmax(np.abs(y)))
            peak = float(np.abs(y[peak_idx]))
            above = np.nonzero(np.abs(y) > settle_fraction * peak)[0]
            rows.append({
                "system": resp.system,
                "signal": name,
                "peak": peak,
                "t_peak_s": float(resp.time[peak_idx]),
                "peak_to_peak": float(y.max() - y.min()),
                "settle_time_s": float(resp.time[above[-1]]) if above.size else 0.0,
                "final_abs": float(abs(y[-1])),
            })
    return rows
