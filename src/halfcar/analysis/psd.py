"""Output PSDs and RMS on a road (paper section 3.3, eqs 85-89).

The two channels of a :class:`halfcar.analysis.engine.ClosedLoop` response, the front
and rear white noises, are combined by the road: independent (each with the
one-sided PSD ``S_Q = 2 alpha v sigma^2 / pi`` of eq 89), or the rear one a
delayed copy of the front, ``xi_r = G(jw) xi_f``, with ``G`` the exact delay or
a Padé approximant (:func:`halfcar.model.road.channel_weights`). RMS values integrate
the one-sided PSD over the grid in rad/s (Simpson's rule), reported in the
units of :mod:`halfcar.model.criteria` (HPA in g). A frequency-weighted metric (``WK``:
ISO 2631-1's Wk on ``a_d``) is its model signal's response times the weighting.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..control.augment import truth_model
from ..model.case import OperatingPoint
from ..model.criteria import CRITERIA, METRICS, model_signal, scale, weighting
from .engine import ClosedLoop, SpectrumError, closed_loop
from ..model.iso2631 import WEIGHTINGS
from ..model.params import check_preview_time
from ..model.road import RoadMode, channel_weights
from ..control.synthesis import Design


def psd_from_response(Y: np.ndarray, S_Q: float, G: np.ndarray | None) -> np.ndarray:
    """One-sided PSDs ``S[f, output]`` (unit^2 per rad/s) from the channel responses ``Y[f, output, channel]``.

    ``G`` is the rear/front channel weight of the road, ``None`` for independent channels.
    """
    if G is None:
        return S_Q * np.sum(np.abs(Y) ** 2, axis=2)
    return S_Q * np.abs(Y[:, :, 0] + G[:, None] * Y[:, :, 1]) ** 2


def cross_spectra(Y: np.ndarray, S_Q: float, G: np.ndarray | None) -> np.ndarray:
    """One-sided cross-spectral matrices ``S[f, a, b]`` of the outputs (complex; the diagonal is the PSD)."""
    if G is None:
        return S_Q * np.einsum("fac,fbc->fab", Y, Y.conj())
    Z = Y[:, :, 0] + G[:, None] * Y[:, :, 1]
    return S_Q * Z[:, :, None] * Z[:, None, :].conj()


def simpson_weights(x: np.ndarray) -> np.ndarray:
    """Weights ``w`` with ``w @ y`` = composite Simpson's rule on the (non-uniform) nodes ``x``.

    The rule of ``scipy.integrate.simpson`` (pairs of intervals; with an odd
    number of intervals, Cartwright's correction for the last one), written
    out as weights: importing ``scipy.integrate`` costs every job a third of a
    second, and a grid's weights serve all its integrals (a test checks the two
    agree to rounding).
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    if n < 3:
        raise ValueError("Simpson's rule needs at least 3 nodes")
    w = np.zeros(n)
    last = n - 1 if n % 2 == 1 else n - 2  # nodes covered by whole pairs of intervals
    h = np.diff(x)
    h0, h1 = h[0:last - 1:2], h[1:last:2]
    hsum = h0 + h1
    w[0:last - 1:2] += hsum / 6.0 * (2.0 - h1 / h0)
    w[1:last:2] += hsum / 6.0 * hsum * hsum / (h0 * h1)
    w[2:last + 1:2] += hsum / 6.0 * (2.0 - h0 / h1)
    if n % 2 == 0:
        a, b = h[-2], h[-1]
        w[-1] += (2 * b * b + 3 * a * b) / (6 * (a + b))
        w[-2] += (b * b + 3 * a * b) / (6 * a)
        w[-3] -= b**3 / (6 * a * (a + b))
    return w


def mean_square(omega: np.ndarray, S: np.ndarray) -> np.ndarray:
    """``integral S dw`` over the grid (Simpson's rule in ``w``), along the first axis."""
    return simpson_weights(omega) @ S


def rms_from_psd(omega: np.ndarray, S: np.ndarray) -> np.ndarray:
    """``sqrt(integral S dw)`` over the grid, per output."""
    return np.sqrt(mean_square(omega, S))


