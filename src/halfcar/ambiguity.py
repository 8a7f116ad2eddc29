"""Evidence for the readings of the paper's ambiguities.

* :func:`rho_r_search` scores candidate slow-active ``rho_R`` values (DESIGN.md
  known issue 1) against the results the paper states for the slow-active
  car; the targets live in ``data/paper/reference.yaml``.
* :func:`hpa_readings` computes the passive HPA under every reading tried for
  the Table 5 gap.
* :func:`sensitivity` measures how far the headline numbers move when one
  reading is replaced by its alternative.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Callable, Iterable

import numpy as np
import pandas as pd

from .evaluation import EVALUATION_MODES, evaluate, improvement_pct
from .params import Road, Vehicle, Weights
from .readings import Readings
from .frequency import CRITERIA
from .synthesis import design

SEARCH_SPEEDS = (6.0, 7.0, 7.5, 8.0, 9.0, 10.0, 12.0, 14.0, 16.0, 17.0, 18.0, 20.0, 24.0)
LIMIT_GAIN_PCT = 2.0  # the wheelbase-preview gain is "no longer significant" below this
SCORE_SCALES = {"rsd_peak_7_10_pct": 10.0, "limit_speed_m_s": 5.0, "cr_rsd_gain_7p5_pct": 10.0,
                "cr_ride_loss_7p5_pct": 10.0, "cr_handling_change_7p5_pct": 10.0}
RANKING_COMPARISONS = (("HPA", "fa"), ("FTD", "sa"), ("RTD", "sa"), ("FSD", "sa"), ("RSD", "sa"))


def limit_speed(speeds: np.ndarray, gain_pct: np.ndarray, threshold: float = LIMIT_GAIN_PCT) -> float:
    """First speed above the best one at which the gain drops below ``threshold`` (interpolated)."""
    speeds, gain_pct = np.asarray(speeds, float), np.asarray(gain_pct, float)
    k = int(np.argmax(gain_pct))
    for i in range(k, speeds.size - 1):
        if gain_pct[i] >= threshold > gain_pct[i + 1]:
            frac = (gain_pct[i] - threshold) / (gain_pct[i] - gain_pct[i + 1])
            return float(speeds[i] + frac * (speeds[i + 1] - speeds[i]))
    return float(speeds[-1]) if gain_pct[-1] >= threshold else float(speeds[k])


def wheelbase_preview_metrics(vehicle: Vehicle, road: Road, weights: dict[str, Weights], omega: np.ndarray,
                              readings: Readings = Readings(), speeds: Iterable[float] = SEARCH_SPEEDS,
                              reference: Callable[[str, float, str], dict] | None = None) -> dict:
    """The slow-active wheelbase-preview results of Fig 6 and conclusion 1, per evaluation mode.

    One design per system and speed serves both modes. ``reference(system, speed, mode)``
    may supply RMS of systems that do not depend on the slow-active weights (the passive car).
    """
    reference = reference or _reference_rms(vehicle, road, weights, omega, readings)
    speeds = np.array(list(speeds), float)
    rows = {m: [] for m in EVALUATION_MODES}
    for v in speeds:
        designs = {sid: design(sid, vehicle, road, weights, v, 0.0, readings) for sid in ("sa_ic", "sa_ic_cr")}
        for m in EVALUATION_MODES:
            passive = reference("passive", float(v), m)
            ic, cr = (evaluate(sid, vehicle, road, weights, v, omega, m, readings=readings, the_design=designs[sid]).rms
                      for sid in ("sa_ic", "sa_ic_cr"))
            rows[m].append({"passive": passive, "ic": ic, "cr": cr})
    return {m: wheelbase_metrics(speeds, [r["passive"] for r in mode_rows], [r["ic"] for r in mode_rows],
                                 [r["cr"] for r in mode_rows]) for m, mode_rows in rows.items()}


def wheelbase_metrics(speeds, passive: list[dict], ic: list[dict], cr: list[dict]) -> dict:
    """Fig 6 and conclusion 1 quantities from RMS at each speed of passive, SA+IC and SA+IC+Cr.

    ``rsd_peak_7_10_pct``: best RSD improvement of SA+IC+Cr over passive in 7-10 m/s;
    ``rsd_peak_speed_m_s``: the speed of its best improvement over all speeds;
    ``limit_speed_m_s``: see :func:`limit_speed` (gain of SA+IC+Cr over SA+IC);
    ``cr_*_7p5``: the gain, ride (HPA) loss and largest tyre-deflection change at 7.5 m/s.
    """
    speeds = np.asarray(speeds, float)
    cr_impr = np.array([improvement_pct(c, p)["RSD"] for c, p in zip(cr, passive)])
    gain = np.array([improvement_pct(c, i)["RSD"] for c, i in zip(cr, ic)])
    band = (speeds >= 7.0) & (speeds <= 10.0)
    i75 = int(np.argmin(np.abs(speeds - 7.5)))
    at = improvement_pct(cr[i75], ic[i75])
    return {
        "rsd_peak_7_10_pct": float(cr_impr[band].max()),
        "rsd_peak_speed_m_s": float(speeds[int(np.argmax(cr_impr))]),
        "limit_speed_m_s": limit_speed(speeds, gain),
        "cr_rsd_gain_7p5_pct": float(gain[i75]),
        "cr_ride_loss_7p5_pct": float(-at["HPA"]),
        "cr_handling_change_7p5_pct": float(max(abs(at["FTD"]), abs(at["RTD"]))),
    }


def _reference_rms(vehicle, road, weights, omega, readings) -> Callable[[str, float, str], dict]:
    """Memoised RMS of a system that the slow-active rho_R cannot change."""
    @lru_cache(maxsize=None)
    def rms(system: str, speed: float, evaluation: str) -> dict:
        return evaluate(system, vehicle, road, weights, speed, omega, evaluation, readings=readings).rms
    return rms


def ranking_violations(vehicle: Vehicle, road: Road, weights: dict[str, Weights], speed: float, omega: np.ndarray,
                       evaluation: str, readings: Readings = Readings(),
                       reference: Callable[[str, float, str], dict] | None = None) -> tuple[int, dict]:
    """How many of Fig 5's five family comparisons fail, and the improvements compared."""
    reference = reference or _reference_rms(vehicle, road, weights, omega, readings)
    passive = reference("passive", speed, evaluation)
    impr = {"sa": improvement_pct(evaluate("sa_ic", vehicle, road, weights, speed, omega, evaluation, readings=readings).rms, passive),
            "fa": improvement_pct(reference("fa_ic", speed, evaluation), passive)}
    other = {"sa": "fa", "fa": "sa"}
    fails = sum(1 for crit, winner in RANKING_COMPARISONS if impr[winner][crit] < impr[other[winner]][crit])
    return fails, impr


