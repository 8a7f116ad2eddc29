"""Time-domain Monte Carlo on a random road: a route to the RMS values that shares nothing with the PSD chain.

The road is realised in time (eqs 39-47): a white noise ``xi_f`` of intensity
``W = 2 alpha v sigma^2`` (eq 40), held constant over each step ``dt`` (samples
of variance ``W / dt``, pre-emphasised so that their spectrum is flat over the
band), drives the front shaping filter; the rear white noise
is the same sequence delayed by exactly ``tau = L / v`` (``dt`` divides
``tau``). Every system runs in closed loop on its truth model, its preview
vector (eq 83) computed from the known future road as a finite sum over the
window of exact kernel integrals. The state recursion is the exact
discretisation of the closed loop (zero-order hold for the noise, first-order
hold for the preview vector), run in the loop's modal coordinates.

Estimator: the run is cut into batches after a warm-up; in each batch the
band-limited mean square of every output is the Welch PSD (Hann window,
segments of ``segment_s``, half overlap) integrated over the band
(trapezoid, band edges interpolated). The batches are independent to a very
good approximation (each is many times longer than the slowest closed-loop
time constant), so the batch means give a t-interval for the mean square,
mapped to the RMS by the square root. Batches are added until every
interval's half-width is at most ``target_halfwidth`` of its RMS, or
``max_batches`` are reached. Full-band second moments of chosen output
pairs (actuator force times stroke rate: the power) are estimated the same
way from time averages of the sampled products.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.fft as fft
from scipy import signal, stats

from .case import Case
from .criteria import CRITERIA, scale
from .engine import ClosedLoop
from .params import InputError
from .psd import system_loop
from .road import white_noise_intensity
from .synthesis import Design


@dataclass(frozen=True)
class MonteCarloSettings:
    """Run settings (s unless stated). ``confidence`` in (0, 1); ``target_halfwidth`` relative to the RMS."""

    dt: float = 0.0025
    batch_s: float = 80.0
    min_batches: int = 12
    max_batches: int = 200
    target_halfwidth: float = 0.01
    confidence: float = 0.95
    warmup_s: float = 10.0
    segment_s: float = 25.0
    seed: int = 20261214

    def __post_init__(self):
        checks = {
            "dt": (self.dt > 0, "must be > 0 s"),
            "batch_s": (self.batch_s > 0, "must be > 0 s (a non-positive simulation length)"),
            "min_batches": (self.min_batches >= 2, "must be >= 2 (a confidence interval needs two batches)"),
            "max_batches": (self.max_batches >= self.min_batches, "must be >= min_batches"),
            "target_halfwidth": (self.target_halfwidth > 0, "must be > 0"),
            "confidence": (0 < self.confidence < 1, "must lie in (0, 1)"),
            "warmup_s": (self.warmup_s >= 0, "must be >= 0 s"),
            "segment_s": (0 < self.segment_s <= self.batch_s, "must be > 0 s and at most batch_s"),
        }
        for key, (ok, allowed) in checks.items():
            if not ok:
                raise InputError("monte_carlo", f"monte_carlo.{key}", getattr(self, key), allowed)


@dataclass(frozen=True)
class MonteCarloResult:
    """Per output: RMS estimate and its interval (reporting units); per product pair: mean and interval (SI)."""

    rms: dict
    ci: dict
    products: dict
    product_ci: dict
    product_square: dict
    batches: int
    duration_s: float
    dt: float


def _modal(loop: ClosedLoop, dt: float):
    """Eigen-decomposition of the closed loop with the exact one-step factors of each mode."""
    lam, V = loop.eigensystem("A")
    Vinv = np.linalg.inv(V)
    a = np.exp(lam * dt)
    zoh = dt * np.ones_like(lam)  # (e^{lam dt} - 1) / lam, with its limit dt at lam = 0
    nz = np.abs(lam * dt) > 1e-12
    zoh[nz] = np.expm1(lam[nz] * dt) / lam[nz]
    # first-order hold: x+ = a x + g0 f[k] + g1 f[k+1] for f linear over the step
    g1 = (zoh - dt) / (lam * dt)  # the closed loop is stable: no eigenvalue is zero
    g0 = zoh - g1
    upper = lam.imag > 0
    real = lam.imag == 0
    return lam, V, Vinv, a, zoh, g0, g1, upper | real, upper


def _preview_taps(loop: ClosedLoop, dt: float) -> list[tuple[int, np.ndarray]]:
    """Per previewed channel: ``(channel, taps[j])`` with ``r_k += taps[j] xi_c[k + j]``, the exact integral of
    ``e^{A_k s} H_c`` over the part of step ``j`` inside the window."""
    out = []
    if not loop.has_preview:
        return out
    mu, W = loop.eigensystem("K")
    Winv = np.linalg.inv(W)
    for c in loop.previewed():
        T = float(loop.windows[c])
        steps = int(np.ceil(T / dt - 1e-9))
        lo = np.arange(steps) * dt
        hi = np.minimum(lo + dt, T)
        ints = (np.exp(np.outer(hi, mu)) - np.exp(np.outer(lo, mu))) / mu[None, :]  # (steps, k)
        taps = (ints * (Winv @ loop.H[:, c])[None, :]) @ W.T  # (steps, kernel states)
        out.append((c, np.real_if_close(taps, tol=1e6).real))
    return out


# The held samples' spectrum falls as sinc^2(w dt / 2); a three-tap pre-emphasis
# (13/12, -1/24 on each neighbour) makes it flat to fourth order in w dt, so the
# simulated road has the white noise's spectrum over the band (-0.2 % on the tyre
# deflections without it at dt = 2.5 ms).
PRE_EMPHASIS = (-1.0 / 24.0, 13.0 / 12.0, -1.0 / 24.0)


class _Noise:
    """The front white-noise samples, block by block from a seeded generator (zero before the start), pre-emphasised."""

    def __init__(self, seed: int, block: int, std: float):
        self.seed, self.block, self.std = seed, block, std
        self.cache: dict[int, np.ndarray] = {}

    def _block(self, b: int) -> np.ndarray:
        if b < 0:
            return np.zeros(self.block)
        if b not in self.cache:
            if len(self.cache) > 4:
                self.cache.pop(min(self.cache))
            self.cache[b] = self.std * np.random.default_rng([self.seed, b]).standard_normal(self.block)
        return self.cache[b]

    def raw(self, lo: int, hi: int) -> np.ndarray:
        first, last = lo // self.block, (hi - 1) // self.block
        data = np.concatenate([self._block(b) for b in range(first, last + 1)])
        return data[lo - first * self.block: hi - first * self.block]

    def get(self, lo: int, hi: int) -> np.ndarray:
        eta = self.raw(lo - 1, hi + 1)
        a, b, c = PRE_EMPHASIS
        return a * eta[:-2] + b * eta[1:-1] + c * eta[2:]


def _band_mean_square(y: np.ndarray, fs: float, nperseg: int, band_hz: tuple[float, float]) -> np.ndarray:
    """Welch PSD of each row of ``y`` integrated over ``band_hz`` (edges interpolated, trapezoid)."""
    f, S = signal.welch(y, fs=fs, window="hann", nperseg=nperseg, noverlap=nperseg // 2, axis=-1)
    f1, f2 = band_hz
    inside = (f > f1) & (f < f2)
    grid = np.concatenate([[f1], f[inside], [f2]])
    out = np.empty(y.shape[0])
    for i in range(y.shape[0]):
        out[i] = np.trapezoid(np.interp(grid, f, S[i]), grid)
    return out


def _interval(samples: np.ndarray, confidence: float) -> tuple[float, float, float]:
    """Mean and t-interval of batch means."""
    n = samples.size
    mean = float(samples.mean())
    half = float(stats.t.ppf(0.5 + confidence / 2, n - 1) * samples.std(ddof=1) / np.sqrt(n))
    return mean, mean - half, mean + half


def random_road_run(case: Case, speed: float, design: Design | None = None, preview_time: float = 0.0,
                    outputs: tuple[str, ...] = CRITERIA, products: tuple[tuple[str, str], ...] = (),
                    settings: MonteCarloSettings = MonteCarloSettings(),
                    band_hz: tuple[float, float] | None = None, stop_on: tuple[str, ...] | None = None) -> MonteCarloResult:
    """Simulate the system on an exact-delay random road and estimate the band RMS of ``outputs``.

    ``products`` are pairs of ``outputs`` whose full-band mean product (and
    mean squared product) is also estimated, in SI units (e.g. actuator force
    times stroke rate: the mean and mean square of the delivered power).
    ``stop_on``: the outputs whose intervals decide when to stop (default all).
    """
    loop = system_loop(case, speed, design, preview_time, outputs)
    factors = tuple(scale(o) for o in outputs)
    return run_loop(loop, case.vehicle.delay(speed), white_noise_intensity(case.road, speed), factors, products, settings,
                    band_hz or case.band_hz, stop_on)


def run_loop(loop: ClosedLoop, tau: float, W: float, factors: tuple[float, ...], products: tuple[tuple[str, str], ...],
             settings: MonteCarloSettings, band_hz: tuple[float, float], stop_on: tuple[str, ...] | None = None) -> MonteCarloResult:
    """The Monte Carlo of a closed loop whose rear channel is its front one delayed by ``tau`` (s), white-noise
    intensity ``W`` (m^2/s); ``factors`` scale each output's RMS to its reporting unit."""
    outputs = loop.outputs
    index = {o: i for i, o in enumerate(outputs)}
    shift = max(1, int(round(tau / settings.dt)))
    dt = tau / shift  # the rear noise is the front one exactly `shift` steps earlier
    shifts = (0, shift)
    lam, V, Vinv, a, zoh, g0, g1, keep, upper = _modal(loop, dt)
    modes = np.nonzero(keep)[0]
    weight = np.where(upper[modes], 2.0, 1.0)  # conjugate modes counted once, twice their real part
    CV = (loop.C @ V)[:, modes] * weight[None, :]

    # Each mode's input is an FIR of the front noise: the ZOH noise input of both channels, and the
    # preview vector through G (first-order hold: r_k and r_{k+1}); the outputs see -C_r r_k directly.
    ptaps = _preview_taps(loop, dt)
    lo = -max(shifts)
    hi = 1 + max([len(t) - 1 - shifts[c] for c, t in ptaps] + [0])
    width = hi - lo + 1
    b = np.zeros((modes.size, width), dtype=complex)
    out_fir = np.zeros((len(outputs), width))
    VD = Vinv @ loop.D
    for c in range(loop.D.shape[1]):
        b[:, -shifts[c] - lo] += zoh[modes] * VD[modes, c]
    if ptaps:
        VG = (Vinv @ loop.G)[modes]
        for c, taps in ptaps:
            for j in range(taps.shape[0]):
                k = j - shifts[c] - lo
                g = VG @ taps[j]
                b[:, k] -= g0[modes] * g
                b[:, k + 1] -= g1[modes] * g
                out_fir[:, k] -= loop.Cr @ taps[j]

    # batches a little shorter than asked so that each batch's FFTs have a power-of-two length
    nfft = int(2 ** np.ceil(np.log2(settings.batch_s / dt)))
    n_batch = nfft - width
    warm = int(np.ceil(settings.warmup_s / (n_batch * dt)))  # whole batches discarded first
    nperseg = int(round(settings.segment_s / dt))
    noise = _Noise(settings.seed, n_batch, np.sqrt(W / dt))
    taps = np.nonzero(np.any(b != 0, axis=0))[0]
    direct = taps.size <= 8  # without preview the inputs are two delayed copies of the noise: no FFT needed
    B = fft.fft(b[:, ::-1], nfft, axis=1)
    O = fft.rfft(out_fir[:, ::-1], nfft, axis=1)
    zi = np.zeros((modes.size, 1), dtype=complex)
    factors = np.asarray(factors)
    # band RMS for the outputs that decide when to stop (the criteria); the others only enter products
    banded = [index[o] for o in (stop_on or outputs)]
    ms, prods, prods2 = [], [], []
    start, batches, n = 0, 0, n_batch  # the car starts at rest on a flat road: no noise before sample 0
    while True:
        seg = noise.get(start + lo, start + n + hi)
        if direct:
            U = sum(b[:, i, None] * seg[None, i:i + n] for i in taps)
        else:
            U = fft.ifft(fft.fft(seg, nfft)[None, :] * B, axis=1)[:, width - 1: width - 1 + n]
        Z = np.empty_like(U)
        for m in range(modes.size):
            Z[m], zi[m] = signal.lfilter([0.0, 1.0], [1.0, -a[modes[m]]], U[m], zi=zi[m])
        Y = (CV @ Z).real
        if ptaps:
            Y += fft.irfft(fft.rfft(seg, nfft)[None, :] * O, nfft, axis=1)[:, width - 1: width - 1 + n]
        start += n
        if warm:
            warm -= 1
            continue
        ms.append(_band_mean_square(Y[banded], 1.0 / dt, nperseg, band_hz) * factors[banded]**2)
        prods.append([np.mean(Y[index[p]] * Y[index[q]]) for p, q in products])
        prods2.append([np.mean((Y[index[p]] * Y[index[q]]) ** 2) for p, q in products])
        batches += 1
        if batches >= settings.min_batches:
            arr = np.array(ms)
            worst = 0.0
            for i in range(len(banded)):
                mean, low, high = _interval(arr[:, i], settings.confidence)
                worst = max(worst, (np.sqrt(high) - np.sqrt(max(low, 0.0))) / (2 * np.sqrt(mean)))
            if worst <= settings.target_halfwidth or batches >= settings.max_batches:
                break
    arr = np.array(ms)
    rms, ci = {}, {}
    for i, o in enumerate(outputs[k] for k in banded):
        mean, low, high = _interval(arr[:, i], settings.confidence)
        rms[o] = float(np.sqrt(mean))
        ci[o] = (float(np.sqrt(max(low, 0.0))), float(np.sqrt(high)))
    pr, pr_ci, pr2 = {}, {}, {}
    if products:
        P, P2 = np.array(prods), np.array(prods2)
        for j, pair in enumerate(products):
            mean, low, high = _interval(P[:, j], settings.confidence)
            pr[pair], pr_ci[pair] = mean, (low, high)
            pr2[pair] = _interval(P2[:, j], settings.confidence)
    return MonteCarloResult(rms, ci, pr, pr_ci, pr2, batches, batches * n_batch * dt, dt)
