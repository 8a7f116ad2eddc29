"""Trade-off fronts (beyond the paper): slow-active against fully active over their weights, not at one point.

The paper compares each system at one set of weights (Table 6). A fair comparison compares what each system
*can* do: every design on a log grid of its LQR weights (slow-active ``rho1, rho2, rho3, rhoR``; fully
active ``rho2, rho3, rhoR`` with ``rho1 = 0``; ``rho4`` at Table 6's value), and the passive car over a grid
of spring and damper rates, all evaluated on one road (the exact wheelbase delay) at one speed.

* :func:`evaluate_member` evaluates one design: the reported metrics (:data:`halfcar.model.criteria.METRICS`,
  band RMS) and the mean absolute power of both actuators together (:func:`halfcar.analysis.moments.actuator_cost`,
  the exact full-band covariance; 0 for the passive car).
* :func:`on_front` marks the designs no other design of the same system dominates on ``HPA, RTD, RSD``
  (at least as good on all, better on one).
* :func:`front_2d` is a two-dimensional front (ride against one criterion, the third bounded), and
  :func:`compare` two systems' fronts along their common range: at each value of the criterion on the axis the
  best ride of each (a step function), their relative difference (%) over the whole range, its extremes and the
  share of the range (in log of the axis) where a condition holds.

Lower is better for every criterion here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from ..model.case import Case
from ..model.criteria import METRICS
from ..model.params import ComputationError, InputError
from ..model.population import PASSIVE_SCALES, WEIGHT_KEYS
from ..model.road import EXACT, RoadMode
from ..model.systems import System, get

FRONT_CRITERIA = ("HPA", "RTD", "RSD")  # what on_front compares: ride, road holding, packaging at the rear
POWER = "power_abs_mean_W"
# Beyond the family's shared weights: a member may weight each tyre and each suspension apart (the signal of
# halfcar.control.synthesis.weighted_signals each key replaces).
APART = {"rho2_front": "FTD", "rho2_rear": "RTD", "rho3_front": "FSD", "rho3_rear": "RSD"}


def member_case(member: Mapping[str, Any], case: Case) -> Case:
    """The case one member is evaluated in: ``case`` with the member's weights, or with its scaled passive car."""
    sys = get(member["system"])
    if not sys.controlled:
        changes = {k: getattr(case.vehicle, k) * float(member[scale]) for scale, keys in PASSIVE_SCALES.items() for k in keys}
        return case.replace(vehicle=case.vehicle.replace(**changes))
    return case.with_own_weights(sys.id, **{k: float(member[k]) for k in WEIGHT_KEYS})


def evaluate_member(member: Mapping[str, Any], case: Case, speed: float, preview_time: float, road: RoadMode = EXACT) -> dict:
    """The reported metrics (band RMS on ``road``, :data:`halfcar.model.criteria.METRICS`) of one member and the mean
    absolute power of both actuators together (W; full band, from the exact covariance); look-ahead systems
    preview over ``preview_time`` (s). Synthesis or spectrum failures raise (the caller records them)."""
    from .moments import actuator_cost
    from .psd import spectra
    from ..control.synthesis import design

    sys = get(member["system"])
    point = member_case(member, case).at(speed)
    if not sys.controlled:
        return {**spectra(point, road).rms, POWER: 0.0}
    apart = {signal: float(member[key]) for key, signal in APART.items() if key in member and np.isfinite(float(member[key]))}
    d = design(sys, point, apart or None)
    tp = sys.look_ahead_time(preview_time)
    rms = spectra(point, road, d, tp).rms
    power = sum(r[POWER] for r in actuator_cost(point, d, tp, road))
    return {**{m: rms[m] for m in METRICS}, POWER: float(power)}


FINEST = 8  # the last grid a design whose spectrum has not converged is tried on: this many times the pipeline's points


