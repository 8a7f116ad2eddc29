"""Closed-loop frequency responses, output PSDs and RMS (paper section 3.3).

The frequency engine evaluates, for thousands of frequencies at once, the
response of named outputs to the two road white noises ``xi_f`` and ``xi_r``
of the truth model (see :mod:`halfcar.augment`), with the look-ahead preview
feed-forward of eq 83 in closed form:

    r(jw) = F(w) P D_prev xi_prev(jw),
    F(w)  = (A_c' + jw I)^-1 (exp((A_c' + jw I) t_p) - I),

which is eq 83 for a stationary input (the misprints ``A_sc`` and
``e^{A_c s}`` of eqs 84-88 are DESIGN.md known issue 4). The state equation
is ``x' = A_c x - B K2 r + D xi`` and an output ``y = c_x x + c_u u`` with
``u = -K1 x - K2 r``.

Two routes give the same numbers: one eigendecomposition of the closed loop
and of ``A_c'`` (fast, vectorised) and, when an eigenbasis is ill-conditioned,
batched linear solves on a Hessenberg form with ``exp(A_c' t_p)`` computed
once (``exp((A_c' + jwI) t) = e^{jwt} exp(A_c' t)`` because ``jwI`` commutes).

Road modes combine the two channels into the output PSD:
``independent`` (front and rear white noises uncorrelated, each with PSD
``S_Q``), ``pade`` (rear = second-order Padé delay of front), ``exact``
(rear = front delayed by ``tau = L / v``) and ``pade1`` (the first-order form
eq 62 prints, kept only to measure that misprint).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.integrate import simpson

from .augment import truth_model
from .linear import StateSpace
from .params import InputError, Road, Vehicle, check_preview_time, check_speed
from .readings import Readings
from .road import exact_delay_response, pade_response, pade_state_space, white_noise_intensity, white_noise_psd
from .synthesis import Design

CRITERIA = ("FTD", "RTD", "FSD", "RSD", "HPA")
UNITS = {"FTD": "m", "RTD": "m", "FSD": "m", "RSD": "m", "HPA": "g", "a_d": "g"}
ROAD_MODES = ("independent", "pade", "exact", "pade1")
GRAVITY = 9.81  # m/s^2 per g, as the paper reports accelerations in g
EIGENBASIS_COND_LIMIT = 1e8


class SpectrumError(RuntimeError):
    """A PSD could not be computed reliably (non-finite, or not converged on the grid)."""


def frequency_grid(band_hz: tuple[float, float], n_freq: int) -> np.ndarray:
    """Log-spaced angular frequencies (rad/s) covering ``band_hz`` (Hz) with ``n_freq`` points."""
    f1, f2 = float(band_hz[0]), float(band_hz[1])
    if not (0 < f1 < f2):
        raise InputError("band_hz", "band_hz", [f1, f2], "must satisfy 0 < f1 < f2 (Hz)")
    if int(n_freq) < 16:
        raise InputError("n_freq", "n_freq", n_freq, "must be at least 16 points")
    return 2.0 * np.pi * np.geomspace(f1, f2, int(n_freq))


def output_scale(name: str) -> float:
    """Factor from SI to the reporting unit (accelerations in g)."""
    return 1.0 / GRAVITY if UNITS.get(name) == "g" else 1.0


def _reciprocal(re: np.ndarray, re2: np.ndarray, im: np.ndarray) -> np.ndarray:
    """``1 / (re + j im)`` in real arithmetic, ``re2 = re**2`` precomputed (broadcast over frequencies)."""
    d = im * im
    d += re2
    out = np.empty(d.shape, dtype=complex)
    np.divide(re, d, out=out.real)
    np.divide(im, d, out=out.imag)
    np.negative(out.imag, out=out.imag)
    return out


@dataclass(frozen=True)
class ClosedLoop:
    """A design (or the passive car) wired to its truth model.

    ``A`` is the closed-loop matrix of the truth model, ``D`` its input matrix
    for the channels ``(xi_f, xi_r)``; ``C`` are the output rows after
    substituting the feedback, ``Cu`` the output rows on ``u`` (for the preview
    term). When the design has look-ahead preview, ``G = B K2`` injects the
    preview vector ``r`` and ``H = P D_prev M`` maps the true channels to it
    (``M`` drops ``xi_r`` when only the front is previewed through the delay
    model).
    """

    A: np.ndarray
    D: np.ndarray
    C: np.ndarray
    outputs: tuple[str, ...]
    Ac_design: np.ndarray | None = None
    G: np.ndarray | None = None
    H: np.ndarray | None = None
    CuK2: np.ndarray | None = None
    preview_time: float = 0.0
    kernel: str = "closed_loop_transpose"

    @property
    def has_preview(self) -> bool:
        return self.G is not None and self.preview_time > 0.0

    def _kernel_matrix(self) -> np.ndarray:
        return self.Ac_design.T if self.kernel == "closed_loop_transpose" else self.Ac_design

    def response(self, omega: np.ndarray, method: str = "auto") -> np.ndarray:
        """Complex response ``Y[f, output, channel]`` per unit white noise.

        ``method``: ``"eig"`` (eigendecomposition), ``"solve"`` (batched
        Hessenberg solves) or ``"auto"`` (eig unless an eigenbasis has a
        condition number above :data:`EIGENBASIS_COND_LIMIT`).
        """
        omega = np.asarray(omega, dtype=float)
        if method == "auto":
            method = "eig" if self._eigen_ok() else "solve"
        Y = self._response_eig(omega) if method == "eig" else self._response_solve(omega)
        if not np.all(np.isfinite(Y)):
            raise SpectrumError("non-finite frequency response")
        return Y

    def _eigensystem(self, which: str) -> tuple[np.ndarray, np.ndarray]:
        """Eigenvalues and eigenvectors of ``A`` (``"A"``) or of the preview kernel (``"K"``), computed once.

        :meth:`_eigen_ok` and :meth:`_response_eig` share them. The matrices of
        this frozen dataclass are not to be modified in place, so the result is
        kept in the instance ``__dict__`` (not a field: equality, ``repr`` and
        ``dataclasses.replace`` do not see it).
        """
        cache = self.__dict__.setdefault("_eigen_cache", {})
        if which not in cache:
            cache[which] = np.linalg.eig(self.A if which == "A" else self._kernel_matrix())
        return cache[which]

    def _eigen_ok(self) -> bool:
        lam, V = self._eigensystem("A")
        if np.linalg.cond(V) > EIGENBASIS_COND_LIMIT:
            return False
        if self.has_preview:
            mu, W = self._eigensystem("K")
            if np.linalg.cond(W) > EIGENBASIS_COND_LIMIT:
                return False
        return True

    def _response_eig(self, omega: np.ndarray) -> np.ndarray:
        # Modal coordinates of A (and of the kernel for the preview). The
        # frequencies sit on the last, contiguous axis and are taken in blocks
        # that keep every temporary small (cache-resident, no page faults of
        # fresh large allocations); each contraction is one matrix product and
        # no transcendental function runs on the (states x frequencies) grid.
        block = 512
        lam, V = self._eigensystem("A")
        Vinv = np.linalg.inv(V)
        Ct = self.C @ V
        n_out, n_ch = self.C.shape[0], self.D.shape[1]
        # Y_direct[o, c] = sum_n Ct[o, n] (Vinv D)[n, c] / (jw - lam_n): one product with the resolvent
        M = (Ct[:, None, :] * (Vinv @ self.D).T[None, :, :]).reshape(n_out * n_ch, -1)
        lam_re2 = lam.real[:, None] ** 2
        lam_re = -lam.real[:, None]
        lam_im = lam.imag[:, None]
        if self.has_preview:
            mu, W = self._eigensystem("K")
            Winv = np.linalg.inv(W)
            tp = self.preview_time
            # g = expm1(s tp) / s for s = mu + jw, the eigenvalues of A_c' + jw I, from
            # expm1(x + iy) = expm1(x) + 2i e^x sin(y/2) e^{iy/2} (no cancellation for small s)
            # with e^{iy/2} = e^{i Im(mu) tp / 2} e^{i w tp / 2}.
            rot = np.exp(0.5j * tp * mu.imag)[:, None]
            x = tp * mu.real[:, None]
            two_j_ex = 2j * np.exp(x)
            ex_m1 = np.expm1(x)
            mu_re = mu.real[:, None]
            mu_re2 = mu_re**2
            mu_im = mu.imag[:, None]
            Ht = (Winv @ self.H).T[:, :, None]  # (channel, k, 1)
            Gt = Vinv @ self.G @ W
            CuW = self.CuK2 @ W
        Y = np.empty((omega.size, n_out, n_ch), dtype=complex)
        for start in range(0, omega.size, block):
            part = slice(start, start + block)
            w = omega[None, part]
            resolvent = _reciprocal(lam_re, lam_re2, w - lam_im)  # 1 / (jw - lam), shape (n, F)
            Yp = (M @ resolvent).reshape(n_out, n_ch, -1)  # (output, channel, F)
            if self.has_preview:
                half = rot * np.exp(0.5j * tp * w)
                g = two_j_ex * half.imag
                g *= half
                g += ex_m1
                g *= _reciprocal(mu_re, mu_re2, mu_im + w)  # divided by s = mu + jw: (k, F)
                gH = Ht * g[None]  # F(w) H in the kernel eigenbasis: (channel, k, F)
                P = Gt @ gH  # (channel, n, F)
                P *= resolvent[None]  # modal states driven by the preview
                Q = Ct @ P
                Q += CuW @ gH  # (channel, output, F)
                Yp -= Q.transpose(1, 0, 2)
            Y[part] = Yp.transpose(2, 0, 1)  # (F, output, channel)
        return Y

    def preview_vector(self, omega: np.ndarray) -> np.ndarray:
        """``F(w) H`` by batched solves: shape (F, n, channels)."""
        block = 512  # frequencies per batched solve: keeps the stack of matrices cache-sized
        K = self._kernel_matrix()
        n = K.shape[0]
        Hh, Z = sla.hessenberg(K, calc_q=True)
        E = sla.expm(Hh * self.preview_time)
        rhs0 = Z.T @ self.H
        ERhs0 = E @ rhs0
        jw = 1j * np.asarray(omega, dtype=float)
        diagonal = np.arange(n)
        out = np.empty((jw.size, n, rhs0.shape[1]), dtype=complex)
        for start in range(0, jw.size, block):
            part = slice(start, start + block)
            lhs = np.empty((jw[part].size, n, n), dtype=complex)  # Hh + jw I, one matrix per frequency
            lhs[...] = Hh
            lhs[:, diagonal, diagonal] += jw[part, None]
            rhs = np.exp(jw[part] * self.preview_time)[:, None, None] * ERhs0[None] - rhs0[None]
            out[part] = Z @ np.linalg.solve(lhs, rhs)
        return out

    def _response_solve(self, omega: np.ndarray) -> np.ndarray:
        block = 512  # frequencies per batched solve: keeps the stack of matrices cache-sized
        n = self.A.shape[0]
        Hh, Z = sla.hessenberg(self.A, calc_q=True)
        ZD = Z.T @ self.D
        CZ = self.C @ Z
        if self.has_preview:
            FH = self.preview_vector(omega)
            ZG = Z.T @ self.G
        diagonal = np.arange(n)
        Y = np.empty((omega.size, self.C.shape[0], self.D.shape[1]), dtype=complex)
        for start in range(0, omega.size, block):
            part = slice(start, start + block)
            lhs = np.empty((omega[part].size, n, n), dtype=complex)  # jw I - Hh, one matrix per frequency
            lhs[...] = -Hh
            lhs[:, diagonal, diagonal] += 1j * omega[part, None]
            rhs = np.empty((omega[part].size,) + self.D.shape, dtype=complex)
            rhs[...] = ZD
            if self.has_preview:
                rhs -= ZG @ FH[part]
            Y[part] = CZ @ np.linalg.solve(lhs, rhs)
            if self.has_preview:
                Y[part] -= self.CuK2 @ FH[part]
        return Y


def closed_loop(
    truth: StateSpace,
    outputs: tuple[str, ...] = CRITERIA,
    design: Design | None = None,
    preview_time: float | None = None,
) -> ClosedLoop:
    """Wire ``design`` (``None`` for the passive car) to its truth model."""
    Cx, Cu, _ = truth.output_matrices(outputs)
    if design is None:
        return ClosedLoop(truth.A, truth.D, Cx, tuple(outputs))
    if truth.states != design.model.states:
        raise ValueError("truth and design models have different states")
    K1 = design.K1
    A = truth.A - truth.B @ K1
    C = Cx - Cu @ K1
    tp = design.preview_time if preview_time is None else check_preview_time(preview_time)
    if not design.system.la or tp == 0.0:
        return ClosedLoop(A, truth.D, C, tuple(outputs))
    # Map the true channels (xi_f, xi_r) to the previewed design disturbances.
    M = np.array([[1.0 if d == c else 0.0 for c in truth.disturbances] for d in design.model.disturbances])
    H = design.P @ design.model.D @ M
    return ClosedLoop(
        A, truth.D, C, tuple(outputs),
        Ac_design=design.Ac, G=truth.B @ design.K2, H=H, CuK2=Cu @ design.K2,
        preview_time=tp, kernel=design.readings.preview_kernel,
    )


def channel_weights(mode: str, tau: float, omega: np.ndarray) -> np.ndarray | None:
    """``G(jw)`` with ``xi_r = G xi_f``, or ``None`` for independent channels."""
    if mode == "independent":
        return None
    if mode == "pade":
        return pade_response(tau, omega, 2)
    if mode == "pade1":  # eq 62 as printed; only to measure that misprint (A5, A9)
        return pade_response(tau, omega, 1)
    if mode == "exact":
        return exact_delay_response(tau, omega)
    raise ValueError(f"road mode {mode!r} is not one of {ROAD_MODES}")


def psd_from_response(Y: np.ndarray, S_Q: float, mode: str, tau: float, omega: np.ndarray) -> np.ndarray:
    """One-sided output PSDs ``S[f, output]`` (unit^2 per rad/s) from the channel responses."""
    G = channel_weights(mode, tau, omega)
    if G is None:
        return S_Q * np.sum(np.abs(Y) ** 2, axis=2)
    return S_Q * np.abs(Y[:, :, 0] + G[:, None] * Y[:, :, 1]) ** 2


def rms_from_psd(omega: np.ndarray, S: np.ndarray) -> np.ndarray:
    """``sqrt(integral S dw)`` over the grid (Simpson's rule in ``w``), per output."""
    return np.sqrt(simpson(S, x=omega, axis=0))


@dataclass(frozen=True)
class Spectra:
    """PSDs (reporting units^2 per rad/s) and RMS (reporting units) of named outputs."""

    omega: np.ndarray
    outputs: tuple[str, ...]
    psd: np.ndarray  # (F, O)
    rms: dict

    def frequency_hz(self) -> np.ndarray:
        return self.omega / (2.0 * np.pi)


def spectra(
    vehicle: Vehicle,
    road: Road,
    speed: float,
    omega: np.ndarray,
    mode: str,
    design: Design | None = None,
    outputs: tuple[str, ...] = CRITERIA,
    preview_time: float | None = None,
    method: str = "auto",
    readings: Readings | None = None,
    convergence_tol: float | None = 1e-3,
) -> Spectra:
    """Output PSDs and RMS of the passive car (``design=None``) or a design on a road mode.

    ``readings`` applies to the passive car (a design carries its own).

    Guards (each raises :class:`SpectrumError` naming the system, speed,
    preview time and road): the closed loop on the truth model must be
    stable; the PSDs and RMS must be finite; and, on grids of at least 16
    points, each mean square must have converged on the grid: Simpson's rule
    on every other point differs from the full grid by ``15 E`` where ``E``
    estimates the full grid's error (Richardson, fourth order), and ``E`` must
    not exceed ``convergence_tol`` times the mean square (``None`` skips this
    check).
    """
    speed = check_speed(speed)
    loop = closed_loop(truth_model(vehicle, road, speed, design, readings), outputs, design, preview_time)
    omega = np.asarray(omega, dtype=float)
    tp = loop.preview_time if loop.has_preview else 0.0
    where = f"{design.system.id if design is not None else 'passive'} at {speed:g} m/s, t_p = {tp:g} s, {mode} road"
    worst = float(loop._eigensystem("A")[0].real.max())
    if not worst < 0:
        raise SpectrumError(f"{where}: the closed loop is not stable (largest real part of its eigenvalues {worst:.3g} 1/s)")
    try:
        Y = loop.response(omega, method)
    except SpectrumError as exc:
        raise SpectrumError(f"{where}: {exc}") from None
    scale = np.array([output_scale(o) for o in outputs])
    S = psd_from_response(Y, white_noise_psd(road, speed), mode, vehicle.delay(speed), omega) * scale**2
    rms = rms_from_psd(omega, S)
    if not (np.all(np.isfinite(rms)) and np.all(np.isfinite(S))):
        raise SpectrumError(f"{where}: non-finite PSD or RMS")
    if convergence_tol is not None and omega.size >= 16:
        full = rms**2
        half = simpson(S[::2], x=omega[::2], axis=0)
        error = np.abs(half - full) / 15.0
        bad = np.nonzero(error > convergence_tol * np.abs(full))[0]
        if bad.size:
            i = int(bad[np.argmax(error[bad] / np.maximum(np.abs(full[bad]), 1e-300))])
            f_lo, f_hi = omega[0] / (2.0 * np.pi), omega[-1] / (2.0 * np.pi)
            raise SpectrumError(
                f"{where}: the PSD of {outputs[i]} has not converged on the grid of {omega.size} points over "
                f"{f_lo:.4g}-{f_hi:.4g} Hz (estimated relative error of the mean square {error[i] / max(abs(full[i]), 1e-300):.2g} "
                f"> {convergence_tol:g}); use more frequency points (n_freq)"
            )
    return Spectra(omega, tuple(outputs), S, dict(zip(outputs, rms.tolist())))


def lyapunov_variance(A: np.ndarray, Bw: np.ndarray, C: np.ndarray, intensity: float) -> np.ndarray:
    """Stationary variances ``diag(C X C')`` with ``A X + X A' + W Bw Bw' = 0``."""
    X = sla.solve_continuous_lyapunov(A, -intensity * Bw @ Bw.T)
    return np.einsum("oi,ij,oj->o", C, X, C)


def lyapunov_rms(
    vehicle: Vehicle,
    road: Road,
    speed: float,
    mode: str,
    design: Design | None = None,
    outputs: tuple[str, ...] = CRITERIA,
    readings: Readings | None = None,
) -> dict:
    """Exact full-band RMS (reporting units) from a Lyapunov equation.

    Available for the finite-dimensional road modes ``independent`` and
    ``pade`` and without look-ahead preview; the band-limited PSD integral must
    approach it as the band widens.
    """
    if mode not in ("independent", "pade"):
        raise ValueError("the Lyapunov route needs a finite-dimensional road (independent or pade)")
    if design is not None and design.system.la and design.preview_time > 0:
        raise ValueError("the Lyapunov route does not include the finite preview window")
    loop = closed_loop(truth_model(vehicle, road, speed, design, readings), outputs, design, 0.0)
    A, D, C = loop.A, loop.D, loop.C
    W = white_noise_intensity(road, speed)
    if mode == "independent":
        var = lyapunov_variance(A, D, C, W)
    else:
        Ap, Bp, Cp, Dp = pade_state_space(vehicle.delay(speed))
        n = A.shape[0]
        # xi_r = Cp eta + Dp xi_f drives the rear channel; eta is driven by xi_f.
        A_big = np.block([[A, np.outer(D[:, 1], Cp)], [np.zeros((2, n)), Ap]])
        B_big = np.concatenate([D[:, 0] + Dp * D[:, 1], Bp])[:, None]
        C_big = np.hstack([C, np.zeros((C.shape[0], 2))])
        var = lyapunov_variance(A_big, B_big, C_big, W)
    scale = np.array([output_scale(o) for o in outputs])
    return dict(zip(outputs, (np.sqrt(var) * scale).tolist()))

