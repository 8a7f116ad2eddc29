"""Time-domain Monte Carlo on a random road: the band RMS of every system by two simulation routes.

What the routes share, and what they do not:

* **main route**: the closed loop of :func:`halfcar.analysis.psd.system_loop`, i.e. the
  same :class:`halfcar.analysis.engine.ClosedLoop` (truth model of
  :mod:`halfcar.control.augment`, plant of :mod:`halfcar.model.models`) whose PSDs give the
  frequency-domain RMS, advanced by this module's exact-in-step recursion. It checks the PSD integration, the
  preview's closed form (eqs 84-88) and the road's delay weighting, not the model assembly.
* **EOM route**: :mod:`halfcar.analysis.eom`, which imports nothing of :mod:`halfcar`: the equations of motion
  typed from the parameters, the road as a sampled front profile read by the rear wheel from a buffer
  ``tau`` later, RK4, and its own estimator. From the design it takes only the control law
  (:func:`eom_law`): ``K1`` with its state names, and the preview feed-forward ``K2 r`` as the gain kernel
  ``K2 e^{A_k s} P D_c`` sampled over each window, which this module computes from the design and hands over.
  The two routes share the vehicle's and the road's parameters, the gains, the seed tree and the statistics of
  the intervals (:mod:`halfcar.analysis.intervals`), nothing else.

Both routes run on the exact-delay road, so both are judged against the frequency-domain RMS on that road. A
design whose model is not the exact delay (a Padé design, or one made for independent inputs) meets on it
another road than its own: the table also gives the RMS on the design's own road (mode ``paper``) and the
difference of each route from it, which for a Padé design is the Padé error the EOM route sees with no Padé
state in its road.

The main route in detail.

Road: the front white noise of intensity ``W = 2 alpha v sigma^2`` (eq 40) is
held constant over each step ``dt`` (samples of variance ``W / dt``) and
pre-emphasised by a five-tap filter, so that the held noise's spectrum is
flat to sixth order in ``w dt`` over the band; the rear noise is the same
sequence exactly ``tau / dt`` steps earlier (``dt = tau / ceil(tau / dt_max)``).
The preview vector of eq 83, ``r(t) = sum_c int_0^{T_c} e^{A_k s} H_c xi_c(t + s) ds``,
enters the loop only through the two control inputs (``G = B K2``,
``C_r = C_u K2``: the simulation factors ``[G; C_r]`` by its rank, two), so it
evaluates those two signals ``v = K2 r`` exactly for the held noise (window
integrals as an FIR, by FFT convolution) at the start, middle and end of
every step, and feeds the loop the quadratic through them.

Recursion: the state is advanced exactly over each step for those inputs
(one block matrix exponential), eight steps at a time (the recursion lifted
to blocks, which computes the same numbers with an eighth of the Python
loop), for many independent paths side by side. A path starts at rest and
discards a warm-up: at least ``warmup_s``, and long enough that the slowest
closed-loop mode's missing variance biases the record's mean square by less
than ``warmup_bias`` (the passive car's slowest mode decays at 0.64 1/s, the
controlled cars' at 3 1/s, the road's own pole).

Estimator: the band criteria are recorded as step averages (the exact
integral of the output over each step: an anti-alias filter whose known
response ``(sin(pi f dt) / (pi f dt))^2`` the estimator divides out), each path's band mean
square is its periodogram (no taper) summed over the band, edge bins by
their overlap. Every path is an independent batch: a replicate is
``paths`` paths from its own seed and gives a t-interval; the pooled estimate
is the t-interval over all paths of all replicates, mapped to the RMS by the
square root. Replicates are added until every pooled interval is within
``target_halfwidth`` of its RMS (or ``max_replicates``). The actuators' power
(force times stroke rate, full band) comes from point samples of the same paths.
No control variate: the road's own band mean square (known in closed form) is
too weakly correlated with the criteria's (it would cut the variance of the
one that sets the passive car's path count, FSD, by 4 %, of any by at most 28 %).

The EOM route's step, warm-up and estimator are described in :mod:`halfcar.analysis.eom`; its warm-up follows
the rule above with the slowest decay of its own loop, its replicates the same stopping rule.

Seeds: system ``i`` of the systems table, route ``k`` (0 main, 1 EOM),
replicate ``r`` uses ``numpy.random.SeedSequence(seed, spawn_key=(i, k, r))``,
which is ``SeedSequence(seed).spawn(n)[i].spawn(2)[k].spawn(r + 1)[r]``.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from typing import Callable, Mapping

import numpy as np
import pandas as pd
import scipy.fft as sfft
import scipy.linalg as sla
from scipy.linalg.blas import dgemm

from . import eom
from ..model.case import OperatingPoint
from ..model.criteria import CRITERIA, scale
from .intervals import t_interval, wilson_interval
from ..model.params import InputError, is_number
from .psd import system_loop
from ..control.synthesis import Design
from ..model.systems import System

# Taps (c2, c1, c0, c1, c2) of the pre-emphasis: |P(w dt)| sinc(w dt / 2) = 1 + O((w dt)^6), from the series of
# (x/2) / sin(x/2). The three-tap (-1/24, 13/12, -1/24) is flat to fourth order only: at dt = 7 ms it leaves the
# tyre deflections 0.2 % low, these taps 0.07 % (the rest is the aliasing the step average leaves).
PRE_EMPHASIS = (3.0 / 640.0, -29.0 / 480.0, 1067.0 / 960.0, -29.0 / 480.0, 3.0 / 640.0)
LIFT = 8  # steps per block of the lifted recursion: fewer Python iterations, and the output products stay small
MAX_PATHS = 16  # paths side by side: enough to amortise the Python loop, few enough for the arrays to stay in cache
PROGRESS_INTERVAL_S = 1.0  # progress reports at most this often (a chunk of paths takes well under a second)
ROUTES = ("main", "eom")
ACTUATOR_SIGNALS = tuple(f"act_{kind}{i}" for i in ("1", "2") for kind in ("force", "rate"))
ACTUATORS = (("front", ("act_force1", "act_rate1")), ("rear", ("act_force2", "act_rate2")))


@dataclass(frozen=True)
class MonteCarloSettings:
    """Run settings: ``seed`` (root of the seed tree), ``replicates`` at least and ``max_replicates`` at most per
    system and route, ``paths`` per replicate, ``record_s`` (s) recorded per path after a warm-up of at least
    ``warmup_s`` (s) that leaves a relative bias below ``warmup_bias`` (:func:`warmup_length`), the largest
    step ``dt`` (s) of the main route and ``eom_dt`` (s) of the EOM route's RK4, the ``confidence`` of every
    interval, and ``target_halfwidth`` (relative to the RMS)."""

    seed: int = 20261214
    replicates: int = 8
    max_replicates: int = 400
    paths: int = 4
    record_s: float = 20.0
    warmup_s: float = 0.5
    warmup_bias: float = 1.0e-4
    dt: float = 0.007
    eom_dt: float = 0.005
    confidence: float = 0.95
    target_halfwidth: float = 0.02

    def __post_init__(self):
        real = lambda key: is_number(getattr(self, key)) and math.isfinite(getattr(self, key))  # noqa: E731
        checks = {
            "seed": (_whole(self.seed) and self.seed >= 0, "must be a whole number >= 0"),
            "replicates": (_whole(self.replicates) and self.replicates >= 8,
                           "must be a whole number >= 8 (the coverage check needs independent replicates)"),
            "max_replicates": (_whole(self.max_replicates) and self.max_replicates >= self.replicates,
                               f"must be a whole number >= replicates ({self.replicates})"),
            "paths": (_whole(self.paths) and self.paths >= 2, "must be a whole number >= 2 (a replicate's interval needs two)"),
            "record_s": (real("record_s") and self.record_s > 0, "must be > 0 s"),
            "warmup_s": (real("warmup_s") and self.warmup_s >= 0, "must be >= 0 s"),
            "warmup_bias": (real("warmup_bias") and 0 < self.warmup_bias < 1, "must be > 0 and < 1 (a relative bias)"),
            "dt": (real("dt") and self.dt > 0, "must be > 0 s"),
            "eom_dt": (real("eom_dt") and self.eom_dt > 0, "must be > 0 s"),
            "confidence": (real("confidence") and 0 < self.confidence < 1, "must be > 0 and < 1"),
            "target_halfwidth": (real("target_halfwidth") and self.target_halfwidth > 0, "must be > 0 (relative to the RMS)"),
        }
        for key, (ok, allowed) in checks.items():
            if not ok:
                raise InputError("monte_carlo", f"monte_carlo.{key}", getattr(self, key), allowed)

    def check_band(self, band_hz: tuple[float, float]) -> None:
        """The record must resolve the band's lower edge and the step must sample its upper one."""
        if self.record_s * band_hz[0] < 1.0:
            raise InputError("monte_carlo", "monte_carlo.record_s", self.record_s,
                             f"must be >= 1 / band_hz[0] = {1.0 / band_hz[0]:g} s (a bin no wider than the band's lower edge)")
        for key in ("dt", "eom_dt"):
            if 2.0 * getattr(self, key) * band_hz[1] >= 1.0:
                raise InputError("monte_carlo", f"monte_carlo.{key}", getattr(self, key),
                                 f"must be < 1 / (2 band_hz[1]) = {0.5 / band_hz[1]:g} s (the band below the Nyquist frequency)")