def evaluate_on_grids(member: Mapping[str, Any], case: Case, fine: Case, speed: float, preview_time: float) -> dict:
    """One member: its metrics on the study's grid (``case``), or, when its spectrum has not converged there, on the
    pipeline's (``fine``) and then on one :data:`FINEST` times finer (a lightly damped wheel hop: a fully active design
    with little weight on the deflections); a failure is a row with ``status: failed`` and its reason."""
    from ..model.case import frequency_grid
    from .engine import SpectrumError

    finest = fine.replace(omega=frequency_grid(fine.band_hz, FINEST * fine.omega.size))
    for grid in (case, fine, finest):
        try:
            return {"status": "ok", "reason": "", "n_freq": grid.omega.size, **evaluate_member(member, grid, speed, preview_time)}
        except SpectrumError as exc:
            reason = f"SpectrumError: {exc}"
            if "has not converged" not in str(exc):
                break
        except (ComputationError, InputError, np.linalg.LinAlgError) as exc:
            reason = f"{type(exc).__name__}: {exc}"
            break
    return {"status": "failed", "reason": reason, "n_freq": grid.omega.size}


def grid_check(evaluated: pd.DataFrame, points: pd.DataFrame, case: Case, fine: Case, speed: float,
               preview_time: float) -> pd.DataFrame:
    """The study's grid (``case``) against the pipeline's (``fine``) on a few designs at ``speed`` (m/s): each
    system's point design and the two ends of its three-dimensional front in HPA (``system, design, metric,
    rms_fine, rms_coarse, rel_diff, note``). ``evaluated``: the evaluated members (their weights or scales) with
    their ``on_front`` flags."""
    picks = []
    for sid, sub in evaluated.groupby("system", sort=False):
        front = sub[sub.on_front]
        point = points[points.system == sid].iloc[0]
        picks.append((sid, "point design", point))
        if len(front):
            picks += [(sid, "front, least HPA", front.loc[front.HPA.idxmin()]), (sid, "front, most HPA", front.loc[front.HPA.idxmax()])]
    rows = []
    for sid, what, r in picks:
        member = {"system": sid, **({k: float(r.get(k, 1.0)) for k in PASSIVE_SCALES} if sid == "passive"
                                    else {k: float(r[k]) for k in WEIGHT_KEYS})}
        try:
            a, b = evaluate_member(member, fine, speed, preview_time), evaluate_member(member, case, speed, preview_time)
        except Exception as exc:  # noqa: BLE001  - a design that does not converge on the coarse grid is shown as such
            rows.append({"system": sid, "design": what, "metric": "-", "rms_fine": np.nan, "rms_coarse": np.nan, "rel_diff": np.nan,
                         "note": f"{type(exc).__name__}"})
            continue
        for m in METRICS:  # (the power comes from the covariance, on no grid)
            rows.append({"system": sid, "design": what, "metric": m, "rms_fine": a[m], "rms_coarse": b[m],
                         "rel_diff": (b[m] / a[m] - 1.0) if a[m] else 0.0, "note": ""})
    return pd.DataFrame(rows)


def dominated(values: np.ndarray) -> np.ndarray:
    """``True`` for each row of ``values`` (designs x criteria, lower is better) that another row dominates:
    at least as good on every criterion and better on one."""
    v = np.asarray(values, dtype=float)
    out = np.zeros(len(v), dtype=bool)
    for start in range(0, len(v), 256):  # blocks of rows against all rows: (256, n, k) booleans at most
        block = v[start:start + 256]
        no_worse = np.all(v[None, :, :] <= block[:, None, :], axis=2)
        better = np.any(v[None, :, :] < block[:, None, :], axis=2)
        out[start:start + 256] = np.any(no_worse & better, axis=1)
    return out