def rho_r_search(vehicle: Vehicle, road: Road, weights: dict[str, Weights], candidates: Iterable[float], omega: np.ndarray,
                 targets: dict, speed: float, readings: Readings = Readings()) -> pd.DataFrame:
    """Score each candidate slow-active ``rho_R`` in both evaluation modes.

    ``score`` sums each metric's distance to the paper's value in units of
    :data:`SCORE_SCALES` plus one per failed Fig 5 comparison; lower is better.
    ``total_score`` adds both modes, so the choice does not hinge on one mode.
    """
    rows = []
    reference = _reference_rms(vehicle, road, weights, omega, readings)
    for rho in candidates:
        w = dict(weights)
        w["slow_active"] = weights["slow_active"].replace(rhoR=float(rho))
        per_mode = wheelbase_preview_metrics(vehicle, road, w, omega, readings, reference=reference)
        for evaluation in EVALUATION_MODES:
            metrics = per_mode[evaluation]
            fails, impr = ranking_violations(vehicle, road, w, speed, omega, evaluation, readings, reference)
            score = sum(abs(metrics[k] - targets[k]["value"]) / SCORE_SCALES[k] for k in SCORE_SCALES) + fails
            rows.append({"rhoR": float(rho), "mode": evaluation, **{k: metrics[k] for k in SCORE_SCALES}, "ranking_fails": fails,
                         **{f"sa_{c}_impr_pct": impr["sa"][c] for c in CRITERIA}, "score": score})
    df = pd.DataFrame(rows)
    df["total_score"] = df.groupby("rhoR")["score"].transform("sum")
    return df


def best_rho_r(search: pd.DataFrame) -> float:
    """The candidate with the lowest total score (ties: the smaller rho_R)."""
    totals = search.groupby("rhoR")["total_score"].first().sort_index()
    return float(totals.idxmin())


def hpa_readings(vehicle: Vehicle, road: Road, speed: float, omega: np.ndarray, paper_value: float) -> pd.DataFrame:
    """Passive HPA (g) under every reading tried for the Table 5 gap."""
    from .augment import truth_model
    from .frequency import closed_loop, output_scale, psd_from_response, rms_from_psd, white_noise_psd

    rows = []
    roads = {"exact": "exact delay", "pade": "second-order Padé", "pade1": "first-order Padé (eq 62 as printed)",
             "independent": "independent front/rear"}
    S_Q = white_noise_psd(road, speed)
    for side in ("rear", "front", "eq56_literal"):
        truth = truth_model(vehicle, road, speed, readings=Readings(driver_side=side))
        for signal, filtered in (("HPA", "ISO filter of eq 58"), ("a_d", "unfiltered a_d")):
            Y = closed_loop(truth, (signal,)).response(omega)
            for mode, label in roads.items():
                S = psd_from_response(Y, S_Q, mode, vehicle.delay(speed), omega)
                value = float(rms_from_psd(omega, S)[0] * output_scale("HPA"))
                rows.append({"driver_side": side, "signal": filtered, "road": label, "hpa_g": value,
                             "err_pct": 100.0 * (value / paper_value - 1.0)})
    return pd.DataFrame(rows)


def sensitivity(vehicle: Vehicle, road: Road, weights: dict[str, Weights], speed: float, preview_time: float,
                omega: np.ndarray, systems: Iterable[str], alternative: dict, readings: Readings = Readings(),
                alt_weights: dict[str, Weights] | None = None) -> pd.DataFrame:
    """RMS of ``systems`` (exact-delay road) under the chosen readings and under ``alternative``.

    ``alternative`` maps reading fields to their alternative values; ``alt_weights``
    replaces the weights instead (for the Table 6 readings).
    """
    alt_readings = readings.replace(**alternative) if alternative else readings
    alt_weights = alt_weights or weights
    rows = []
    for sid in systems:
        base = evaluate(sid, vehicle, road, weights, speed, omega, "exact", preview_time, readings).rms
        alt = evaluate(sid, vehicle, road, alt_weights, speed, omega, "exact", preview_time, alt_readings).rms
        rows.append({"system": sid, **{f"{c}_chosen": base[c] for c in CRITERIA}, **{f"{c}_alt": alt[c] for c in CRITERIA},
                     **{f"{c}_change_pct": 100.0 * (alt[c] / base[c] - 1.0) for c in CRITERIA}})
    return pd.DataFrame(rows)