def _whole(value) -> bool:
    return isinstance(value, (int, np.integer)) and not isinstance(value, bool)


def replicate_seed(root: int, system_index: int, route: int, replicate: int) -> np.random.SeedSequence:
    """The seed of one replicate, addressed without spawning its siblings: the same as
    ``SeedSequence(root).spawn(n)[system_index].spawn(2)[route].spawn(replicate + 1)[replicate]``."""
    return np.random.SeedSequence(root, spawn_key=(system_index, route, replicate))


def seed_label(root: int, *keys: int) -> str:
    """``root/i`` (a system), ``root/i/k/r`` (a replicate): the root seed and the spawn key."""
    return "/".join(str(k) for k in (root, *keys))


# ----------------------------------------------------------------------------- discretisation

@dataclass(frozen=True)
class Discrete:
    """The lifted recursion of one loop: ``X_{b+1} = PhiB X_b + GB S_b`` over blocks of :data:`LIFT` steps and
    outputs ``Y_b = Ox X_b + Os S_b``; ``S`` holds per step the front and rear noise and the preview inputs
    (``v`` at the start, middle and end of the step, ``q`` components each)."""

    dt: float
    shift: int  # steps between the front and the rear noise
    n: int
    outputs: int
    q: int
    PhiB: np.ndarray
    GB: np.ndarray
    Ox: np.ndarray
    Os: np.ndarray
    taps_first: int  # offset (steps) of the first preview tap
    taps: np.ndarray | None  # (3 evaluation points, q, width)
    decay: float  # slowest closed-loop decay rate, 1/s

    @property
    def signals(self) -> int:
        return 2 + 3 * self.q