def dominated_2d(values: np.ndarray) -> np.ndarray:
    """:func:`dominated` for two criteria by one sort instead of all pairs (n log n; the fair comparison's 84 fronts
    took half a second pairwise): a row is dominated when a row of smaller first criterion is no worse on the
    second, or a row of the same first criterion is better on it. A row with a NaN neither dominates nor is
    dominated, as in :func:`dominated`."""
    v = np.asarray(values, dtype=float)
    out = np.zeros(len(v), dtype=bool)
    rows = np.flatnonzero(~np.isnan(v).any(axis=1))
    if rows.size == 0:
        return out
    order = np.lexsort((v[rows, 1], v[rows, 0]))
    first, second = v[rows[order], 0], v[rows[order], 1]
    starts = np.r_[True, first[1:] != first[:-1]]  # the first row of each run of equal first criterion: its least second
    run = np.cumsum(starts) - 1
    least_in_run = second[starts]
    least_before = np.r_[np.inf, np.minimum.accumulate(least_in_run)[:-1]]
    out[rows[order]] = (least_before[run] <= second) | (least_in_run[run] < second)
    return out


def on_front(table: pd.DataFrame, criteria: Sequence[str] = FRONT_CRITERIA, by: str = "system") -> pd.Series:
    """Whether each row of ``table`` is on its group's front: no row of the same ``by`` dominates it on ``criteria``."""
    flags = pd.Series(False, index=table.index)
    for _, sub in table.groupby(by, sort=False):
        flags.loc[sub.index] = ~dominated(sub[list(criteria)].to_numpy())
    return flags


def front_2d(table: pd.DataFrame, ride: str, axis: str, bound: tuple[str, float] | None = None) -> pd.DataFrame:
    """The two-dimensional front of one system's designs: those (within ``bound``: ``(criterion, value)``, the
    third criterion at most ``value``) that no other dominates on ``(axis, ride)``, sorted by ``axis`` (rising;
    the ride falls along it). Empty when no design meets the bound."""
    rows = table if bound is None else table[table[bound[0]] <= bound[1]]
    if rows.empty:
        return rows
    rows = rows[~dominated_2d(rows[[axis, ride]].to_numpy())]
    return rows.sort_values([axis, ride]).drop_duplicates([axis, ride])


# The fronts the fair comparison draws: (axis, bound), each bound at most the passive car's value.
STAIRCASE_PANELS = (("RTD", "RSD"), ("RSD", "RTD"))
STAIRCASE_COLUMNS = ["system", "axis", "bound", "bound_value", "axis_value", "HPA"]


def staircases(pareto: pd.DataFrame, points: pd.DataFrame, ride: str = "HPA") -> pd.DataFrame:
    """Every system's two-dimensional fronts of the fair comparison (:data:`STAIRCASE_COLUMNS`).

    Parameters
    ----------
    pareto : pandas.DataFrame
        The weights study's designs: a ``system`` column and the criteria (m; HPA in g).
    points : pandas.DataFrame
        The point designs, by ``system``; the passive car's row bounds each panel (none without it).
    ride : str
        The criterion minimised, HPA (g).

    Returns
    -------
    pandas.DataFrame
        For each panel of :data:`STAIRCASE_PANELS` and each system (in table order), the designs of its front
        (:func:`front_2d`) with ``bound`` at most ``bound_value`` (m): ``axis_value`` (m) rising, ``ride`` falling.
    """
    at = points.set_index("system")
    out = []
    for axis, bound in STAIRCASE_PANELS:
        limit = float(at.loc["passive", bound]) if "passive" in at.index else np.inf
        for sid in dict.fromkeys(pareto.system):
            f = front_2d(pareto[pareto.system == sid], ride, axis, (bound, limit))
            out.append(pd.DataFrame({"system": sid, "axis": axis, "bound": bound, "bound_value": limit,
                                     "axis_value": f[axis].to_numpy(), ride: f[ride].to_numpy()}))
    return pd.concat(out, ignore_index=True).reindex(columns=STAIRCASE_COLUMNS[:-1] + [ride])


