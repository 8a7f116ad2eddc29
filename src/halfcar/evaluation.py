"""Evaluation of designs on roads: RMS tables, speed and preview-time sweeps.

Two evaluation modes (DESIGN.md "Evaluation roads"):

* ``paper``: each design on its own design model, as eqs 84-88 do: without
  wheelbase preview the front and rear white noises are independent; with it
  the rear is the Padé-delayed front. The passive reference uses the
  Padé-correlated road.
* ``exact``: every design, and the passive car, on one road whose rear input
  is the front input delayed exactly by ``L / v``.
"""

from __future__ import annotations

from typing import Iterable

import numpy as np
import pandas as pd

from .params import Road, Vehicle, Weights, check_speed
from .readings import Readings
from .frequency import CRITERIA, Spectra, spectra
from .synthesis import Design, design
from .systems import System, get

EVALUATION_MODES = ("paper", "exact")


def road_mode(system: System, evaluation: str) -> str:
    """The road a system is evaluated on in an evaluation mode."""
    if evaluation == "exact":
        return "exact"
    if evaluation == "paper":
        return "pade" if (system.cr or not system.controlled) else "independent"
    raise ValueError(f"evaluation mode {evaluation!r} is not one of {EVALUATION_MODES}")


def evaluate(
    system: System | str,
    vehicle: Vehicle,
    road: Road,
    weights: dict[str, Weights],
    speed: float,
    omega: np.ndarray,
    evaluation: str,
    preview_time: float = 0.0,
    readings: Readings = Readings(),
    outputs: tuple[str, ...] = CRITERIA,
    the_design: Design | None = None,
) -> Spectra:
    """PSDs and RMS of one system at ``speed`` (m/s) in an evaluation mode."""
    sys = get(system) if isinstance(system, str) else system
    if sys.controlled and the_design is None:
        the_design = design(sys, vehicle, road, weights, speed, preview_time, readings)
    mode = road_mode(sys, evaluation)
    if not sys.controlled:
        return spectra(vehicle, road, speed, omega, mode, None, outputs, readings=readings)
    return spectra(vehicle, road, speed, omega, mode, the_design, outputs, preview_time if sys.la else None)


def improvement_pct(rms: dict, reference: dict) -> dict:
    """Percentage reduction of each RMS relative to ``reference`` (positive is better)."""
    return {k: 100.0 * (1.0 - rms[k] / reference[k]) for k in rms}


def psd_frame(s: Spectra, **labels) -> pd.DataFrame:
    """A spectra result as a table: the ``labels`` columns, f_hz, then one column per output."""
    df = pd.DataFrame(s.psd, columns=list(s.outputs))
    df.insert(0, "f_hz", s.frequency_hz())
    for k, v in reversed(list(labels.items())):
        df.insert(0, k, v)
    return df


def nominal_results(
    system_ids: Iterable[str],
    vehicle: Vehicle,
    road: Road,
    weights: dict[str, Weights] | None,
    speed: float,
    preview_time: float,
    omega: np.ndarray,
    readings: Readings = Readings(),
    designs: dict[str, Design] | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """``rms_v20.csv`` (DESIGN.md columns) and the long PSD table, both evaluation modes.

    ``designs`` supplies ready designs by system id (the pipeline loads them
    from the synthesis stage); missing ones are synthesised from ``weights``.
    """
    designs = dict(designs or {})
    for sid in system_ids:
        if get(sid).controlled and sid not in designs:
            designs[sid] = design(sid, vehicle, road, weights, speed, preview_time, readings)
    rows, frames = [], []
    for evaluation in EVALUATION_MODES:
        passive = evaluate("passive", vehicle, road, weights, speed, omega, evaluation, readings=readings)
        for sid in system_ids:
            sys = get(sid)
            s = passive if not sys.controlled else evaluate(sys, vehicle, road, weights, speed, omega, evaluation, preview_time,
                                                            readings, the_design=designs[sid])
            impr = improvement_pct(s.rms, passive.rms)
            rows.append({
                "system": sid,
                "mode": evaluation,
                "preview_s": preview_time if sys.la else 0.0,
                **{k: s.rms[k] for k in CRITERIA},
                **{f"{k}_impr_pct": impr[k] for k in CRITERIA},
            })
            frames.append(psd_frame(s, system=sid, mode=evaluation))
    return pd.DataFrame(rows), pd.concat(frames, ignore_index=True)


def rms_table(system_ids, vehicle, road, weights, speed, preview_time, omega, readings: Readings = Readings()) -> pd.DataFrame:
    """``rms_v20.csv`` alone (see :func:`nominal_results`)."""
    return nominal_results(system_ids, vehicle, road, weights, speed, preview_time, omega, readings)[0]


def speed_sweep(
    system_id: str,
    vehicle: Vehicle,
    road: Road,
    weights: dict[str, Weights],
    speeds: Iterable[float],
    omega: np.ndarray,
    preview_time: float = 0.0,
    readings: Readings = Readings(),
) -> pd.DataFrame:
    """RMS of one system at each speed, both evaluation modes (one design per speed)."""
    sys = get(system_id)
    rows = []
    for speed in speeds:
        speed = check_speed(speed, "speeds")
        the_design = design(sys, vehicle, road, weights, speed, preview_time, readings) if sys.controlled else None
        for evaluation in EVALUATION_MODES:
            rms = evaluate(sys, vehicle, road, weights, speed, omega, evaluation, preview_time, readings, the_design=the_design).rms
            rows.append({"system": system_id, "speed": speed, "mode": evaluation, **rms})
    return pd.DataFrame(rows)


def preview_sweep(
    system_id: str,
    vehicle: Vehicle,
    road: Road,
    weights: dict[str, Weights],
    speed: float,
    preview_times: Iterable[float],
    omega: np.ndarray,
    readings: Readings = Readings(),
) -> pd.DataFrame:
    """RMS of a look-ahead system against preview time; the gains do not depend on t_p."""
    sys = get(system_id)
    if not sys.la:
        raise ValueError(f"{system_id} has no look-ahead preview to sweep")
    base = design(sys, vehicle, road, weights, speed, 0.0, readings)
    rows = []
    for tp in preview_times:
        for evaluation in EVALUATION_MODES:
            mode = road_mode(sys, evaluation)
            rms = spectra(vehicle, road, speed, omega, mode, base, CRITERIA, float(tp)).rms
            rows.append({"system": system_id, "preview_s": float(tp), "mode": evaluation, **rms})
    return pd.DataFrame(rows)