def _preview_factors(loop) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """``[G; Cr] = [LG; LC] Rt``: the preview acts through the rank of the control inputs (``G = B K2``)."""
    if not loop.has_preview:
        return None
    n = loop.G.shape[0]
    U, s, Rt = np.linalg.svd(np.vstack([loop.G, loop.Cr]), full_matrices=False)
    q = int(np.sum(s > 1e-10 * s[0]))
    L = U[:, :q] * s[:q]
    return L[:n], L[n:], Rt[:q]


def window_taps(K: np.ndarray, h: np.ndarray, Rt: np.ndarray, window: float, dt: float, theta: float) -> dict[int, np.ndarray]:
    """``taps[j]`` with ``Rt r(t_k + theta) = sum_j taps[j] xi[k + j]`` for a noise held over each step:
    ``Rt int e^{K s} ds h`` over the part of ``[0, window]`` (s) that step ``k + j`` covers."""
    nk = K.shape[0]
    block = np.zeros((2 * nk, 2 * nk))
    block[:nk, :nk], block[:nk, nk:] = K, np.eye(nk)

    def integral(length: float) -> np.ndarray:  # int_0^length e^{K s} ds h
        return sla.expm(block * length)[:nk, nk:] @ h

    # Step j covers s in [j dt - theta, (j + 1) dt - theta]: Rt e^{K lo} int_0^{hi - lo}, e^{K lo} advanced by e^{K dt}.
    step = sla.expm(K * dt)
    full = integral(dt)
    taps, j, lo = {}, 0, 0.0
    left = Rt @ np.eye(nk)  # Rt e^{K lo}
    if theta > 0:
        taps[0] = left @ integral(min(window, dt - theta))
        left, lo, j = left @ sla.expm(K * (dt - theta)), dt - theta, 1
    while lo < window - 1e-12 * dt:
        taps[j] = left @ (full if lo + dt <= window + 1e-12 * dt else integral(window - lo))
        left, lo, j = left @ step, lo + dt, j + 1
    return taps


def _quadratic_inputs(A: np.ndarray, Bu: np.ndarray, dt: float):
    """Exact one-step maps for ``x' = A x + Bu u`` with ``u(s) = u0 + u1 s/dt + u2 (s/dt)^2`` on ``[0, dt]``:
    ``x(dt) = Phi x0 + sum_i G[i] u_i`` and the step average ``Pbar x0 + sum_i Gbar[i] u_i`` (one block exponential)."""
    n, m = A.shape[0], Bu.shape[1]
    size = 2 * n + 3 * m
    F = np.zeros((size, size))  # states [w; x; ua; ub; uc]: w' = x, ua' = ub / dt, ub' = 2 uc / dt
    F[:n, n:2 * n] = np.eye(n)
    F[n:2 * n, n:2 * n], F[n:2 * n, 2 * n:2 * n + m] = A, Bu
    F[2 * n:2 * n + m, 2 * n + m:2 * n + 2 * m] = np.eye(m) / dt
    F[2 * n + m:2 * n + 2 * m, 2 * n + 2 * m:] = 2.0 * np.eye(m) / dt
    E = sla.expm(F * dt)
    cols = [slice(2 * n + i * m, 2 * n + (i + 1) * m) for i in range(3)]
    return E[n:2 * n, n:2 * n], [E[n:2 * n, c] for c in cols], E[:n, n:2 * n] / dt, [E[:n, c] / dt for c in cols]


# u0, u1, u2 of the quadratic through v at the start, middle and end of a step, and Simpson's mean of v.
QUADRATIC = np.array([[1.0, 0.0, 0.0], [-3.0, 4.0, -1.0], [2.0, -4.0, 2.0]])
SIMPSON = np.array([1.0, 4.0, 1.0]) / 6.0