def best_ride(front: pd.DataFrame, ride: str, axis: str, at: np.ndarray) -> np.ndarray:
    """The front's best ride among designs whose ``axis`` is at most each of ``at`` (NaN below the front's start):
    a step function, falling at each design of the front."""
    x = front[axis].to_numpy()
    y = front[ride].to_numpy()
    i = np.searchsorted(x, np.asarray(at, dtype=float), side="right") - 1
    return np.where(i >= 0, y[np.clip(i, 0, None)], np.nan)


@dataclass(frozen=True)
class Comparison:
    """Two fronts along their common range of the axis (``lo`` to ``hi``): at every value of the axis the best ride
    of the candidate and of the reference, and the candidate's gain ``100 (1 - candidate / reference)`` (%).

    ``at``: the breakpoints (every design of either front inside the range); ``gain``: the gain on each piece from
    one breakpoint to the next (the fronts are steps: constant there); ``widths``: each piece's length in log of
    the axis. ``lo``: where both fronts have begun; ``hi``: where the later one ends (past it both are flat)."""

    at: np.ndarray
    gain: np.ndarray
    widths: np.ndarray
    lo: float
    hi: float

    @property
    def empty(self) -> bool:
        return self.gain.size == 0

    def extremes(self) -> tuple[float, float]:
        return (float(self.gain.min()), float(self.gain.max())) if not self.empty else (np.nan, np.nan)

    def median(self) -> float:
        """The gain's median over the range, each piece weighted by its length in log of the axis."""
        if self.empty:
            return np.nan
        order = np.argsort(self.gain)
        cum = np.cumsum(self.widths[order])
        return float(self.gain[order][np.searchsorted(cum, 0.5 * cum[-1])])

    def share(self, holds: Callable[[np.ndarray], np.ndarray]) -> float:
        """The share of the range (in log of the axis) on which ``holds(gain)`` is true."""
        if self.empty:
            return np.nan
        total = self.widths.sum()
        ok = np.asarray(holds(self.gain), dtype=bool)
        return float(self.widths[ok].sum() / total) if total > 0 else float(ok.all())


def compare(candidate: pd.DataFrame, reference: pd.DataFrame, ride: str, axis: str) -> Comparison:
    """The candidate's front against the reference's (:class:`Comparison`), both from :func:`front_2d`."""
    if candidate.empty or reference.empty:
        return Comparison(np.array([]), np.array([]), np.array([]), np.nan, np.nan)
    xa, xb = candidate[axis].to_numpy(), reference[axis].to_numpy()
    lo, hi = max(xa[0], xb[0]), max(xa[-1], xb[-1])
    if hi <= lo:  # one front ends before the other begins: compare at the one point where both exist
        hi = lo
    at = np.unique(np.concatenate([[lo, hi], xa[(xa > lo) & (xa < hi)], xb[(xb > lo) & (xb < hi)]]))
    left = at[:-1] if at.size > 1 else at
    widths = np.diff(np.log(at)) if at.size > 1 else np.ones(1)
    gain = 100.0 * (1.0 - best_ride(candidate, ride, axis, left) / best_ride(reference, ride, axis, left))
    return Comparison(at, gain, widths, float(lo), float(hi))


def gain_at(candidate: pd.DataFrame, reference: pd.DataFrame, ride: str, axis: str, x: float) -> float:
    """The candidate's ride gain over the reference (%) at one value ``x`` of the axis (NaN where a front has not begun)."""
    a = best_ride(candidate, ride, axis, np.array([x]))[0]
    b = best_ride(reference, ride, axis, np.array([x]))[0]
    return float(100.0 * (1.0 - a / b))


# --------------------------------------------------------------------------- the fair comparison's questions

