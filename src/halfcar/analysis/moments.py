"""Second moments from the exact covariance: full-band RMS, the LQ cost, and what the actuators cost.

Everything here is computed in the time domain (:mod:`halfcar.analysis.covariance`),
full band, in SI units unless a name says otherwise.

Actuators (beyond the paper; signals and sign convention in :mod:`halfcar.model.models`):
``act_force`` (N) pushes the actuator's ends apart, ``act_rate`` (m/s) is its
extension rate, so the delivered power is ``P = F v`` (W). For jointly
Gaussian zero-mean signals (a linear system driven by Gaussian noise)
``E[P] = E[F v]`` and, by Isserlis' theorem, ``E[P^2] = E[F^2] E[v^2] + 2 E[F v]^2``;
the mean of ``|P|`` (the power an actuator that cannot regenerate draws) is
``(2/pi) s_F s_v (sqrt(1 - rho^2) + rho asin rho)`` with ``rho`` the correlation.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np
import pandas as pd

from ..model.case import OperatingPoint, frequency_grid
from .covariance import output_covariance
from ..model.criteria import CRITERIA, scale
from .psd import cross_spectra, loop_response, simpson_weights, system_loop
from ..model.road import EXACT, RoadMode, channel_weights
from ..control.synthesis import Design, weighted_signals

ACTUATORS = (("front", "1"), ("rear", "2"))
# The cross-spectra route integrates the full band on this grid (Hz, points): wide enough to meet the covariance.
SPECTRAL_BAND_HZ = (1e-4, 1e4)
SPECTRAL_POINTS = 30000
ACTUATOR_SIGNALS = tuple(f"act_{kind}{i}" for _, i in ACTUATORS for kind in ("force", "stroke", "rate"))


def covariance(point: OperatingPoint, road: RoadMode, design: Design | None, preview_time: float,
               outputs: tuple[str, ...]) -> np.ndarray:
    """Full-band covariance (SI) of the named outputs of a system at ``point`` on ``road``."""
    loop = system_loop(point, design, preview_time, outputs)
    return output_covariance(loop, road, point.delay, point.intensity)


def covariance_rms(point: OperatingPoint, road: RoadMode, design: Design | None = None, preview_time: float = 0.0,
                   outputs: tuple[str, ...] = CRITERIA) -> dict:
    """Exact full-band RMS (reporting units) of ``outputs``."""
    cov = covariance(point, road, design, preview_time, outputs)
    return {o: float(np.sqrt(cov[i, i]) * scale(o)) for i, o in enumerate(outputs)}


def lq_cost(point: OperatingPoint, road: RoadMode, design: Design, preview_time: float = 0.0) -> float:
    """The performance index of eq 74, ``E[sum rho_i s_i^2 + rho_R u'u]``, of a design on ``road`` (full band)."""
    terms = weighted_signals(design.weights, design.readings) + [(u, design.weights.rhoR) for u in design.model.inputs]
    names = tuple(dict.fromkeys(name for name, _ in terms))
    cov = covariance(point, road, design, preview_time, names)
    index = {n: i for i, n in enumerate(names)}
    return float(sum(rho * cov[index[n], index[n]] for n, rho in terms))


def power_moments(var_f: float, var_v: float, cov_fv: float) -> dict:
    """Mean, RMS and mean absolute value of ``P = F v`` for zero-mean jointly Gaussian ``F``, ``v`` (W)."""
    sf, sv = np.sqrt(var_f), np.sqrt(var_v)
    rho = float(np.clip(cov_fv / (sf * sv), -1.0, 1.0)) if sf * sv > 0 else 0.0
    return {"power_mean_W": float(cov_fv),
            "power_rms_W": float(np.sqrt(var_f * var_v + 2.0 * cov_fv**2)),
            "power_abs_mean_W": float(2.0 / np.pi * sf * sv * (np.sqrt(1.0 - rho**2) + rho * np.arcsin(rho)))}


def actuator_rows(cov: np.ndarray, names: tuple[str, ...]) -> list[dict]:
    """Per actuator: RMS force, stroke and stroke rate, and the power moments, from the covariance of ``names``."""
    index = {n: i for i, n in enumerate(names)}
    rows = []
    for where, i in ACTUATORS:
        f, s, v = (index[f"act_{k}{i}"] for k in ("force", "stroke", "rate"))
        rows.append({"actuator": where, "force_rms_N": float(np.sqrt(cov[f, f])), "stroke_rms_m": float(np.sqrt(cov[s, s])),
                     "stroke_rate_rms_m_s": float(np.sqrt(cov[v, v])), **power_moments(cov[f, f], cov[v, v], cov[f, v])})
    return rows


def actuator_cost(point: OperatingPoint, design: Design, preview_time: float = 0.0, road: RoadMode = EXACT) -> list[dict]:
    """What the actuators of a design cost at ``point`` on ``road`` (default: the exact-delay road), from the covariance."""
    cov = covariance(point, road, design, preview_time, ACTUATOR_SIGNALS)
    return actuator_rows(cov, ACTUATOR_SIGNALS)


def spectral_actuator_cost(point: OperatingPoint, design: Design, preview_time: float = 0.0, road: RoadMode = EXACT) -> list[dict]:
    """The same moments from the frequency engine's cross-spectra, integrated over the point's grid (a wide one)."""
    omega = point.case.omega
    loop = system_loop(point, design, preview_time, ACTUATOR_SIGNALS)
    Y = loop_response(loop, omega, design.system.id)
    S = cross_spectra(Y, point.white_noise_psd, channel_weights(road, point.delay, omega)).real
    cov = np.tensordot(simpson_weights(omega), S, axes=1)  # the rule every RMS of the package integrates with
    return actuator_rows(cov, ACTUATOR_SIGNALS)


def actuator_cost_table(point: OperatingPoint, designs: Mapping[str, Design], preview_time: float) -> pd.DataFrame:
    """What each design's actuators cost on the exact-delay road at ``point``, the look-ahead systems previewing
    ``preview_time`` (s): :func:`actuator_cost` per actuator. (The cross-spectra route, :func:`spectral_actuator_cost`
    on the wide grid :func:`wide_point`, checks it in the tests: a second of the build for a number no table shows.)"""
    rows = []
    for sid, d in designs.items():
        rows += [{"system": sid, **cov} for cov in actuator_cost(point, d, d.system.look_ahead_time(preview_time))]
    return pd.DataFrame(rows)


def wide_point(point: OperatingPoint) -> OperatingPoint:
    """``point`` on the wide grid the cross-spectra route integrates over (:data:`SPECTRAL_BAND_HZ`)."""
    return point.case.replace(omega=frequency_grid(SPECTRAL_BAND_HZ, SPECTRAL_POINTS)).at(point.speed)