def discretise(loop, tau: float, dt_max: float, banded: int) -> Discrete:
    """The lifted recursion of ``loop`` whose rear noise is its front one delayed by ``tau`` (s), step at most
    ``dt_max`` (s); the first ``banded`` outputs are step averages, the others point samples."""
    shift = max(1, math.ceil(tau / dt_max - 1e-9))
    dt = tau / shift
    A, C = loop.A, loop.C
    n, o = A.shape[0], C.shape[0]
    decay = -float(np.linalg.eigvals(A).real.max())
    if not decay > 0:
        raise ValueError(f"the closed loop is not stable (slowest decay rate {decay:.3g} 1/s)")
    factors = _preview_factors(loop)
    q = 0 if factors is None else factors[2].shape[0]
    Bu = loop.D if factors is None else np.hstack([loop.D, -factors[0]])
    Phi, G, Pbar, Gbar = _quadratic_inputs(A, Bu, dt)
    n_sig = 2 + 3 * q

    def per_signal(g):  # columns: xi_f, xi_r, then v at the start, middle and end of the step
        out = np.zeros((n, n_sig))
        out[:, :2] = g[0][:, :2]
        for p in range(3 if q else 0):
            out[:, 2 + p * q:2 + (p + 1) * q] = sum(QUADRATIC[i, p] * g[i][:, 2:] for i in range(3))
        return out

    GS, GSbar = per_signal(G), per_signal(Gbar)
    Cx = np.vstack([C[:banded] @ Pbar, C[banded:]])
    DS = np.vstack([C[:banded] @ GSbar, np.zeros((o - banded, n_sig))])
    taps_first, taps = 0, None
    if q:
        LC = factors[1]
        for p in range(3):
            DS[:banded, 2 + p * q:2 + (p + 1) * q] -= SIMPSON[p] * LC[:banded]
        DS[banded:, 2:2 + q] -= LC[banded:]
        taps_first, taps = _preview_taps(loop, factors[2], dt, shift)
    powers = [np.eye(n)]
    for _ in range(LIFT):
        powers.append(Phi @ powers[-1])
    GB = np.hstack([powers[LIFT - 1 - j] @ GS for j in range(LIFT)])
    Ox = np.vstack([Cx @ powers[i] for i in range(LIFT)])
    Os = np.zeros((LIFT * o, LIFT * n_sig))
    for i in range(LIFT):
        for j in range(i):
            Os[i * o:(i + 1) * o, j * n_sig:(j + 1) * n_sig] = Cx @ powers[i - 1 - j] @ GS
        Os[i * o:(i + 1) * o, i * n_sig:(i + 1) * n_sig] = DS
    return Discrete(dt, shift, n, o, q, powers[LIFT], GB, Ox, Os, taps_first, taps, decay)


def _preview_taps(loop, Rt: np.ndarray, dt: float, shift: int) -> tuple[int, np.ndarray]:
    """Taps on the front noise of ``v`` at the start and the middle of a step (the end is the next step's start);
    the rear channel's noise is the front one ``shift`` steps earlier. Returns the first tap's offset and the taps
    ``(2, q, width)``."""
    per_point = []
    for theta in (0.0, 0.5 * dt):
        taps: dict[int, np.ndarray] = {}
        for c in loop.previewed():
            lag = 0 if c == 0 else shift
            for j, tap in window_taps(loop.K, loop.H[:, c], Rt, float(loop.windows[c]), dt, theta).items():
                taps[j - lag] = taps.get(j - lag, 0.0) + tap
        per_point.append(taps)
    first = min(min(t) for t in per_point)
    last = max(max(t) for t in per_point)
    out = np.zeros((len(per_point), Rt.shape[0], last - first + 1))
    for p, taps in enumerate(per_point):
        for j, tap in taps.items():
            out[p, :, j - first] = tap
    return first, out


# ----------------------------------------------------------------------------- simulation

def _noise_rows(d: Discrete, steps: int) -> tuple[int, int]:
    """Samples of raw noise a path of ``steps`` steps needs, and the sample of step 0."""
    half = len(PRE_EMPHASIS) // 2
    first = -d.shift - half
    last = steps + half
    if d.q:
        first = min(first, d.taps_first - half)
        last = max(last, steps + d.taps_first + d.taps.shape[2] + half)
    return last - first + 1, -first


def _signals(d: Discrete, eta: np.ndarray, steps: int, base: int, std: float) -> np.ndarray:
    """``(signals, steps, paths)``: front and rear road noise (held, pre-emphasised) and the preview inputs at the
    start, middle and end of every step, from the raw noise ``eta`` (samples, paths)."""
    width = len(PRE_EMPHASIS)
    e = std * sum(c * eta[i:eta.shape[0] - width + 1 + i] for i, c in enumerate(PRE_EMPHASIS))
    b = base - width // 2  # sample of step 0 in e
    S = np.empty((d.signals, steps, eta.shape[1]))
    S[0] = e[b:b + steps]
    S[1] = e[b - d.shift:b - d.shift + steps]
    if d.q:
        w = d.taps.shape[2]
        seg = e[b + d.taps_first:b + d.taps_first + steps + w]
        nfft = sfft.next_fast_len(seg.shape[0], real=True)
        X = sfft.rfft(seg, nfft, axis=0)
        for i in range(d.q):
            start = sfft.irfft(X * sfft.rfft(d.taps[0, i, ::-1], nfft)[:, None], nfft, axis=0)[w - 1:w + steps]
            S[2 + i], S[2 + 2 * d.q + i] = start[:-1], start[1:]
            S[2 + d.q + i] = sfft.irfft(X * sfft.rfft(d.taps[1, i, ::-1], nfft)[:, None], nfft, axis=0)[w - 1:w - 1 + steps]
    return S