# The wording rules' tests a question applies to the gain (%) along the fronts and at the point designs, with the
# threshold (%) the caller reads from data/paper/wording_rules.yaml: better (the tie), significant, comparable.
TESTS: dict[str, Callable[[np.ndarray, float], np.ndarray]] = {
    "better": lambda g, t: np.asarray(g) > t,
    "significant": lambda g, t: np.asarray(g) >= t,
    "comparable": lambda g, t: np.abs(np.asarray(g)) <= t,
}
ANSWER_COLUMNS = ["question", "candidate", "reference", "criterion", "axis", "bound", "bound_value", "test", "threshold_pct",
                  "point_axis", "gain_at_point_pct", "gain_points_pct", "gain_min_pct", "gain_median_pct", "gain_max_pct",
                  "range_lo", "range_hi", "holds_share", "holds_at_weights", "at_most_share"]


def questions(systems: Mapping[str, System], present: Sequence[str]) -> list[dict]:
    """The fair comparison's questions over the systems ``present`` (ids of the systems table), each a pair of fronts:
    ``candidate`` against ``reference`` on ``criterion`` at equal ``axis``, the third criterion (``bound``) at most
    the passive car's, judged by ``test``:

    * ``fa_buys_ride``: fully active against slow-active with the same preview, ride (HPA, WK) at equal road holding;
    * ``preview_buys``: each preview against the same plant without preview, HPA at equal RTD, at equal RSD, and WK;
    * ``comparable``: conclusion 1, the slow-active ride within 'comparable' of the fully active one's;
    * ``rear_station``: wheelbase preview (Padé and exact delay) against none, RSD and RTD at equal HPA ("significantly");
    * ``power``: what the ride costs in power, the paper's own case for slow-active: fully active against slow-active,
      HPA at equal mean absolute actuator power, both at most the slow-active point design's RTD (``bound_at``:
      the reference's point design) and the passive car's RSD.
    """
    rows = [systems[s] for s in present if s in systems and systems[s].controlled]
    by = {(s.plant, s.wheelbase, s.look_ahead): s.id for s in rows}
    plain = {p: by.get((p, "none", False)) for p in ("slow_active", "fully_active")}
    previews = [k for k in dict.fromkeys((s.wheelbase, s.look_ahead) for s in rows) if k != ("none", False)]
    out = []
    for kind in [("none", False), *previews]:
        sa, fa = by.get(("slow_active", *kind)), by.get(("fully_active", *kind))
        if sa and fa:
            for metric in ("HPA", "WK"):
                out.append(dict(question="fa_buys_ride", candidate=fa, reference=sa, criterion=metric, axis="RTD", bound="RSD", test="better"))
            out.append(dict(question="comparable", candidate=sa, reference=fa, criterion="HPA", axis="RTD", bound="RSD", test="comparable"))
            out.append(dict(question="comparable", candidate=sa, reference=fa, criterion="HPA", axis="RSD", bound="RTD", test="comparable"))
            out.append(dict(question="power", candidate=fa, reference=sa, criterion="HPA", axis=POWER, bound="RTD", test="better",
                            bound_at="reference"))
    for plant in ("slow_active", "fully_active"):
        base = plain[plant]
        for kind in previews:
            cand = by.get((plant, *kind))
            if not (base and cand):
                continue
            for metric, axis, bound in (("HPA", "RTD", "RSD"), ("HPA", "RSD", "RTD"), ("WK", "RTD", "RSD")):
                out.append(dict(question="preview_buys", candidate=cand, reference=base, criterion=metric, axis=axis, bound=bound,
                                test="significant"))
            if kind[0] != "none" and not kind[1]:  # wheelbase preview alone
                for metric, bound in (("RSD", "RTD"), ("RTD", "RSD")):
                    out.append(dict(question="rear_station", candidate=cand, reference=base, criterion=metric, axis="HPA", bound=bound,
                                    test="significant"))
    return out


