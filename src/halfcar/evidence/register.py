"""The ambiguity register: each reading, its alternatives and their measured effect.

The passages, readings and alternatives are text in ``data/paper/ambiguities.yaml``;
each entry also names an ``effect`` kind with its parameters, and the function
registered for that kind computes the ``effect`` column from the models and the
generated tables, so every number in it is generated.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import numpy as np

from ..model.case import Case
from ..model.criteria import CRITERIA
from ..model.params import Bump, InputError, table_rows
from ..model.readings import reading_text
from ..model.systems import System
from .diagnosis import alternative_text

REGISTER_COLUMNS = ["id", "paper_text", "reading_chosen", "alternatives", "effect"]
ENTRY_KEYS = {"id", "paper_text", "reading", "alternatives", "effect"}
SEARCH_KEYS = {"search", "not_searched"}  # what the reading search tries (halfcar.evidence.diagnosis), or why nothing


@dataclass
class Context:
    """What the effect functions read: the case, the run settings and the generated tables."""

    case: Case
    bump: Bump
    systems: Mapping[str, System]
    speed: float
    preview_time: float
    bump_speed: float
    bump_preview_time: float
    tables: Mapping[str, Any]
    runs: list = field(default_factory=list)

    def run(self, entry_id: str, label: str, alternative: Case, systems):
        """A sensitivity run on the exact road (a DataFrame), kept for ``sensitivity.csv``."""
        from .sensitivity import sensitivity  # the numerics load only when an effect is computed

        df = sensitivity(self.case, alternative, [self.systems[s] for s in systems], self.speed, self.preview_time)
        df.insert(0, "alternative", label)
        df.insert(0, "id", entry_id)
        self.runs.append(df)
        return df

    def label(self, sid: str) -> str:
        return self.systems[sid].label


def changes(ctx: Context, df) -> str:
    """'SA+IC: HPA +2.1 %, RSD -0.3 %; ...' for the criteria that move by 0.05 % or more."""
    def change(c, pct):
        factor = f"{1 + pct / 100:.3g}".replace("e+0", "e+").split("e+")  # a factor reads better past +1000 %
        shown = factor[0] + (f" \\times 10^{{{factor[1]}}}" if len(factor) > 1 else "")
        return f"{c} $\\times {shown}$" if pct >= 1000 else f"{c} {pct:+.1f} %"

    parts = []
    for r in df.itertuples(index=False):
        moved = [change(c, getattr(r, f"{c}_change_pct")) for c in CRITERIA if abs(getattr(r, f"{c}_change_pct")) >= 0.05]
        parts.append(f"{ctx.label(r.system)}: " + (", ".join(moved) if moved else "no change above 0.05 %"))
    return "; ".join(parts)


EFFECTS: dict[str, Callable[[Context, str, Mapping[str, Any]], str]] = {}


def effect(kind: str):
    """Register the function that computes the effect of entries of ``kind``."""
    def register(fn):
        EFFECTS[kind] = fn
        return fn
    return register


@effect("calibration")
def _calibration(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    search, held = ctx.tables["rho_search"], ctx.tables["calibration_check"]
    fit = search[search.subset == "fit"].set_index("rhoR")
    chosen = ctx.case.weights["slow_active"].rhoR
    literal = float(fit.index[np.argmin(np.abs(np.log(fit.index / p["table6_value"])))])
    parts = [f"Fitted on the Fig 6 claims over {len(fit)} candidates: best score {fit.score.min():.2f} at $\\rho_R$ = "
             f"{fit.score.idxmin():g} m$^{{-2}}$ (in use: {chosen:g}); Table 6's {p['table6_value']:g} scores {fit.score.loc[literal]:.2f}."]
    for fitted in ("fit", "held_out"):
        sub = held[held.fitted_on == fitted]
        pred = sub[sub.role == "predicted"]
        name = "Fig 6" if fitted == "fit" else "conclusion 1"
        other = "conclusion-1" if fitted == "fit" else "Fig 6"
        parts.append(f"Fitted on {name}: $\\rho_R$ = {sub.rhoR.iloc[0]:g}, which reproduces {int((pred.verdict == 'reproduced').sum())} "
                     f"of the {len(pred)} {other} rows it predicts.")
    alt = ctx.case.with_weight("slow_active", rhoR=literal)
    df = ctx.run(eid, f"slow-active rho_R = {literal:g}", alt, p["systems"])
    parts.append(f"With $\\rho_R$ = {literal:g} at {ctx.speed:g} m/s, exact road: " + changes(ctx, df))
    return " ".join(parts)


@effect("reading")
def _reading(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    name = p["reading"]
    chosen = getattr(ctx.case.readings, name)
    texts = []
    for alt in p["alternatives"]:
        if alt == chosen:
            continue
        other = ctx.case.replace(readings=ctx.case.readings.replace(**{name: alt}))
        df = ctx.run(eid, f"{name} = {alt}", other, p["systems"])
        extra = ""
        if name == "driver_side":
            hpa = ctx.tables["hpa_readings"]
            from ..model.road import EXACT
            from .sensitivity import HPA_ROADS, seat_road_text

            row = hpa[hpa.value == seat_road_text(alt, HPA_ROADS[EXACT], True)].iloc[0]
            extra = f" passive HPA {row.hpa_g:.5f} g ({row.err_pct:+.1f} % vs Table 5);"
        texts.append(f"with {reading_text(name, alt)}:{extra} " + changes(ctx, df))
    return f"Chosen: {reading_text(name, chosen)}. " + " ".join(f"{t[0].upper()}{t[1:]}." for t in texts)


@effect("weights")
def _weights(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    family, key = p["family"], p["key"]
    src_family, src_key = p["value_from"].split(".")
    value = getattr(ctx.case.weights[src_family], src_key)
    alt = ctx.case.with_weight(family, **{key: value})
    df = ctx.run(eid, f"{family}.{key} = {value:g}", alt, p["systems"])
    return (f"{alternative_text(f'weights.{family}.{key}', value)} instead of {getattr(ctx.case.weights[family], key):g}: "
            + changes(ctx, df))


@effect("mode_shapes")
def _mode_shapes(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    sh = ctx.tables["shapes"].set_index("mode")
    return "; ".join(f"the {m.replace('_', ' ')} mode at {sh.loc[m, 'wn_rad_s']:.2f} rad/s carries {100 * sh.loc[m, f'share_{m}']:.1f} % of its kinetic energy "
                     f"in {'the ' + m.replace('_wheel_hop', ' wheel') if 'wheel' in m else m.replace('_', ' ')}"
                     for m in ("rear_wheel_hop", "front_wheel_hop"))


@effect("hpa_gap")
def _hpa_gap(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    hpa = ctx.tables["hpa_readings"]
    from ..model.road import EXACT
    from .sensitivity import FITTED_READING, HPA_ROADS, coherent_readings, seat_road_text

    chosen = hpa[hpa.value == seat_road_text(ctx.case.readings.driver_side, HPA_ROADS[EXACT], True)].iloc[0]
    coherent = coherent_readings(hpa)
    near = coherent.iloc[int(np.argmin(np.abs(coherent.err_pct)))]
    seats = hpa[hpa.reading == FITTED_READING]
    # Another road, car or weights than the paper's may leave no seat distance (0-2 m) or pitch inertia
    # (half to twice the car's) that matches the paper's values: hpa_readings leaves those rows out.
    seat = (f"Only {seats.iloc[0].value} would match." if len(seats) else
            "No seat distance 0-2 m behind the CG matches Table 5's HPA in this run (its car, road or weights are not the "
            "paper's), so that reading is not computed.")
    if not (hpa.reading == "pitch inertia").any():
        seat += " No pitch inertia from half to twice the car's gives Table 4's pitch mode, so that reading is not computed."
    within = hpa[(hpa.err_pct.abs() <= 2.0) & (hpa.other_criteria_change_pct <= 2.0)]
    others = ", ".join(f"{r.value}: {r.err_pct:+.1f} %" for r in hpa[~hpa.reading.isin(["seat and road", FITTED_READING])].itertuples())
    return (f"Chosen reading {chosen.hpa_g:.5f} g ({chosen.err_pct:+.1f} % against {p['paper_value']:g} g). Of {len(coherent)} readings "
            f"tried the nearest is {near.value}: {near.hpa_g:.5f} g ({near.err_pct:+.1f} %). The readings added here: {others}. "
            f"{seat} {len(within)} reading(s) put HPA within 2 % with FTD-RSD kept within 2 %. "
            "Conclusion: no coherent reading of the paper's equations and Table 1 reproduces Table 5's HPA; the gap is reported, "
            "not tuned away.")


@effect("evaluation_roads")
def _evaluation_roads(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    rms = ctx.tables["rms"].set_index(["system", "mode"])
    texts = []
    for sid in p["systems"]:
        vals = {m: rms.loc[(sid, m)] for m in ("paper", "pade", "exact")}
        texts.append(f"{ctx.label(sid)} RSD improvement {vals['paper']['RSD_impr_pct']:.1f} / {vals['pade']['RSD_impr_pct']:.1f} / "
                     f"{vals['exact']['RSD_impr_pct']:.1f} %, HPA {vals['paper']['HPA_impr_pct']:.1f} / {vals['pade']['HPA_impr_pct']:.1f} / "
                     f"{vals['exact']['HPA_impr_pct']:.1f} %")
    return f"At {ctx.speed:g} m/s (paper / pade / exact mode): " + "; ".join(texts)


@effect("bump_start")
def _bump_start(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    return (f"$t_{{b1}} = L_{{b1}}/v$ = {ctx.bump.Lb1 / ctx.bump_speed:.3g} s against $t_p$ = {ctx.bump_preview_time:g} s; "
            f"the rear wheel meets the bump {ctx.case.at(ctx.bump_speed).delay:.3g} s after the front.")


@effect("actuators")
def _actuators(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    cost = ctx.tables.get("actuator_cost")
    if cost is None:
        return "Not computed in this run."
    rows = cost[cost.system.isin(p["systems"])]
    return "Mean delivered power (W, negative: the actuator absorbs energy, like a damper): " + "; ".join(
        f"{ctx.label(r.system)} {r.actuator} {r.power_mean_W:+.2f} W" for r in rows.itertuples())


@effect("weighting")
def _weighting(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    """The paper's HPA filter (eq 58, Muller et al.) against ISO 2631-1's Wk: their gains, and the passive and active
    HPA against WK on the exact road (from the RMS table)."""
    from ..control.augment import HPA_FILTER
    from ..model.criteria import GRAVITY
    from ..model.iso2631 import wk

    f = np.array(p.get("frequencies_hz", [1.0, 4.0, 8.0, 16.0]))
    s = 2j * np.pi * f
    h = HPA_FILTER
    muller = np.abs((h["h2"] * s + h["h1"]) / (s**2 - h["a22"] * s - h["a21"]))
    ratio = muller / np.abs(wk(2 * np.pi * f))
    rms = ctx.tables["rms"]
    rms = rms[rms["mode"] == "exact"].set_index("system")
    if "WK" not in rms:
        return "Not computed in this run (its RMS table has no WK)."
    passive = rms.loc["passive"]
    gains = "; ".join(f"{ctx.label(sid)} HPA {rms.loc[sid, 'HPA_impr_pct']:+.1f} %, WK {rms.loc[sid, 'WK_impr_pct']:+.1f} %"
                      for sid in p["systems"] if sid in rms.index)
    return ("Gain of eq 58's filter relative to Wk's: " + ", ".join(f"{r:.2f} at {x:g} Hz" for x, r in zip(f, ratio)) + ". "
            f"Passive car at {ctx.speed:g} m/s, exact road: HPA {passive.HPA:.5f} g ({passive.HPA * GRAVITY:.4f} m/s$^2$), "
            f"WK {passive.WK:.4f} m/s$^2$. Improvement over passive: {gains}.")


@effect("settling")
def _settling(ctx: Context, eid: str, p: Mapping[str, Any]) -> str:
    peaks = ctx.tables["bump_peaks"]
    censored = peaks[peaks.censored.astype(bool)]
    worst = peaks.loc[peaks.settle_time_s.idxmax()]
    return (f"{len(censored)} of {len(peaks)} settling times are censored in the {peaks.end_s.max():g} s run; the latest is "
            f"{ctx.label(worst.system)} {worst.signal} at {worst.settle_time_s:.2f} s.")


def check_entries(entries: Any, source: str, settings: Mapping[str, Any]) -> None:
    """The register file: a list of entries with the known keys, an effect of a registered kind, and either a
    reading search (checked against the run's ``settings``) or the reason there is none."""
    from .diagnosis import check_search

    for where, e in table_rows(entries, source, ENTRY_KEYS, "entries", label="[{i}]", optional=SEARCH_KEYS):
        kind = e["effect"].get("kind") if isinstance(e["effect"], Mapping) else None
        if kind not in EFFECTS:
            raise InputError(source, f"{where}.effect.kind", kind, f"must be one of {sorted(EFFECTS)}")
        if ("search" in e) == ("not_searched" in e):
            raise InputError(source, f"{where}.search", e.get("search", "<missing>"),
                             "give either search: [alternatives to try] or not_searched: <why there is nothing to try>")
    check_search(entries, source, settings)


def build_register(entries: list[Mapping[str, Any]], ctx: Context):
    """The register (:data:`REGISTER_COLUMNS`) and the long table of the sensitivity runs behind it (DataFrames)."""
    import pandas as pd

    rows = []
    for e in entries:
        params = {k: v for k, v in e["effect"].items() if k != "kind"}
        rows.append({"id": e["id"], "paper_text": e["paper_text"], "reading_chosen": e["reading"],
                     "alternatives": e["alternatives"], "effect": EFFECTS[e["effect"]["kind"]](ctx, e["id"], params)})
    runs = pd.concat(ctx.runs, ignore_index=True) if ctx.runs else pd.DataFrame()
    return pd.DataFrame(rows, columns=REGISTER_COLUMNS), runs