def _simulate(d: Discrete, S: np.ndarray, skip_blocks: int) -> np.ndarray:
    """Outputs ``(outputs, steps - skip, paths)`` from rest, the first ``skip_blocks`` blocks not recorded.

    The signals go signal-major, ``(step in block, signal) x (block, path)``, so that the forcing and the outputs
    are each one large matrix product; only the block-to-block recursion loops, in place (BLAS ``dgemm`` adds
    ``PhiB X_k`` to the block's forcing, which becomes ``X_{k+1}``).
    """
    n_sig, steps, paths = S.shape
    blocks = steps // LIFT
    S2 = S.reshape(n_sig, blocks, LIFT, paths).transpose(2, 0, 1, 3).reshape(LIFT * n_sig, blocks * paths)
    X = np.zeros((blocks + 1, d.n, paths))  # X[0]: the path starts at rest
    X[1:] = (d.GB @ S2).reshape(d.n, blocks, paths).transpose(1, 0, 2)  # each block's forcing, to which PhiB X_k is added
    PhiT = np.asfortranarray(d.PhiB.T)
    for k in range(1, blocks):
        dgemm(1.0, X[k].T, PhiT, 1.0, X[k + 1].T, overwrite_c=True)  # C-ordered (n, paths) is Fortran (paths, n)
    recorded = X[skip_blocks:blocks].transpose(1, 0, 2).reshape(d.n, -1)
    Y = d.Ox @ recorded
    Y += d.Os @ S2[:, skip_blocks * paths:]  # (step in block, output) x (block, path)
    return Y.reshape(LIFT, d.outputs, blocks - skip_blocks, paths).transpose(1, 2, 0, 3).reshape(d.outputs, -1, paths)


def band_weights(n: int, dt: float, band_hz: tuple[float, float]) -> np.ndarray:
    """Weights of the rFFT bins of an ``n``-step record: ``sum_b w_b |X_b|^2`` is the band mean square.

    A bin stands for the frequencies within half a spacing of it; an edge bin counts by its overlap with the
    band. The factor ``1 / sinc^2(f dt)`` undoes the step average's response.
    """
    f = np.fft.rfftfreq(n, dt)
    spacing = 1.0 / (n * dt)
    overlap = np.clip(np.minimum(f + spacing / 2, band_hz[1]) - np.maximum(f - spacing / 2, band_hz[0]), 0.0, None) / spacing
    return overlap * (2.0 / n**2) / np.sinc(f * dt) ** 2


@dataclass(frozen=True)
class RouteResult:
    """One route of one system: per replicate and path the band mean squares of ``outputs`` (reporting units^2)
    and the mean and mean square of each product pair (SI)."""

    outputs: tuple[str, ...]
    mean_squares: np.ndarray  # (replicates, paths, outputs)
    pairs: tuple[tuple[str, str], ...]
    product_means: np.ndarray  # (replicates, paths, pairs)
    product_squares: np.ndarray
    dt: float
    record_s: float
    warmup_s: float

    @property
    def replicates(self) -> int:
        return self.mean_squares.shape[0]

    @property
    def paths(self) -> int:
        return self.mean_squares.shape[1]

    @property
    def recorded_s(self) -> float:
        return self.replicates * self.paths * self.record_s

    @property
    def duration_s(self) -> float:
        """Simulated time, warm-ups included, s."""
        return self.replicates * self.paths * (self.record_s + self.warmup_s)

    def pooled(self, confidence: float) -> dict[str, tuple[float, float, float]]:
        """RMS and interval of each output from all paths (each an independent batch)."""
        return {o: _rms_interval(self.mean_squares[:, :, i], confidence) for i, o in enumerate(self.outputs)}

    def replicate(self, r: int, confidence: float) -> dict[str, tuple[float, float, float]]:
        """RMS and interval of each output from the paths of replicate ``r``."""
        return {o: _rms_interval(self.mean_squares[r, :, i], confidence) for i, o in enumerate(self.outputs)}

    def worst_halfwidth(self, confidence: float) -> float:
        return max(halfwidth(v) for v in self.pooled(confidence).values())


def _rms_interval(mean_squares: np.ndarray, confidence: float) -> tuple[float, float, float]:
    mean, low, high = t_interval(mean_squares, confidence)
    return math.sqrt(mean), math.sqrt(max(low, 0.0)), math.sqrt(high)


def halfwidth(interval: tuple[float, float, float]) -> float:
    """Half the width of an RMS interval relative to its estimate."""
    rms, low, high = interval
    return (high - low) / (2.0 * rms)


def warmup_length(decay: float, settings: MonteCarloSettings) -> float:
    """Warm-up (s) of a path for a loop whose slowest mode decays at ``decay`` (1/s).

    A path from rest lacks ``exp(-2 decay t)`` of that mode's stationary variance at time ``t``; over a record
    of ``record_s`` after a warm-up ``w`` the mean square lacks at most ``exp(-2 decay w) / (2 decay record_s)``
    of it, which ``warmup_bias`` bounds.
    """
    rate = 2.0 * decay
    return max(settings.warmup_s, math.log(1.0 / (settings.warmup_bias * rate * settings.record_s)) / rate)


def _warmup_blocks(d: Discrete, settings: MonteCarloSettings) -> int:
    return math.ceil(warmup_length(d.decay, settings) / (LIFT * d.dt))