def answer(pareto: pd.DataFrame, points: pd.DataFrame, q: Mapping[str, str], threshold: float) -> dict:
    """One question (:func:`questions`) answered: the candidate's gain over the reference along the common range of the
    fronts (extremes, median, the share of the range where the test holds), at the reference's point design's value
    of the axis, and between the two point designs (Table 6's weights)."""
    pts = points.set_index("system")
    at_reference = q.get("bound_at") == "reference"
    bound_value = float(pts.loc[q["reference"] if at_reference else "passive", q["bound"]])
    rows = pareto
    if at_reference:  # the power front: road holding at most the reference design's, and packaging at most the passive car's
        rows = pareto[pareto.RSD <= float(pts.loc["passive", "RSD"])]
    fronts = {k: front_2d(rows[rows.system == q[k]], q["criterion"], q["axis"], (q["bound"], bound_value))
              for k in ("candidate", "reference")}
    c = compare(fronts["candidate"], fronts["reference"], q["criterion"], q["axis"])
    test = TESTS[q["test"]]
    at = float(pts.loc[q["reference"], q["axis"]])
    points_gain = 100.0 * (1.0 - pts.loc[q["candidate"], q["criterion"]] / pts.loc[q["reference"], q["criterion"]])
    lo, hi = c.extremes()
    return {**{k: v for k, v in q.items() if k != "bound_at"}, "bound_value": bound_value, "threshold_pct": float(threshold),
            "point_axis": at, "gain_at_point_pct": gain_at(fronts["candidate"], fronts["reference"], q["criterion"], q["axis"], at),
            "gain_points_pct": float(points_gain), "gain_min_pct": lo, "gain_median_pct": c.median(), "gain_max_pct": hi,
            "range_lo": c.lo, "range_hi": c.hi, "holds_share": c.share(lambda g: test(g, threshold)),
            "holds_at_weights": bool(test(points_gain, threshold)), "at_most_share": c.share(lambda g: np.asarray(g) >= 0.0)}


def answers(pareto: pd.DataFrame, points: pd.DataFrame, thresholds: Mapping[str, float], systems: Mapping[str, System]) -> pd.DataFrame:
    """Every question of :func:`questions` answered (:data:`ANSWER_COLUMNS`); ``thresholds`` (%) by test name."""
    rows = [answer(pareto, points, q, thresholds[q["test"]]) for q in questions(systems, list(dict.fromkeys(pareto.system)))]
    return pd.DataFrame(rows, columns=ANSWER_COLUMNS)


def on_grid_edge(table: pd.DataFrame, keys: Sequence[str] = WEIGHT_KEYS, by: str = "system") -> pd.Series:
    """Whether each controlled design has a weight at an end of its system's grid (a weight that varies there at
    its least or largest value; a weight of 0 is no edge, nothing lies below it): where a front meets the grid's
    edge, a wider grid would move it."""
    edge = pd.Series(False, index=table.index)
    for _, sub in table.groupby(by, sort=False):
        for k in keys:
            values = sub[k]
            if values.notna().all() and values.nunique() > 1:
                edge.loc[sub.index] |= ((values == values.min()) & (values.min() > 0)) | (values == values.max())
    return edge


# --------------------------------------------------------------------------- how far a finer search moves a front

def front_at(table: pd.DataFrame, ride: str, axis: str, at: float, bounds: Mapping[str, float]) -> tuple[float, pd.Series | None]:
    """The least ``ride`` of the designs of ``table`` whose ``axis`` is at most ``at`` and whose criteria of
    ``bounds`` are at most their bounds: a front's value at one point, with the design that reaches it."""
    rows = table[(table[axis] <= at) & np.logical_and.reduce([table[k] <= v for k, v in bounds.items()] or [True])]
    if rows.empty:
        return np.nan, None
    best = rows.loc[rows[ride].idxmin()]
    return float(best[ride]), best


