"""How far results move under another reading: sensitivity runs and the Table 5 HPA gap (ambiguities A2-A9)."""

from __future__ import annotations

from typing import Iterable, Mapping

import numpy as np
import pandas as pd

from ..control.augment import HPA_FILTER
from ..model.case import Case
from ..model.criteria import CRITERIA, GRAVITY
from ..analysis.evaluation import evaluate
from ..analysis.psd import loop_response, psd_from_response, rms_from_psd, spectra, system_loop
from ..model.road import EXACT, INDEPENDENT, RoadMode, channel_weights, pade_road
from ..model.readings import reading_text
from ..model.systems import System

HPA_ROADS = {EXACT: "exact delay", pade_road(2): "second-order Padé", pade_road(1): "first-order Padé (eq 62 as printed)",
             INDEPENDENT: "independent front/rear"}
SIDES = ("rear", "front", "eq56_literal")


def sensitivity(case: Case, alternative: Case, systems: Iterable[System], speed: float, preview_time: float) -> pd.DataFrame:
    """RMS of ``systems`` on the exact-delay road under ``case`` and under ``alternative`` (another reading or weights)."""
    rows = []
    for s in systems:
        base = evaluate(s, case.at(speed), preview_time, ("exact",))["exact"].rms
        alt = evaluate(s, alternative.at(speed), preview_time, ("exact",))["exact"].rms
        rows.append({"system": s.id, **{f"{c}_chosen": base[c] for c in CRITERIA}, **{f"{c}_alt": alt[c] for c in CRITERIA},
                     **{f"{c}_change_pct": 100.0 * (alt[c] / base[c] - 1.0) for c in CRITERIA}})
    return pd.DataFrame(rows)


def filter_response(omega: np.ndarray, f: Mapping[str, float] = HPA_FILTER) -> np.ndarray:
    """The eq 58 shaping filter ``(h2 s + h1) / (s^2 - a22 s - a21)`` at ``s = j omega``."""
    s = 1j * omega
    return (f["h2"] * s + f["h1"]) / (s * s - f["a22"] * s - f["a21"])


def passive_hpa(case: Case, speed: float, road: RoadMode = EXACT, filt: Mapping[str, float] | None = HPA_FILTER,
                tau: float | None = None, linear_grid: np.ndarray | None = None) -> float:
    """Passive HPA RMS (g) from the driver acceleration through a shaping filter (``None``: unfiltered), on ``road``.

    ``tau`` overrides the wheelbase delay of the road; ``linear_grid`` (rad/s)
    integrates with the trapezoid rule on that grid instead of Simpson's on the case's.
    """
    point = case.at(speed)
    omega = case.omega if linear_grid is None else linear_grid
    loop = system_loop(point, None, 0.0, ("a_d",))
    Y = loop_response(loop, omega, "passive")
    if filt is not None:
        Y = Y * filter_response(omega, filt)[:, None, None]
    G = channel_weights(road, point.delay if tau is None else tau, omega)
    S = psd_from_response(Y, point.white_noise_psd, G)[:, 0]
    ms = np.trapezoid(S, omega) if linear_grid is not None else rms_from_psd(omega, S[:, None])[0] ** 2
    return float(np.sqrt(ms) / GRAVITY)