def _record(d: Discrete, seeds: list[np.random.SeedSequence], settings: MonteCarloSettings, W: float) -> np.ndarray:
    """The recorded outputs ``(outputs, steps, paths)`` of ``settings.paths`` paths per seed, side by side; a record
    has an FFT-friendly number of steps, at least ``record_s`` long."""
    warm = _warmup_blocks(d, settings)
    n_rec = sfft.next_fast_len(math.ceil(settings.record_s / d.dt), real=True)
    steps = (warm + math.ceil(n_rec / LIFT)) * LIFT
    rows, base = _noise_rows(d, steps)
    eta = np.hstack([np.random.Generator(np.random.PCG64(s)).standard_normal((rows, settings.paths)) for s in seeds])
    return _simulate(d, _signals(d, eta, steps, base, math.sqrt(W / d.dt)), warm)[:, :n_rec]


def band_mean_squares(Y: np.ndarray, dt: float, band_hz: tuple[float, float]) -> np.ndarray:
    """Band mean square ``(outputs, paths)`` of each record in ``Y`` (outputs, steps, paths) of step averages."""
    spectrum = sfft.rfft(Y, axis=1)
    return np.tensordot(band_weights(Y.shape[1], dt, band_hz), spectrum.real**2 + spectrum.imag**2, axes=(0, 1))


def _run_replicates(d: Discrete, seeds: list[np.random.SeedSequence], settings: MonteCarloSettings, W: float,
                    band_hz, factors: np.ndarray, banded: int, pair_rows: list[tuple[int, int]]):
    """Per replicate and path: the band mean squares (reporting units^2) and the products' mean and mean square."""
    Y = _record(d, seeds, settings, W)
    shape = (len(seeds), settings.paths)
    ms = band_mean_squares(Y[:banded], d.dt, band_hz) * (factors**2)[:, None]
    products = np.array([Y[i] * Y[j] for i, j in pair_rows]).reshape(len(pair_rows), *Y.shape[1:])
    means, squares = products.mean(axis=1).T, (products**2).mean(axis=1).T
    return (ms.T.reshape(*shape, banded), means.reshape(*shape, len(pair_rows)), squares.reshape(*shape, len(pair_rows)),
            Y.shape[1] * d.dt, _warmup_blocks(d, settings) * LIFT * d.dt)


