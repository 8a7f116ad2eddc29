"""The frequency engine: closed-loop responses to the road white noises, with preview in closed form.

A :class:`ClosedLoop` is a design (or the passive car) wired to its truth model
(:mod:`halfcar.control.augment`): ``x' = A x - G r + D xi``, outputs ``y = C x - C_r r``,
with the two road white noises ``xi = (xi_f, xi_r)`` as channels. The preview
vector of eq 83 is, per previewed channel ``c`` with window ``T_c``,

    r(jw) = F_c(w) H_c xi_c(jw),   F_c(w) = (A_k + jw I)^-1 (exp((A_k + jw I) T_c) - I),

``A_k = A_c'`` of the design (eq 83; the ``e^{A_c s}`` printed in eqs 85 and 88
is ambiguity A4) and ``H_c = P D_c``. Look-ahead previews the front channel
over ``t_p``; the exact-delay wheelbase preview previews the rear one over
``t_p + tau`` (the windows come from :meth:`halfcar.model.systems.System.preview_windows`).

Two routes give the same numbers: one eigendecomposition of ``A`` and of
``A_k`` (fast, vectorised over frequency) and, when an eigenbasis is
ill-conditioned, batched linear solves on a Hessenberg form with
``exp(A_k T_c)`` computed once (``exp((A_k + jwI) T) = e^{jwT} exp(A_k T)``
because ``jwI`` commutes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ..model.linear import StateSpace
from ..model.params import ComputationError
from ..control.synthesis import Design

EIGENBASIS_COND_LIMIT = 1e8
BLOCK = 512  # frequencies per block: keeps every temporary cache-sized


class SpectrumError(ComputationError):
    """A response could not be computed reliably (non-finite, unstable, or not converged on the grid)."""


def _reciprocal(re: np.ndarray, re2: np.ndarray, im: np.ndarray) -> np.ndarray:
    """``1 / (re + j im)`` in real arithmetic, ``re2 = re**2`` precomputed (broadcast over frequencies)."""
    d = im * im
    d += re2
    out = np.empty(d.shape, dtype=complex)
    np.divide(re, d, out=out.real)
    np.divide(im, d, out=out.imag)
    np.negative(out.imag, out=out.imag)
    return out


@dataclass(frozen=True, eq=False)
class ClosedLoop:
    """A closed loop on its truth model; see the module docstring for the symbols.

    With n states, O outputs, two road channels (front, rear white noise, m/s) and k = n preview states
    of the design (``None`` for the passive car, which has no preview):
    A (n, n), 1/s: the closed-loop state matrix; D (n, 2): the road channels' input;
    C (O, n): outputs in SI units (m, m/s^2) of the states; outputs: (O,) names.
    K (k, k): the preview kernel ``A_k``; G (n, k): ``B K2``, how the preview vector r enters;
    H (k, 2): ``P D_c`` of each previewed channel; Cr (O, k): the outputs' direct part from r.
    windows: (2,) preview window of each channel, s (zero where the channel is not previewed).
    :meth:`response` gives the (F, O, 2) responses to the two channels on a grid of F frequencies (rad/s).
    """

    A: np.ndarray
    D: np.ndarray
    C: np.ndarray
    outputs: tuple[str, ...]
    K: np.ndarray | None = None
    G: np.ndarray | None = None
    H: np.ndarray | None = None
    Cr: np.ndarray | None = None
    windows: np.ndarray | None = None

    @property
    def has_preview(self) -> bool:
        return self.windows is not None and bool(np.any(self.windows > 0))

    def previewed(self) -> list[int]:
        return [c for c in range(self.D.shape[1]) if self.has_preview and self.windows[c] > 0]

    def with_windows(self, windows) -> "ClosedLoop":
        """The same loop with other preview windows (the gains do not depend on them)."""
        out = ClosedLoop(self.A, self.D, self.C, self.outputs, self.K, self.G, self.H, self.Cr,
                         None if windows is None else np.asarray(windows, dtype=float))
        out.__dict__["_eigen_cache"] = self.__dict__.get("_eigen_cache", {})  # same matrices, same eigensystems
        return out

    def response(self, omega: np.ndarray, method: str = "auto") -> np.ndarray:
        """Complex response ``Y[f, output, channel]`` per unit white noise.

        ``method``: ``"eig"`` (eigendecomposition), ``"solve"`` (batched
        Hessenberg solves) or ``"auto"`` (eig unless an eigenbasis has a
        condition number above :data:`EIGENBASIS_COND_LIMIT`).
        """
        omega = np.asarray(omega, dtype=float)
        if method == "auto":
            method = "eig" if self._eigen_ok() else "solve"
        if method not in ("eig", "solve"):
            raise ValueError(f"method {method!r} is not 'eig', 'solve' or 'auto'")
        Y = self._response_eig(omega) if method == "eig" else self._response_solve(omega)
        if not np.all(np.isfinite(Y)):
            raise SpectrumError("non-finite frequency response")
        return Y

    def eigensystem(self, which: str) -> tuple[np.ndarray, np.ndarray]:
        """Eigenvalues and eigenvectors of ``A`` (``"A"``) or of the kernel ``A_k`` (``"K"``), computed once.

        Kept in the instance ``__dict__`` (not a field), shared by copies with other windows.
        """
        cache = self.__dict__.setdefault("_eigen_cache", {})
        if which not in cache:
            cache[which] = np.linalg.eig(self.A if which == "A" else self.K)
        return cache[which]

    def _eigen_ok(self) -> bool:
        if np.linalg.cond(self.eigensystem("A")[1]) > EIGENBASIS_COND_LIMIT:
            return False
        return not self.has_preview or np.linalg.cond(self.eigensystem("K")[1]) <= EIGENBASIS_COND_LIMIT

    def _response_eig(self, omega: np.ndarray) -> np.ndarray:
        # Modal coordinates of A (and of the kernel for the preview). Frequencies sit on the last,
        # contiguous axis, taken in blocks; each contraction is one matrix product and no
        # transcendental function runs on the (states x frequencies) grid.
        lam, V = self.eigensystem("A")
        Vinv = np.linalg.inv(V)
        Ct = self.C @ V
        n_out, n_ch = self.C.shape[0], self.D.shape[1]
        # Y_direct[o, c] = sum_n Ct[o, n] (Vinv D)[n, c] / (jw - lam_n): one product with the resolvent
        M = (Ct[:, None, :] * (Vinv @ self.D).T[None, :, :]).reshape(n_out * n_ch, -1)
        lam_re2 = lam.real[:, None] ** 2
        lam_re = -lam.real[:, None]
        lam_im = lam.imag[:, None]
        chans = self.previewed()
        if chans:
            mu, W = self.eigensystem("K")
            Winv = np.linalg.inv(W)
            T = self.windows[chans][:, None, None]  # (channel, 1, 1)
            # g = expm1(s T) / s for s = mu + jw, the eigenvalues of A_k + jw I, from
            # expm1(x + iy) = expm1(x) + 2i e^x sin(y/2) e^{iy/2} (no cancellation for small s)
            # with e^{iy/2} = e^{i Im(mu) T / 2} e^{i w T / 2}.
            rot = np.exp(0.5j * T * mu.imag[None, :, None])
            x = T * mu.real[None, :, None]
            two_j_ex = 2j * np.exp(x)
            ex_m1 = np.expm1(x)
            mu_re = mu.real[:, None]
            mu_re2 = mu_re**2
            mu_im = mu.imag[:, None]
            Ht = (Winv @ self.H[:, chans]).T[:, :, None]  # (channel, k, 1)
            Gt = Vinv @ self.G @ W
            CrW = self.Cr @ W
        Y = np.empty((omega.size, n_out, n_ch), dtype=complex)
        for start in range(0, omega.size, BLOCK):
            part = slice(start, start + BLOCK)
            w = omega[None, part]
            resolvent = _reciprocal(lam_re, lam_re2, w - lam_im)  # 1 / (jw - lam), shape (n, F)
            Yp = (M @ resolvent).reshape(n_out, n_ch, -1)  # (output, channel, F)
            if chans:
                half = rot * np.exp(0.5j * T * w[None])
                g = two_j_ex * half.imag
                g *= half
                g += ex_m1
                g *= _reciprocal(mu_re, mu_re2, mu_im + w)[None]  # divided by s = mu + jw: (channel, k, F)
                gH = Ht * g  # F(w) H in the kernel eigenbasis: (channel, k, F)
                P = Gt @ gH  # (channel, n, F)
                P *= resolvent[None]  # modal states driven by the preview
                Q = Ct @ P
                Q += CrW @ gH  # (channel, output, F)
                Yp[:, chans] -= Q.transpose(1, 0, 2)
            Y[part] = Yp.transpose(2, 0, 1)  # (F, output, channel)
        return Y

    def preview_vector(self, omega: np.ndarray) -> np.ndarray:
        """``F_c(w) H_c`` for every channel by batched solves: shape (F, kernel states, channels)."""
        K = self.K
        n = K.shape[0]
        Hh, Z = sla.hessenberg(K, calc_q=True)
        jw = 1j * np.asarray(omega, dtype=float)
        out = np.zeros((jw.size, n, self.D.shape[1]), dtype=complex)
        diagonal = np.arange(n)
        for c in self.previewed():
            T = self.windows[c]
            rhs0 = Z.T @ self.H[:, c]
            ERhs0 = sla.expm(Hh * T) @ rhs0
            for start in range(0, jw.size, BLOCK):
                part = slice(start, start + BLOCK)
                lhs = np.empty((jw[part].size, n, n), dtype=complex)  # Hh + jw I, one matrix per frequency
                lhs[...] = Hh
                lhs[:, diagonal, diagonal] += jw[part, None]
                rhs = np.exp(jw[part] * T)[:, None] * ERhs0[None] - rhs0[None]
                out[part, :, c] = (Z @ np.linalg.solve(lhs, rhs[..., None]))[..., 0]
        return out

    def _response_solve(self, omega: np.ndarray) -> np.ndarray:
        n = self.A.shape[0]
        Hh, Z = sla.hessenberg(self.A, calc_q=True)
        ZD = Z.T @ self.D
        CZ = self.C @ Z
        preview = self.has_preview
        if preview:
            FH = self.preview_vector(omega)
            ZG = Z.T @ self.G
        diagonal = np.arange(n)
        Y = np.empty((omega.size, self.C.shape[0], self.D.shape[1]), dtype=complex)
        for start in range(0, omega.size, BLOCK):
            part = slice(start, start + BLOCK)
            lhs = np.empty((omega[part].size, n, n), dtype=complex)  # jw I - Hh, one matrix per frequency
            lhs[...] = -Hh
            lhs[:, diagonal, diagonal] += 1j * omega[part, None]
            rhs = np.empty((omega[part].size,) + self.D.shape, dtype=complex)
            rhs[...] = ZD
            if preview:
                rhs -= ZG @ FH[part]
            Y[part] = CZ @ np.linalg.solve(lhs, rhs)
            if preview:
                Y[part] -= self.Cr @ FH[part]
        return Y


def closed_loop(truth: StateSpace, outputs: tuple[str, ...], design: Design | None = None,
                windows: dict[str, float] | None = None) -> ClosedLoop:
    """Wire ``design`` (``None`` for the passive car) to its truth model.

    ``windows`` maps design disturbances to preview windows (s), as
    :meth:`halfcar.model.systems.System.preview_windows` gives them; the truth
    channel of the same name is previewed over that window.
    """
    Cx, Cu, _ = truth.output_matrices(outputs)
    if design is None:
        return ClosedLoop(truth.A, truth.D, Cx, tuple(outputs))
    if truth.states != design.model.states:
        raise ValueError("truth and design models have different states")
    A = truth.A - truth.B @ design.K1
    C = Cx - Cu @ design.K1
    K = design.Ac.T if design.readings.preview_kernel == "closed_loop_transpose" else design.Ac
    H = np.zeros((design.model.n, len(truth.disturbances)))
    T = np.zeros(len(truth.disturbances))
    for name, window in (windows or {}).items():
        if window <= 0:
            continue
        if name not in design.model.disturbances:
            raise ValueError(f"{design.system.id}: preview of {name}, which its design model does not have")
        c = truth.disturbances.index(name)
        H[:, c] = design.P @ design.model.D[:, design.model.disturbances.index(name)]
        T[c] = float(window)
    return ClosedLoop(A, truth.D, C, tuple(outputs), K, truth.B @ design.K2, H, Cu @ design.K2, T)