def hpa_readings(case: Case, speed: float, paper_value: float, paper_pitch_wn: float) -> pd.DataFrame:
    """Passive HPA (g) under every reading tried for the Table 5 gap (the readings in the report's markup, $...$ mathematics) (``paper_value``, g), with the largest error
    of the other criteria; ``paper_pitch_wn`` (rad/s, Table 4) sets the pitch inertia tried."""
    rows = []
    base_others = spectra(case.at(speed), EXACT).rms

    def add(reading: str, value: str, hpa: float, others: dict | None = None):
        other_err = max(abs(others[c] / base_others[c] - 1.0) for c in CRITERIA if c != "HPA") if others else 0.0
        rows.append({"reading": reading, "value": value, "hpa_g": hpa, "err_pct": 100.0 * (hpa / paper_value - 1.0),
                     "other_criteria_change_pct": 100.0 * other_err})

    for side in SIDES:
        c = case.replace(readings=case.readings.replace(driver_side=side))
        for road, label in HPA_ROADS.items():
            add("seat and road", seat_road_text(side, label, True), passive_hpa(c, speed, road))
            add("seat and road", seat_road_text(side, label, False), passive_hpa(c, speed, road, None))
    I = matching_pitch_inertia(case, paper_pitch_wn)
    if np.isfinite(I):  # another car may have no such inertia in range: the row is left out (the register says so)
        inertia = case.replace(vehicle=case.vehicle.replace(I=I))
        add("pitch inertia", f"$I$ = {I:.0f} kg m$^2$ (gives Table 4's pitch mode, {paper_pitch_wn:g} rad/s; Table 1 gives "
            f"{case.vehicle.I:g})", passive_hpa(inertia, speed), spectra(inertia.at(speed), EXACT).rms)
    add("wheelbase in the delay", "$L$ = 2.0 m in $\\tau = L/v$", passive_hpa(case, speed, tau=2.0 / speed))
    for step in (0.1, 0.25, 0.5):
        grid = 2.0 * np.pi * np.arange(case.band_hz[0], case.band_hz[1] + step / 2, step)
        add("integration grid", f"linear grid, {step:g} Hz steps, trapezoid", passive_hpa(case, speed, linear_grid=grid))
    swapped = dict(HPA_FILTER, h1=HPA_FILTER["h2"], h2=HPA_FILTER["h1"])
    add("eq 58 filter", "$h_q$ entries swapped (50, 500)", passive_hpa(case, speed, filt=swapped))
    k = 2.0 * np.pi
    hz = {"a21": k * k * HPA_FILTER["a21"], "a22": k * HPA_FILTER["a22"], "h1": k * k * HPA_FILTER["h1"], "h2": k * HPA_FILTER["h2"]}
    add("eq 58 filter", "filter coefficients read in Hz ($s = 2\\pi j f$ read as $j f$)", passive_hpa(case, speed, filt=hz))
    d = matching_seat_distance(case, speed, paper_value)
    if np.isfinite(d):  # on another road or car no seat distance in range may match: the row is left out
        add(FITTED_READING, f"$d$ = {d:.3f} m behind the CG (matches Table 5; Table 1 gives {case.vehicle.d:g} m)",
            passive_hpa(case.replace(vehicle=case.vehicle.replace(d=d)), speed))
    return pd.DataFrame(rows)


FITTED_READING = "seat distance"  # the row of hpa_readings that is fitted to Table 5, not a reading of the text


def coherent_readings(hpa: pd.DataFrame) -> pd.DataFrame:
    """The rows of :func:`hpa_readings` that are readings of the paper, not the seat distance fitted to match it:
    what "the readings tried" counts, wherever the report says it."""
    return hpa[hpa.reading != FITTED_READING]


def seat_road_text(side: str, road: str, filtered: bool) -> str:
    """The words of one seat-and-road reading of the HPA gap (the register looks rows up by them)."""
    return f"{reading_text('driver_side', side)}, {road}, {'eq 58 filter' if filtered else 'unfiltered $a_d$'}"


def matching_pitch_inertia(case: Case, paper_wn: float) -> float:
    """The pitch inertia (kg m^2) at which the passive body-pitch mode has natural frequency ``paper_wn`` (rad/s),
    searched from half to twice the car's (NaN if none in range)."""
    from scipy.optimize import brentq

    from ..model.modal import modes
    from ..model.models import passive

    def err(I):
        car = case.vehicle.replace(I=I)
        return next(m.wn_rad_s for m in modes(passive(car), car) if m.name == "body_pitch") - paper_wn

    low, high = 0.5 * case.vehicle.I, 2.0 * case.vehicle.I
    if err(low) * err(high) > 0:
        return float("nan")
    return float(brentq(err, low, high, xtol=1e-3))


def matching_seat_distance(case: Case, speed: float, paper_value: float, low: float = 0.0, high: float = 2.0) -> float:
    """The seat distance behind the CG (m) at which the passive HPA equals ``paper_value`` (NaN if none in range)."""
    from scipy.optimize import brentq

    def err(d):
        return passive_hpa(case.replace(vehicle=case.vehicle.replace(d=max(d, 1e-9))), speed) - paper_value

    if err(low) * err(high) > 0:
        return float("nan")
    return float(brentq(err, low, high, xtol=1e-6))
