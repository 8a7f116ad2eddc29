"""Exact stationary covariances in the time domain: the second route to every RMS.

The state ``x`` and the preview vector ``r`` of a :class:`halfcar.analysis.engine.ClosedLoop`
are linear functionals of the front white noise (and, on a road with
independent tracks, of the rear one): ``z(t) = [x; r](t) = int k(s) xi(t - s) ds``,
so ``E[z z'] = W int k(s) k(s)' ds`` with ``W = 2 alpha v sigma^2`` (eq 40).
The kernel ``k`` is piecewise a matrix exponential:

* an impulse of channel ``c`` (arriving ``shift`` after the front one: ``tau``
  for the rear channel on the exact road) enters the preview vector ``T_c``
  before it arrives, as ``rho(s) = e^{-A_k (s - shift)} H_c``, which drives the
  state through ``-G rho``;
* on arrival it kicks the state by ``D_c`` and leaves the preview;
* afterwards the state decays with ``A``.

Each piece between breakpoints is integrated exactly (Van Loan's block
exponential on short steps, then doubling), the tail after the last
breakpoint by a Lyapunov equation. No frequency grid enters, so the results
check the frequency engine's PSD integrals (over a wide band) and give the
actuators' second moments. A Padé road is finite-dimensional: its delay states
join the state (front preview only).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .engine import ClosedLoop
from ..model.road import RoadMode, pade_state_space

STEP_NORM = 0.5  # |M| h of the Van Loan steps: far inside the range where e^{-M h} is well conditioned


@dataclass(frozen=True)
class Piece:
    """One channel of one noise source: state input ``d``, preview input ``h`` over window ``T`` (s), arrival ``shift`` (s)."""

    d: np.ndarray
    h: np.ndarray
    T: float
    shift: float


def gramian(M: np.ndarray, v: np.ndarray, length: float) -> np.ndarray:
    """``int_0^length e^{M s} v v' e^{M' s} ds`` (Van Loan on short steps, then doubling)."""
    n = M.shape[0]
    norm = max(np.linalg.norm(M, 1), 1e-300)
    doublings = max(0, int(np.ceil(np.log2(max(length * norm / STEP_NORM, 1.0)))))
    h = length / 2**doublings
    big = np.zeros((2 * n, 2 * n))
    big[:n, :n] = -M
    big[:n, n:] = np.outer(v, v)
    big[n:, n:] = M.T
    E = sla.expm(big * h)
    gram = E[n:, n:].T @ E[:n, n:]
    # e^{M h} on its own, not from the Van Loan block: with a growing window part (-K) the big
    # exponential's lower block is not accurate enough to be squared up (test_lq_cost_never_rises_with_the_preview_window fails).
    phi = sla.expm(M * h)
    for _ in range(doublings):
        gram = gram + phi @ gram @ phi.T
        phi = phi @ phi
    return 0.5 * (gram + gram.T)


def cross_gramian(K: np.ndarray, g: np.ndarray, A: np.ndarray, y: np.ndarray, length: float) -> np.ndarray:
    """``int_0^length e^{A s} y g' e^{K' (length - s)} ds``: the cross term of a decaying forward and a decaying backward
    exponential, from Van Loan's block ``expm([[K, g y'], [0, A']] length)`` (both blocks stable, nothing grows)."""
    nk, n = K.shape[0], A.shape[0]
    big = np.zeros((nk + n, nk + n))
    big[:nk, :nk] = K
    big[:nk, nk:] = np.outer(g, y)
    big[nk:, nk:] = A.T
    return sla.expm(big * length)[:nk, nk:].T


def source_covariance(A: np.ndarray, G: np.ndarray | None, K: np.ndarray | None,
                      pieces: list[Piece]) -> np.ndarray:
    """``int k k'`` of one white-noise source feeding ``pieces``, as the covariance of ``z = [x; r]``.

    Between two breakpoints (a window opening, an arrival) the kernel is, with ``X`` solving ``A X + X K = G``
    (``A`` stable and ``-K`` anti-stable, so it exists),

        x(s) = X w(s) + e^{A (s - a)} y,    r(s) = w(s),    w(s) = sum_j e^{K (shift_j - s)} h_j

    over the open windows: ``w`` decays backwards from each arrival and the rest forwards from the interval's start,
    so only decaying exponentials are ever evaluated. (Carrying ``r`` forwards as ``e^{-K s}`` instead amplifies
    the rounding of its fast components like ``e^{|lambda| T}`` over a window of ``T`` seconds.)
    """
    n = A.shape[0]
    nk = 0 if K is None else K.shape[0]
    dim = n + nk
    X = sla.solve_sylvester(A, K, G) if nk else np.zeros((n, 0))
    lift_x = np.vstack([np.eye(n), np.zeros((nk, n))])  # x-part of z
    lift_w = np.vstack([X, np.eye(nk)]) if nk else np.zeros((dim, 0))  # (x, r) driven by w
    points: list[float] = []
    for t in sorted([p.shift - p.T for p in pieces if p.T > 0] + [p.shift for p in pieces]):
        if not points or not np.isclose(t, points[-1]):  # tau - (t_p + tau) and -t_p are one instant
            points.append(t)
    x = np.zeros(n)
    open_windows: list[Piece] = []
    total = np.zeros((dim, dim))
    for i, a in enumerate(points):
        for p in pieces:
            if p.T > 0 and np.isclose(a, p.shift - p.T):
                open_windows.append(p)
            if np.isclose(a, p.shift):
                open_windows = [q for q in open_windows if q is not p]
                x = x + p.d
        if i == len(points) - 1:
            break
        b = points[i + 1]
        length = b - a
        if open_windows:
            w_a = sum(sla.expm(K * (p.shift - a)) @ p.h for p in open_windows)
            g = sum(sla.expm(K * (p.shift - b)) @ p.h for p in open_windows)
            y = x - X @ w_a
            forward = gramian(A, y, length)
            backward = gramian(K, g, length)
            cross = cross_gramian(K, g, A, y, length)  # int e^{A s} y g' e^{K'(L - s)} ds
            total += lift_x @ forward @ lift_x.T + lift_w @ backward @ lift_w.T
            total += lift_x @ cross @ lift_w.T + lift_w @ cross.T @ lift_x.T
            x = X @ g + sla.expm(A * length) @ y
        else:
            total += lift_x @ gramian(A, x, length) @ lift_x.T
            x = sla.expm(A * length) @ x
    total[:n, :n] += sla.solve_continuous_lyapunov(A, -np.outer(x, x))
    return 0.5 * (total + total.T)


def stationary_covariance(loop: ClosedLoop, road: RoadMode, tau: float, intensity: float) -> np.ndarray:
    """Covariance of ``z = [x; r]`` (SI units) of ``loop`` on ``road`` (independent, exact or Padé of an order).

    ``tau`` is the wheelbase delay (s), ``intensity`` the white-noise intensity
    ``W`` of eq 40 (m^2/s), both of the operating point. On a Padé road the rear channel may not be
    previewed (its input is not white); the Padé states are integrated out of
    the result.
    """
    A, D = loop.A, loop.D
    preview = loop.has_preview
    K = loop.K if preview else None
    G = loop.G if preview else None
    nk = 0 if K is None else K.shape[0]
    H = loop.H if preview else np.zeros((0, D.shape[1]))
    T = loop.windows if preview else np.zeros(D.shape[1])
    if road.kind == "independent":
        total = sum(source_covariance(A, G, K, [Piece(D[:, c], H[:, c], T[c], 0.0)]) for c in range(D.shape[1]))
    elif road.kind == "exact":
        total = source_covariance(A, G, K, [Piece(D[:, 0], H[:, 0], T[0], 0.0), Piece(D[:, 1], H[:, 1], T[1], tau)])
    else:
        if preview and T[1] > 0:
            raise ValueError("on a Padé road the rear input is not white: its preview has no finite covariance route here")
        Ap, Bp, Cp, Dp = pade_state_space(tau, road.pade_order)
        n, m = A.shape[0], Ap.shape[0]
        A_big = np.block([[A, np.outer(D[:, 1], Cp)], [np.zeros((m, n)), Ap]])
        d_big = np.concatenate([D[:, 0] + Dp * D[:, 1], Bp])
        G_big = None if G is None else np.vstack([G, np.zeros((m, nk))])
        h = H[:, 0] if preview else np.zeros(0)
        big = source_covariance(A_big, G_big, K, [Piece(d_big, h, T[0], 0.0)])
        keep = np.r_[0:n, n + m:n + m + nk]
        total = big[np.ix_(keep, keep)]
    return intensity * total


def output_rows(loop: ClosedLoop) -> np.ndarray:
    """Rows of the outputs over ``z = [x; r]``: ``y = C x - C_r r``."""
    if not loop.has_preview:
        return loop.C
    return np.hstack([loop.C, -loop.Cr])


def output_covariance(loop: ClosedLoop, road: RoadMode, tau: float, intensity: float) -> np.ndarray:
    """Covariance of the loop's outputs (SI units), full band."""
    rows = output_rows(loop)
    return rows @ stationary_covariance(loop, road, tau, intensity) @ rows.T