def run_route(loop, tau: float, W: float, band_hz: tuple[float, float], settings: MonteCarloSettings,
              seed_of: Callable[[int], np.random.SeedSequence], banded: tuple[str, ...] | None = None,
              pairs: tuple[tuple[str, str], ...] = (), progress: Callable[[str], None] | None = None,
              label: str = "") -> RouteResult:
    """The main route: simulate ``loop`` (rear noise = front noise delayed by ``tau`` s, intensity ``W`` m^2/s) until
    every pooled interval of the ``banded`` outputs (default: all) is within the target, replicate ``r`` from
    ``seed_of(r)``.

    ``pairs`` name outputs whose full-band products are averaged (point samples); ``progress`` gets a short
    text after a chunk of paths when :data:`PROGRESS_INTERVAL_S` seconds have passed since the last one.
    """
    settings.check_band(band_hz)
    banded = tuple(banded or loop.outputs)
    order = list(banded) + [o for o in loop.outputs if o not in banded]
    rows = [loop.outputs.index(o) for o in order]
    view = _Reordered(loop, rows)
    d = discretise(view, tau, settings.dt, len(banded))
    factors = np.array([scale(o) for o in banded])
    pair_rows = [(order.index(a), order.index(b)) for a, b in pairs]

    def batch(chunk: list[int]):
        return _run_replicates(d, [seed_of(r) for r in chunk], settings, W, band_hz, factors, len(banded), pair_rows)

    return _until_target(batch, max(1, MAX_PATHS // settings.paths), banded, tuple(pairs), d.dt, settings, progress, label)


def _until_target(batch: Callable[[list[int]], tuple], per_chunk: int, outputs: tuple[str, ...],
                  pairs: tuple[tuple[str, str], ...], dt: float, settings: MonteCarloSettings,
                  progress: Callable[[str], None] | None, label: str) -> RouteResult:
    """Replicates of one route, ``per_chunk`` at a time through ``batch`` (replicate numbers -> the mean squares,
    products' means and mean squares, record and warm-up lengths), added until every pooled interval is within
    the target (or ``max_replicates``)."""
    report = progress if isinstance(progress, Throttled) else Throttled(progress)
    parts, total, done = [], settings.replicates, 0
    while True:
        while done < total:
            chunk = list(range(done, min(total, done + per_chunk)))
            parts.append(batch(chunk))
            done = chunk[-1] + 1
            report(f"{label}: {done} replicates so far")
        result = RouteResult(outputs, np.concatenate([p[0] for p in parts]), pairs, np.concatenate([p[1] for p in parts]),
                             np.concatenate([p[2] for p in parts]), dt, parts[0][3], parts[0][4])
        worst = result.worst_halfwidth(settings.confidence)
        if worst <= settings.target_halfwidth or total >= settings.max_replicates:
            return result
        # The half-width falls as one over the root of the paths: ask what that predicts, no margin (a noisy
        # variance estimate overshoots as often as it falls short, and falling short costs one more round, not more paths).
        total = min(settings.max_replicates, max(total + 1, math.ceil(total * (worst / settings.target_halfwidth) ** 2)))


# ----------------------------------------------------------------------------- the EOM route

EOM_PATHS = 32  # paths side by side in the EOM route's recursion: one matrix product per block of steps for all
KERNEL_SPACING_S = 2.5e-4  # the feed-forward kernel's samples at most this far apart (s): it is linear between them


def eom_law(design: Design, windows: Mapping[str, float]) -> eom.Law:
    """A design's control law as the EOM route takes it: ``K1`` with the design's state names and, for each
    previewed white noise of ``windows`` (s, by disturbance name), the feed-forward gain
    ``K2 e^{A_k s} P D_c`` sampled over its window (``A_k = A_c^T``, or ``A_c`` under the reading
    ``preview_kernel: as_printed``). These are the gains of eqs 78-83, not a model of the car or the road."""
    kernel_matrix = design.Ac.T if design.readings.preview_kernel == "closed_loop_transpose" else design.Ac
    previews = []
    for name, window in windows.items():
        if window <= 0:
            continue
        count = max(2, math.ceil(window / KERNEL_SPACING_S))
        advance = sla.expm(kernel_matrix * (window / count))
        column = [design.P @ design.model.D[:, design.model.disturbances.index(name)]]
        for _ in range(count):
            column.append(advance @ column[-1])
        previews.append(eom.Preview(name, float(window), design.K2 @ np.array(column).T))
    return eom.Law(tuple(design.model.states), design.K1, tuple(previews))


def eom_setup(design: Design | None, point: OperatingPoint, preview_time: float) -> eom.Setup:
    """What the EOM route runs for ``design`` (``None``: the passive car) at ``point``, look-ahead over
    ``preview_time`` (s): the vehicle's and the road's parameters as floats, the readings it needs as strings, and
    the design's control law (:func:`eom_law`)."""
    case = point.case
    car = eom.Car.from_mapping(asdict(case.vehicle))
    road = dict(speed=point.speed, alpha=case.road.alpha, sigma2=case.road.sigma2, driver_side=case.readings.driver_side,
                integral_signal=case.readings.integral_signal)
    if design is None:
        return eom.Setup("passive", car, **road)
    return eom.Setup(design.system.plant, car, **road, law=eom_law(design, point.preview_windows(design.system, preview_time)))


def run_eom_route(setup: eom.Setup, band_hz: tuple[float, float], settings: MonteCarloSettings,
                  seed_of: Callable[[int], np.random.SeedSequence], progress: Callable[[str], None] | None = None,
                  label: str = "") -> RouteResult:
    """The EOM route: :func:`halfcar.analysis.eom.run` on ``setup``, step at most ``settings.eom_dt``, replicates
    added until every pooled interval of the criteria is within the target; band mean squares in reporting units."""
    settings.check_band(band_hz)
    system = eom.linear_system(setup)
    plan = eom.schedule(setup, settings.eom_dt, warmup_length(system.decay, settings), settings.record_s)
    factors = np.array([scale(o) for o in eom.OUTPUTS]) ** 2

    def batch(chunk: list[int]):
        ms = eom.run(setup, plan, [seed_of(r) for r in chunk], settings.paths, band_hz, system) * factors
        no_products = np.zeros((len(chunk), settings.paths, 0))
        return ms, no_products, no_products, plan.record * plan.h, plan.warmup * plan.h

    return _until_target(batch, max(1, EOM_PATHS // settings.paths), eom.OUTPUTS, (), plan.h, settings, progress, label)


class Throttled:
    """``progress`` called with a text at most every ``interval`` seconds (always when ``force``): cheap to call often."""

    def __init__(self, progress: Callable[[str], None] | None, interval: float = PROGRESS_INTERVAL_S):
        self.progress, self.interval, self.last = progress, interval, time.monotonic()

    def __call__(self, text: str, force: bool = False) -> None:
        if self.progress is not None and (force or time.monotonic() - self.last >= self.interval):
            self.progress(text)
            self.last = time.monotonic()


class _Reordered:
    """``loop`` with its outputs in the order ``rows`` (the step-averaged ones first)."""

    def __init__(self, loop, rows):
        self.A, self.D, self.C = loop.A, loop.D, loop.C[rows]
        self.K, self.G, self.H, self.windows = loop.K, loop.G, loop.H, loop.windows
        self.Cr = None if loop.Cr is None else loop.Cr[rows]
        self.has_preview = loop.has_preview
        self.previewed = loop.previewed


# ----------------------------------------------------------------------------- tables

def monte_carlo_tables(point: OperatingPoint, systems: Mapping[str, System], designs: Mapping[str, Design],
                       frequency: Mapping[str, Mapping[str, float]], preview_time: float,
                       settings: MonteCarloSettings, progress: Callable[[str], None] | None = None,
                       design_road: Mapping[str, Mapping[str, float]] | None = None) -> dict[str, pd.DataFrame]:
    """Both routes for every system of ``systems`` (the systems table, in its order: it fixes the seeds).

    ``frequency[system][criterion]`` is the frequency-domain RMS on the exact road, ``design_road[system][criterion]``
    the one on the design's own road (mode ``paper``; default: the exact road's). Returns the tables ``table``
    (pooled RMS of both routes, and each route's difference from the design's own road), ``replicates`` (every
    replicate's interval), ``coverage`` (how often a replicate interval holds the frequency value, per route, with
    its Wilson interval) and ``actuators`` (the power from the main route's paths).
    """
    band_hz = point.case.band_hz
    settings.check_band(band_hz)
    report = Throttled(progress)
    start = time.monotonic()
    tau, W = point.delay, point.intensity
    rows, replicate_rows, power = [], [], []
    for i, s in enumerate(systems.values()):
        d = designs.get(s.id) if s.controlled else None
        outputs = CRITERIA + (ACTUATOR_SIGNALS if s.controlled else ())
        pairs = tuple(pair for _, pair in ACTUATORS) if s.controlled else ()
        seed_of = {route: (lambda r, k=k: replicate_seed(settings.seed, i, k, r)) for k, route in enumerate(ROUTES)}
        results = {"main": run_route(system_loop(point, d, preview_time, outputs), tau, W, band_hz, settings, seed_of["main"],
                                     CRITERIA, pairs, report, f"{s.id} main"),
                   "eom": run_eom_route(eom_setup(d, point, preview_time), band_hz, settings, seed_of["eom"], report,
                                        f"{s.id} eom")}
        for route, res in results.items():
            report(f"{s.id} {route}: {res.replicates} replicates, {res.duration_s:.0f} s simulated, pooled half-width "
                   f"at most {100 * res.worst_halfwidth(settings.confidence):.2f} %")
        own_road = (design_road or frequency)[s.id]
        rows += _table_rows(s.id, seed_label(settings.seed, i), results, frequency[s.id], own_road, settings.confidence)
        for k, route in enumerate(ROUTES):
            res = results[route]
            for r in range(res.replicates):
                for c, (rms, low, high) in res.replicate(r, settings.confidence).items():
                    replicate_rows.append({"system": s.id, "criterion": c, "route": route, "replicate": r,
                                           "seed": seed_label(settings.seed, i, k, r), "rms": rms, "ci_low": low, "ci_high": high,
                                           "inside": bool(low <= frequency[s.id][c] <= high)})
        power += _power_rows(s.id, results["main"], settings.confidence)
    replicates = pd.DataFrame(replicate_rows)
    count = len(replicates) // len(CRITERIA)
    report(f"{len(systems)} systems, two routes, {count} replicates in {time.monotonic() - start:.1f} s", force=True)
    return {"table": pd.DataFrame(rows), "replicates": replicates, "coverage": coverage_table(replicates, settings.confidence),
            "actuators": pd.DataFrame(power, columns=POWER_COLUMNS)}


def _table_rows(system: str, seed: str, results: Mapping[str, RouteResult], frequency: Mapping[str, float],
                design_road: Mapping[str, float], confidence: float) -> list[dict]:
    main, other = results["main"], results["eom"]
    pooled, pooled_eom = main.pooled(confidence), other.pooled(confidence)
    rows = []
    for c in CRITERIA:
        own = float(design_road[c])
        rows.append({"system": system, "criterion": c, "rms_frequency": float(frequency[c]), "rms_time": pooled[c][0],
                     "ci_low": pooled[c][1], "ci_high": pooled[c][2], "seed": seed, "replicates": main.replicates,
                     "paths": main.replicates * main.paths, "duration_s": main.duration_s, "recorded_s": main.recorded_s,
                     "dt_s": main.dt, "halfwidth_pct": 100 * halfwidth(pooled[c]),
                     "rms_eom": pooled_eom[c][0], "eom_ci_low": pooled_eom[c][1], "eom_ci_high": pooled_eom[c][2],
                     "eom_replicates": other.replicates, "eom_paths": other.replicates * other.paths,
                     "eom_duration_s": other.duration_s, "eom_dt_s": other.dt,
                     "eom_halfwidth_pct": 100 * halfwidth(pooled_eom[c]),
                     "rms_design_road": own, "design_road_gap": float(frequency[c]) - own,
                     "design_road_gap_eom": pooled_eom[c][0] - own, "design_road_gap_eom_low": pooled_eom[c][1] - own,
                     "design_road_gap_eom_high": pooled_eom[c][2] - own})
    return rows


POWER_COLUMNS = ["system", "actuator", "power_mean_W_mc", "ci_low", "ci_high", "power_rms_W_mc", "rms_ci_low", "rms_ci_high"]


def _power_rows(system: str, result: RouteResult, confidence: float) -> list[dict]:
    """Mean power and RMS power of each actuator with their t-intervals over the paths, W."""
    rows = []
    for j, (where, _) in enumerate(ACTUATORS[:len(result.pairs)]):
        mean, low, high = t_interval(result.product_means[:, :, j], confidence)
        rms = _rms_interval(result.product_squares[:, :, j], confidence)
        rows.append(dict(zip(POWER_COLUMNS, (system, where, mean, low, high, *rms))))
    return rows


def coverage_table(replicates: pd.DataFrame, confidence: float) -> pd.DataFrame:
    """Per route: how many replicate intervals hold the frequency-domain RMS, with the Wilson interval (at 95 %) of
    that proportion and the intervals' nominal ``confidence``. The five criteria of one replicate share its paths,
    so their hits are not independent: the Wilson interval, which assumes they are, is somewhat too narrow."""
    rows = []
    for route in ROUTES:
        sub = replicates[replicates.route == route]
        inside, n = int(sub.inside.sum()), len(sub)
        low, high = wilson_interval(inside, n, 0.95)
        rows.append({"route": route, "intervals": n, "inside": inside, "coverage": inside / n, "wilson_low": low,
                     "wilson_high": high, "confidence": confidence})
    return pd.DataFrame(rows)