def neighbours(design: Mapping[str, Any], grids: Mapping[str, Sequence[float]]) -> list[dict]:
    """The designs half a grid step from ``design`` in every swept weight (``grids``: each swept weight's grid
    values, sorted): every combination of its value and the geometric midpoints to the grid values on either
    side (a weight of 0 has the midpoint below the next value, the next value over the step after it)."""
    from itertools import product

    options = {}
    for key, grid in grids.items():
        grid = sorted(float(g) for g in grid)
        v = float(design[key])
        i = int(np.argmin(np.abs(np.asarray(grid) - v)))
        near = [v]
        for j in (i - 1, i + 1):
            if 0 <= j < len(grid):
                a, b = sorted((grid[j], v))
                if a > 0:
                    near.append(float(np.sqrt(a * b)))
                elif len(grid) > 2:  # below the first positive value b: as far below as the grid steps above it
                    near.append(float(b / np.sqrt(grid[2] / grid[1])))
        options[key] = sorted(set(near))
    base = {k: design[k] for k in ("system", *WEIGHT_KEYS)}
    return [{**base, **dict(zip(options, values))} for values in product(*options.values()) if dict(zip(options, values)) != {k: float(design[k]) for k in options}]


def refine_point(design: Mapping[str, Any], swept: Sequence[str], case: Case, speed: float, preview_time: float, ride: str,
                 axis: str, at: float, bounds: Mapping[str, float], box: Mapping[str, tuple[float, float]], apart: bool = False,
                 evaluations: int = 300) -> dict:
    """A front's value at one point found by a search instead of a grid: the least ``ride`` with ``axis`` at most ``at``
    and the criteria of ``bounds`` at most theirs, by Nelder-Mead over the logarithms of the ``swept`` weights within
    ``box`` (each weight's range), from ``design`` (a weight of 0 starts at its box's low end); with ``apart``, the rear
    tyre and suspension are weighted apart from the front ones (:data:`APART`). A design outside the bounds counts as
    its ride times 1 + 100 times its relative excess. Returns the ride, the weights and the metrics found."""
    from scipy.optimize import minimize

    keys = list(swept) + ([k for k in APART] if apart else [])
    shared = {"rho2_front": "rho2", "rho2_rear": "rho2", "rho3_front": "rho3", "rho3_rear": "rho3"}
    lo_hi = [box[shared.get(k, k)] for k in keys]
    start = np.array([np.log10(min(max(float(design[shared.get(k, k)]), lo), hi)) for k, (lo, hi) in zip(keys, lo_hi)])
    limits = [(np.log10(lo), np.log10(hi)) for lo, hi in lo_hi]
    seen: dict[tuple, dict] = {}

    def metrics(x):
        key = tuple(np.round(x, 12))
        if key not in seen:
            member = {**{k: design[k] for k in ("system", *WEIGHT_KEYS)}, **{k: float(10.0 ** v) for k, v in zip(keys, x)}}
            try:
                seen[key] = {**member, **evaluate_member(member, case, speed, preview_time)}
            except (ComputationError, np.linalg.LinAlgError, ValueError):
                seen[key] = {**member, ride: np.inf}
        return seen[key]

    def penalised(x):
        m = metrics(x)
        excess = sum(max(0.0, m.get(k, np.inf) / v - 1.0) for k, v in {axis: at, **bounds}.items()) if np.isfinite(m[ride]) else np.inf
        return m[ride] * (1.0 + 100.0 * excess) if np.isfinite(excess) else 1e9

    simplex = [start] + [np.clip(start + 0.5 * np.eye(len(start))[i], *np.array(limits).T) for i in range(len(start))]
    result = minimize(penalised, start, method="Nelder-Mead", bounds=limits,
                      options={"initial_simplex": np.array(simplex), "maxfev": evaluations, "xatol": 0.01, "fatol": 1e-9})
    feasible = [m for m in seen.values() if np.isfinite(m[ride]) and m[axis] <= at and all(m[k] <= v for k, v in bounds.items())]
    best = min(feasible, key=lambda m: m[ride]) if feasible else metrics(result.x)
    return {**best, "evaluations": len(seen)}