def convergence_error(omega: np.ndarray, S: np.ndarray) -> np.ndarray:
    """Estimated relative error of each mean square on the grid (Richardson: Simpson on every other point
    differs from the full grid by about ``15 E`` for a fourth-order rule)."""
    full = mean_square(omega, S)
    half = mean_square(omega[::2], S[::2])
    return np.abs(half - full) / 15.0 / np.maximum(np.abs(full), 1e-300)


@dataclass(frozen=True)
class Spectra:
    """PSDs and RMS of named outputs on one road, made by :func:`spectra`.

    Attributes
    ----------
    omega : numpy.ndarray
        (F,) angular frequencies, rad/s (the case's grid, log-spaced over the band).
    outputs : tuple of str
        (O,) names of the outputs, e.g. ``("FTD", "RTD", "FSD", "RSD", "HPA", "WK")``
        (:data:`halfcar.model.criteria.METRICS`).
    psd : numpy.ndarray
        (F, O) one-sided PSDs in reporting units squared per rad/s: ``psd[:, k]`` is that of ``outputs[k]`` at
        ``omega`` (m^2/(rad/s) for deflections, g^2/(rad/s) for HPA, (m/s^2)^2/(rad/s) for WK).
    rms : dict of str to float
        The RMS of each output in reporting units (m, g, m/s^2): the square root of its PSD integrated over
        ``omega`` (Simpson).
    road : RoadMode
        The road (independent, exact, or Padé of an order).
    """

    omega: np.ndarray
    outputs: tuple[str, ...]
    psd: np.ndarray  # (F, O)
    rms: dict
    road: RoadMode

    def frequency_hz(self) -> np.ndarray:
        return self.omega / (2.0 * np.pi)


def system_loop(point: OperatingPoint, design: Design | None = None, preview_time: float = 0.0,
                outputs: tuple[str, ...] = CRITERIA) -> ClosedLoop:
    """The closed loop of ``design`` (``None``: the passive car) at ``point`` with look-ahead ``preview_time`` (s).

    The truth model and the road weights both follow the point's case; a design made under other readings or
    at another speed is refused rather than wired to a model it was not made for."""
    preview_time = check_preview_time(preview_time)
    if design is None:
        return closed_loop(truth_model(None, point), outputs)
    if design.readings != point.case.readings:
        raise ValueError(f"{design.system.id}: designed under readings {design.readings}, evaluated under {point.case.readings}")
    if design.speed != point.speed:
        raise ValueError(f"{design.system.id}: designed at {design.speed:g} m/s, evaluated at {point.speed:g} m/s")
    return closed_loop(truth_model(design.system, point), outputs, design, point.preview_windows(design.system, preview_time))


def weighted_response(Y: np.ndarray, signals: tuple[str, ...], outputs: tuple[str, ...], omega: np.ndarray) -> np.ndarray:
    """The responses of the reported ``outputs`` from those of the model ``signals`` (:func:`model_signals`):
    a frequency-weighted output is its signal's response times its weighting at ``omega`` (no new states)."""
    columns = []
    for name in outputs:
        y = Y[:, signals.index(model_signal(name)), :]
        kind = weighting(name)
        columns.append(y if kind is None else y * WEIGHTINGS[kind](omega)[:, None])
    return np.stack(columns, axis=1)


def model_signals(outputs: tuple[str, ...]) -> tuple[str, ...]:
    """The model signals the closed loop must output for ``outputs`` (``WK`` needs ``a_d``), once each."""
    return tuple(dict.fromkeys(model_signal(o) for o in outputs))