RESOLUTION_COLUMNS = ["pair", "system", "role", "axis", "at", "bound", "bound_value", "grid", "neighbours", "search", "apart",
                      "apart_FTD", "apart_FSD", "apart_weights", "resolution_pct", "evaluations"]


def resolution(pareto: pd.DataFrame, points: pd.DataFrame, systems: Mapping[str, System], case: Case, speed: float,
               preview_time: float, evaluations: int = 0) -> pd.DataFrame:
    """How far a finer search moves each fully active and slow-active front where the fair comparison reads it: the
    least HPA at the slow-active point design's RTD, RSD at most the passive car's (:data:`RESOLUTION_COLUMNS`).

    ``grid``: the front's value on the study's grid; ``neighbours``: with every design half a grid step from the
    deciding one added (:func:`neighbours`), whose relative gain is ``resolution_pct``, the grid's measured
    resolution there; ``search``: a Nelder-Mead search over the same weights (:func:`refine_point`); ``apart``: the
    same search with the rear tyre and suspension weighted apart from the front ones, and that design's FTD and FSD
    (m); each search evaluates at most ``evaluations`` designs (0: no search). Rows per pair of the same preview (``pair``: the slow-active system's id), candidate (fully active) and
    reference (slow-active)."""
    rows = []
    pts = points.set_index("system")
    bound_value = float(pts.loc["passive", "RSD"])
    for q in questions(systems, list(dict.fromkeys(pareto.system))):
        if q["question"] != "fa_buys_ride" or q["criterion"] != "HPA":
            continue
        at = float(pts.loc[q["reference"], "RTD"])
        for role in ("candidate", "reference"):
            sid = q[role]
            table = pareto[pareto.system == sid]
            grid_value, best = front_at(table, "HPA", "RTD", at, {"RSD": bound_value})
            row = {"pair": q["reference"], "system": sid, "role": role, "axis": "RTD", "at": at, "bound": "RSD",
                   "bound_value": bound_value, "grid": grid_value}
            if best is None:
                rows.append(row)
                continue
            swept = [k for k in WEIGHT_KEYS if table[k].nunique() > 1]
            grids = {k: sorted(table[k].unique()) for k in swept}
            extra = []
            for member in neighbours(best, grids):
                try:
                    extra.append({**member, **evaluate_member(member, case, speed, preview_time)})
                except (ComputationError, np.linalg.LinAlgError):
                    continue
            near, nearest = front_at(pd.concat([table, pd.DataFrame(extra)], ignore_index=True), "HPA", "RTD", at, {"RSD": bound_value})
            row.update(neighbours=near, resolution_pct=100.0 * (1.0 - near / grid_value), evaluations=len(extra))
            if evaluations:
                box = {k: (min(v for v in grids[k] if v > 0), max(grids[k])) for k in swept}
                start = nearest.to_dict()
                found = refine_point(start, swept, case, speed, preview_time, "HPA", "RTD", at, {"RSD": bound_value}, box,
                                     evaluations=evaluations)
                split = refine_point(start, swept, case, speed, preview_time, "HPA", "RTD", at, {"RSD": bound_value}, box, apart=True,
                                     evaluations=evaluations)
                # weights apart include weights shared (equal front and rear): the better of the two searches
                chosen = min((split, found, start), key=lambda m: m["HPA"])
                row.update(search=min(found["HPA"], near), apart=chosen["HPA"], apart_FTD=chosen["FTD"], apart_FSD=chosen["FSD"],
                           apart_weights="; ".join(f"{k} = {chosen[k]:.4g}" for k in (*swept, *APART) if k in chosen),
                           evaluations=len(extra) + found["evaluations"] + split["evaluations"])
            rows.append(row)
    return pd.DataFrame(rows, columns=RESOLUTION_COLUMNS)