def road_spectra(loop: ClosedLoop, Y: np.ndarray, point: OperatingPoint, road: RoadMode, where: str,
                 convergence_tol: float | None = 1e-3, names: tuple[str, ...] | None = None) -> Spectra:
    """PSDs and RMS of a computed response ``Y`` on ``road``, with the finiteness and convergence guards.

    ``names``: the outputs the columns of ``Y`` are (default: the loop's)."""
    omega = point.case.omega
    names = loop.outputs if names is None else tuple(names)
    G = channel_weights(road, point.delay, omega)
    factors = np.array([scale(o) for o in names])
    S = psd_from_response(Y, point.white_noise_psd, G) * factors**2
    rms = rms_from_psd(omega, S)
    if not (np.all(np.isfinite(rms)) and np.all(np.isfinite(S))):
        raise SpectrumError(f"{where}, {road} road: non-finite PSD or RMS")
    if convergence_tol is not None and omega.size >= 16:
        error = convergence_error(omega, S)
        if np.any(error > convergence_tol):
            i = int(np.argmax(error))
            f_lo, f_hi = omega[0] / (2.0 * np.pi), omega[-1] / (2.0 * np.pi)
            raise SpectrumError(
                f"{where}, {road} road: the PSD of {names[i]} has not converged on the grid of {omega.size} points over "
                f"{f_lo:.4g}-{f_hi:.4g} Hz (estimated relative error of the mean square {error[i]:.2g} > {convergence_tol:g}); "
                "use more frequency points (n_freq)")
    return Spectra(omega, names, S, dict(zip(names, rms.tolist())), road)


def loop_response(loop: ClosedLoop, omega: np.ndarray, where: str, method: str = "auto") -> np.ndarray:
    """``loop.response`` with the stability guard, errors naming ``where``."""
    worst = float(loop.eigensystem("A")[0].real.max())
    if not worst < 0:
        raise SpectrumError(f"{where}: the closed loop is not stable (largest real part of its eigenvalues {worst:.3g} 1/s)")
    try:
        return loop.response(omega, method)
    except SpectrumError as exc:
        raise SpectrumError(f"{where}: {exc}") from None


def describe(design: Design | None, speed: float, preview_time: float) -> str:
    return f"{design.system.id if design is not None else 'passive'} at {speed:g} m/s, t_p = {preview_time:g} s"


def spectra(point: OperatingPoint, roads: RoadMode | tuple[RoadMode, ...], design: Design | None = None,
            preview_time: float = 0.0, outputs: tuple[str, ...] = METRICS, method: str = "auto",
            convergence_tol: float | None = 1e-3) -> Spectra | dict[RoadMode, Spectra]:
    """Output PSDs and RMS of the passive car or of a design, on one road or several.

    Parameters
    ----------
    point : OperatingPoint
        The case at a speed.
    roads : RoadMode or tuple of RoadMode
        The road (``halfcar.EXACT``, ``halfcar.INDEPENDENT``, :func:`halfcar.pade_road`), or several: the response
        is computed once.
    design : Design, optional
        The controller (:func:`halfcar.design`); ``None`` is the passive car.
    preview_time : float, optional
        The look-ahead window t_p of a look-ahead system, s; ignored otherwise.
    outputs : tuple of str, optional
        The reported metrics (:data:`halfcar.model.criteria.METRICS`, the default) or any model signals.
    method : str, optional
        How the frequency response is computed (``"auto"``, ``"eig"`` or ``"solve"``).
    convergence_tol : float or None, optional
        The largest relative change of a mean square allowed between the grid and a coarser one; ``None`` skips
        the check.

    Returns
    -------
    Spectra or dict of RoadMode to Spectra
        One :class:`Spectra` for one road; ``{road: Spectra}`` for several.

    Raises
    ------
    SpectrumError
        An unstable closed loop, PSDs or RMS that are not finite, or a mean square that has not converged on the
        grid; the message names the system, the speed, the preview time and the road.
    """
    outputs = tuple(outputs)
    signals = model_signals(outputs)
    loop = system_loop(point, design, preview_time, signals)
    where = describe(design, point.speed, preview_time if loop.has_preview else 0.0)
    Y = loop_response(loop, point.case.omega, where, method)
    if signals != outputs:
        Y = weighted_response(Y, signals, outputs, point.case.omega)
    many = not isinstance(roads, RoadMode)
    out = {road: road_spectra(loop, Y, point, road, where, convergence_tol, outputs)
           for road in ((roads,) if not many else roads)}
    return out if many else out[roads]


def psd_frame(s: Spectra, **labels) -> pd.DataFrame:
    """A spectra result as a table: the ``labels`` columns, f_hz, then one column per output."""
    df = pd.DataFrame(s.psd, columns=list(s.outputs))
    df.insert(0, "f_hz", s.frequency_hz())
    for k, v in reversed(list(labels.items())):
        df.insert(0, k, v)
    return df
