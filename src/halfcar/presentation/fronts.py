"""What the fair comparison shows: the weights study's own report, and the section and appendix of the replication report.

The numbers come from the study's tables (``pareto_v<speed>.csv``, ``points_v<speed>.csv``, ``convergence.csv``,
``designs.csv``) and, in the replication report, from ``fair_comparison_v<speed>.csv``, the answers the glue computed
from the snapshot's tables with :func:`halfcar.analysis.fronts.answers`.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np
import pandas as pd

from ..analysis.fronts import POWER, front_at
from ..model.systems import get
from .document import Column, Figure, Table
from .formats import labeller, pct, provenance_tables, sig

QUESTION_WORDS = {
    "fa_buys_ride": "fully active against slow-active, the same preview",
    "preview_buys": "a preview against the same plant without",
    "comparable": "conclusion 1: slow-active comparable to fully active",
    "rear_station": "wheelbase preview and the rear wheel station",
    "power": "what the ride costs in power, fully active against slow-active",
}
TEST_WORDS = {"better": "better by", "significant": "significant at", "comparable": "comparable within"}


def grid_summary(grid: pd.DataFrame, label=lambda s: s) -> dict:
    """The largest difference the study's grid makes against the pipeline's, over the designs checked."""
    ok = grid[grid.rel_diff.notna()]
    if ok.empty:
        return {"gap": "–", "where": "", "designs": 0, "failed": int(len(grid))}
    worst = ok.loc[ok.rel_diff.abs().idxmax()]
    return {"gap": sig(100 * abs(worst.rel_diff), 2) + "\u00a0%", "where": f"{label(worst.system)}, {worst.design}, {worst.metric}",
            "designs": int(ok.groupby(["system", "design"]).ngroups), "failed": int(grid.rel_diff.isna().sum())}


def share_text(x: float) -> str:
    return "–" if not np.isfinite(x) else pct(100 * x, 0, False)


def answers_table(answers: pd.DataFrame, label, questions: tuple[str, ...] | None = None, size: str = "scriptsize") -> Table:
    """The answers, one row per question and pair: the gain along the common range of the fronts (least, median,
    most), at the reference's point design, between the point designs, and where the test holds."""
    t = answers if questions is None else answers[answers.question.isin(questions)]
    t = t.copy()
    t["pair"] = [f"{label(c)} vs {label(r)}" for c, r in zip(t.candidate, t.reference)]
    t["what"] = [f"{c} at {a}" for c, a in zip(t.criterion, t.axis)]
    scale = {"HPA": (1.0, " g"), POWER: (1.0, " W")}  # the deflections in mm
    t["range"] = [f"{lo * scale.get(a, (1e3,))[0]:.3g}-{hi * scale.get(a, (1e3,))[0]:.3g}" + scale.get(a, (1e3, " mm"))[1]
                  if np.isfinite(lo) else "–" for lo, hi, a in zip(t.range_lo, t.range_hi, t.axis)]
    t["test_words"] = [f"{TEST_WORDS[x]} {sig(v, 2)} %" for x, v in zip(t.test, t.threshold_pct)]
    t["share"] = t.holds_share.map(share_text)
    t["weights"] = t.holds_at_weights.map({True: "holds", False: "fails"})
    for key in ("gain_min_pct", "gain_median_pct", "gain_max_pct", "gain_at_point_pct"):
        t[f"{key}_text"] = [_gain(x) if np.isfinite(x) else "–" for x in t[key]]
    columns = (Column("pair", "candidate vs reference", width="2.7cm"), Column("what", "gain in", width="1.2cm"),
               Column("gain_min_pct_text", "least", width="1.0cm"), Column("gain_median_pct_text", "median", width="1.0cm"),
               Column("gain_max_pct_text", "most", width="0.9cm"), Column("range", "over", width="1.8cm"),
               Column("gain_at_point_pct_text", "at point", numeric=True), Column("gain_points_pct", "Table 6", "+.1f"),
               Column("test_words", "test", width="1.9cm"), Column("share", "holds on", numeric=True),
               Column("weights", "Table 6", numeric=False))
    return Table(t, columns, size=size)


GAIN_FLOOR = -999.0  # %: a reference front near perfect isolation makes a gain run to millions; shown as "< -999"


def _gain(x: float) -> str:
    return f"< {GAIN_FLOOR:+.0f}" if x < GAIN_FLOOR else f"{x:+.1f}"


def _span(lo: float, hi: float) -> str:
    """``-70.2 to +11.2`` (%), or a dash where the fronts share no range."""
    return "–" if not (np.isfinite(lo) and np.isfinite(hi)) else f"{_gain(lo)} to {_gain(hi)}"


def _shares(rows: pd.DataFrame) -> str:
    return " / ".join(share_text(x) for x in rows.holds_share) if len(rows) else "–"


def least_power(pareto: pd.DataFrame, system: str, points: pd.DataFrame, reference: str) -> float:
    """The least mean absolute actuator power (W) with which ``system`` rides at least as well as ``reference``'s point
    design at its road holding: HPA and RTD at most the point design's, RSD at most the passive car's (NaN: never)."""
    p = points.loc[reference]
    return front_at(pareto[pareto.system == system], POWER, "HPA", p.HPA, {"RTD": p.RTD, "RSD": points.loc["passive", "RSD"]})[0]


EXACT_MODEL = ("none", "exact")  # wheelbase previews whose design model is the road the fronts are judged on


def resolution_summary(finer: pd.DataFrame, ride: pd.DataFrame, label) -> dict:
    """The physics check of the fair comparison: per pair of the same preview, the fully active and slow-active
    fronts at the slow-active point design's RTD on the grid, with the grid's measured resolution, by a search, and
    with the rear weighted apart; the share of the common RTD range on which the fully active front lies on or
    below the slow-active one."""
    t = finer.set_index(["pair", "role"])
    shares = ride[ride.criterion == "HPA"].set_index("reference").at_most_share
    rows = []
    for pair in dict.fromkeys(finer.pair):
        fa, sa = t.loc[(pair, "candidate")], t.loc[(pair, "reference")]
        resolution = max(fa.resolution_pct, sa.resolution_pct, 0.0)
        rows.append({"pair": f"{label(fa.system)} vs {label(sa.system)}", "fa": fa.grid, "sa": sa.grid, "resolution": resolution,
                     "holds": bool(fa.grid <= sa.grid * (1 + resolution / 100)), "fa_search": fa.search, "sa_search": sa.search,
                     "fa_apart": fa.apart, "sa_apart": sa.apart, "fa_ftd": 1e3 * fa.apart_FTD, "below_x": float(shares.get(pair, np.nan)),
                     "below": share_text(shares.get(pair, np.nan)),
                     "exact": get(pair).wheelbase in EXACT_MODEL})
    t = pd.DataFrame(rows)
    exact = t[t.exact]
    return {"table": Table(t, (Column("pair", "fully active vs slow-active", width="2.9cm"), Column("fa", "FA", ".4g"),
                                Column("sa", "SA", ".4g"), Column("resolution", "res., %", ".2g"),
                                Column("fa_search", "FA sought", ".4g"), Column("sa_search", "SA sought", ".4g"),
                                Column("fa_apart", "FA apart", ".4g"), Column("sa_apart", "SA apart", ".4g"),
                                Column("fa_ftd", "its FTD, mm", ".3g"), Column("below", "FA below on", numeric=True)),
                           caption="HPA (g) at the slow-active point design's RTD: on the grid, the grid's resolution there, by a "
                                   "search over the same weights, and with the rear weighted apart; the front tyre deflection of "
                                   "that fully active design; and the share of the common RTD range where the fully active front "
                                   "lies on or below the slow-active one.", size="scriptsize"),
            "exact_n": len(exact), "exact_holds": int(exact.holds.sum()),
            "apart_holds": int((exact.fa_apart <= exact[["sa_apart", "sa_search"]].min(axis=1)).sum()),
            "search_holds": int((exact.fa_search <= exact.sa_search).sum()),
            "resolution_max": sig(exact.resolution.max(), 2) + "\u00a0%" if len(exact) else "–",
            "below_range": (f"{share_text(exact.below_x.min())} to {share_text(exact.below_x.max())}" if len(exact) else "–"),
            "cr": t[~t.exact].to_dict("records")}


def fair_summary(tables: Mapping[str, pd.DataFrame], label, snapshot: Mapping[str, Any] | None) -> dict | None:
    """The replication report's section "The fair comparison" (its computed answers, in two compact tables and a few
    numbers for the sentences) and its appendix, or ``None`` without the weights study's snapshot."""
    from ..analysis.fronts import on_grid_edge

    answers = tables.get("fair_comparison")
    if answers is None:
        return None
    pareto, points = tables["pareto"], tables["pareto_points"].set_index("system")
    q = {k: answers[answers.question == k] for k in QUESTION_WORDS}

    def pick(question, candidate, reference, criterion=None, axis=None):
        t = q[question]
        t = t[(t.candidate == candidate) & (t.reference == reference)]
        if criterion is not None:
            t = t[t.criterion == criterion]
        if axis is not None:
            t = t[t.axis == axis]
        return t

    ride = []
    for x in q["fa_buys_ride"][q["fa_buys_ride"].criterion == "HPA"].itertuples(index=False):
        wk = pick("fa_buys_ride", x.candidate, x.reference, "WK")
        comp = pick("comparable", x.reference, x.candidate)
        ride.append({"pair": f"{label(x.candidate)} vs {label(x.reference)}", "rtd": 1e3 * x.point_axis, "hpa": x.gain_at_point_pct,
                     "wk": wk.gain_at_point_pct.iloc[0] if len(wk) else np.nan, "along": _span(x.gain_min_pct, x.gain_max_pct),
                     "wk_along": _span(wk.gain_min_pct.iloc[0], wk.gain_max_pct.iloc[0]) if len(wk) else "–",
                     "points": x.gain_points_pct, "comparable": _shares(comp)})
    previews = []
    for x in q["preview_buys"][(q["preview_buys"].criterion == "HPA") & (q["preview_buys"].axis == "RTD")].itertuples(index=False):
        rsd = pick("preview_buys", x.candidate, x.reference, "HPA", "RSD")
        rear = pick("rear_station", x.candidate, x.reference)
        previews.append({"system": f"{label(x.candidate)} vs {label(x.reference)}", "rtd": _span(x.gain_min_pct, x.gain_max_pct),
                         "median": x.gain_median_pct,
                         "rsd": _span(rsd.gain_min_pct.iloc[0], rsd.gain_max_pct.iloc[0]) if len(rsd) else "–",
                         "points": x.gain_points_pct,
                         "rear": (" / ".join(share_text(rear[rear.criterion == c].holds_share.iloc[0]) for c in ("RSD", "RTD"))
                                  if len(rear) else "–")})
    power = []
    for x in q["power"].itertuples(index=False):
        need = {role: least_power(pareto, getattr(x, role), points, x.reference) for role in ("candidate", "reference")}
        power.append({"pair": f"{label(x.candidate)} vs {label(x.reference)}", "watts": x.point_axis, "hpa": x.gain_at_point_pct,
                      "along": _span(x.gain_min_pct, x.gain_max_pct), "below": share_text(x.at_most_share),
                      "fa_w": need["candidate"], "sa_w": need["reference"]})
    finer = tables.get("pareto_resolution")
    physics = resolution_summary(finer, q["fa_buys_ride"], label) if finer is not None else None
    comp, rs = q["comparable"], q["rear_station"]
    exact = rs[rs.candidate.map(lambda sid: get(sid).wheelbase == "exact")]
    pade = rs.drop(exact.index)  # Padé (Cr) against the exact delay (Crx)
    front = pareto[pareto.on_front.astype(bool) & (pareto.system != "passive")]
    edge = on_grid_edge(pareto)[front.index]
    grid = grid_summary(tables["pareto_convergence"], label) if "pareto_convergence" in tables else {"gap": "–", "designs": 0}
    counts = pareto.groupby("system", sort=False).agg(designs=("on_front", "size"), front=("on_front", "sum")).reset_index()
    counts["label"] = counts.system.map(label)
    pct_col = lambda key, head: Column(key, head, "+.1f")  # noqa: E731
    return {
        "snapshot": snapshot["text"] if snapshot else "",
        "designs": f"{len(pareto):,}", "systems": int(pareto.system.nunique()),
        "passive_rtd": sig(1e3 * points.loc["passive", "RTD"], 3), "passive_rsd": sig(1e3 * points.loc["passive", "RSD"], 3),
        "passive_ftd": sig(1e3 * points.loc["passive", "FTD"], 3),
        "ride": Table(pd.DataFrame(ride), (Column("pair", "fully active vs slow-active", width="3.8cm"),
                                           Column("rtd", "SA's RTD, mm", ".3g"), pct_col("hpa", "HPA there"), pct_col("wk", "WK there"),
                                           Column("along", "HPA along", numeric=True), Column("wk_along", "WK along", numeric=True),
                                           pct_col("points", "Table 6"), Column("comparable", "comparable on", numeric=True)),
                      size="scriptsize"),
        "previews": Table(pd.DataFrame(previews), (Column("system", "preview vs none", width="3.4cm"),
                                                   Column("rtd", "HPA at equal RTD", numeric=True), pct_col("median", "its median"),
                                                   Column("rsd", "HPA at equal RSD", numeric=True), pct_col("points", "Table 6"),
                                                   Column("rear", "rear station on", numeric=True)),
                          size="scriptsize"),
        "power": Table(pd.DataFrame(power, columns=["pair", "watts", "hpa", "along", "below", "fa_w", "sa_w"]),
                       (Column("pair", "fully active vs slow-active", width="3.8cm"), Column("watts", "SA's power, W", ".3g"),
                        pct_col("hpa", "HPA there"), Column("along", "HPA along", numeric=True),
                        Column("below", "FA on or below on", numeric=True), Column("fa_w", "FA needs, W", ".3g"),
                        Column("sa_w", "SA needs, W", ".3g")), size="scriptsize"),
        "physics": physics,
        "power_first": power[0] if power else None,  # the pair without preview, for page 1
        "power_ratios": "; ".join(f"{r['pair']} {r['fa_w'] / r['sa_w']:.2g} times" for r in power
                                  if np.isfinite(r["fa_w"]) and np.isfinite(r["sa_w"]) and r["sa_w"] > 0),
        "power_below": "; ".join(f"{r['pair']} on {r['below']}" for r in power),
        "fa_better_at_point": int((q["fa_buys_ride"][q["fa_buys_ride"].criterion == "HPA"].gain_at_point_pct > 0).sum()),
        "fa_better_points": int((q["fa_buys_ride"][q["fa_buys_ride"].criterion == "HPA"].gain_points_pct > 0).sum()),
        "fa_median": _span(q["fa_buys_ride"][q["fa_buys_ride"].criterion == "HPA"].gain_median_pct.min(),
                           q["fa_buys_ride"][q["fa_buys_ride"].criterion == "HPA"].gain_median_pct.max()).replace(" to ", " % to ") + " %",
        "pairs": len(ride),
        "comparable_tol": sig(comp.threshold_pct.iloc[0], 2) if len(comp) else "",
        "comparable_weights": f"{int(comp.groupby(['candidate', 'reference']).holds_at_weights.all().sum())} of "
                              f"{comp.groupby(['candidate', 'reference']).ngroups}",
        "comparable_range": f"{share_text(comp.holds_share.min())} to {share_text(comp.holds_share.max())}" if len(comp) else "–",
        "comparable_everywhere": bool((comp.holds_share >= 1.0).all()) if len(comp) else False,
        "significant": sig(rs.threshold_pct.iloc[0], 2) if len(rs) else "",
        "pade_weights": f"{int(pade.holds_at_weights.sum())} of {len(pade)}",
        "pade_range": f"{share_text(pade.holds_share.min())} to {share_text(pade.holds_share.max())}" if len(pade) else "–",
        "pade_everywhere": bool((pade.holds_share >= 1.0).all()) if len(pade) else False,
        "exact_weights": f"{int(exact.holds_at_weights.sum())} of {len(exact)}",
        "exact_everywhere": int((exact.holds_share >= 1.0).sum()), "exact_n": len(exact),
        "edge": pct(100 * edge.mean(), 0, False) if len(edge) else "–", "grid_gap": grid["gap"], "grid_designs": grid["designs"],
        "table_ride": answers_table(answers, label, ("fa_buys_ride", "comparable")),
        "table_preview": answers_table(answers, label, ("preview_buys", "rear_station")),
        "counts": Table(counts, (Column("label", "system"), Column("designs", "designs", ".0f"), Column("front", "on the front", ".0f")),
                        size="footnotesize", blocks=3),
    }


def resolution_table(finer: pd.DataFrame, label) -> Table:
    """How far a finer search moves each front where the fair comparison reads it (HPA in g at the slow-active point
    design's RTD): on the grid, with the half-step neighbours, by a search, and with the rear weighted apart."""
    t = finer.copy()
    t["label"] = t.system.map(label)
    t["at_mm"] = 1e3 * t["at"]
    t["ftd_mm"], t["fsd_mm"] = 1e3 * t.apart_FTD, 1e3 * t.apart_FSD
    return Table(t, (Column("label", "system", width="2.6cm"), Column("at_mm", "at RTD, mm", ".3g"), Column("grid", "grid, g", ".4g"),
                     Column("neighbours", "half steps, g", ".4g"), Column("resolution_pct", "resolution, %", ".2g"),
                     Column("search", "search, g", ".4g"), Column("apart", "rear apart, g", ".4g"),
                     Column("ftd_mm", "its FTD, mm", ".3g"), Column("fsd_mm", "its FSD, mm", ".3g")), size="scriptsize")


def fronts_context(name: str, study: Mapping[str, Any], designs: pd.DataFrame, pareto: pd.DataFrame, points: pd.DataFrame,
                   grid: pd.DataFrame, record: Mapping[str, Any], systems: Mapping[str, Any], finer: pd.DataFrame | None = None) -> dict:
    """The weights study's own report: the population, the fronts, the point designs, the grid check and how far a
    finer search moves the fronts where the fair comparison reads them."""
    label = labeller(systems)
    failed = designs[designs.status != "ok"][["design", "reason"]]
    counts = designs.groupby("system", sort=False).agg(designs=("status", "size"), ok=("status", lambda s: int((s == "ok").sum())),
                                                       fine=("n_freq", lambda n: int((n > study["n_freq"]).sum()))).reset_index()
    front = pareto.groupby("system", sort=False).on_front.sum()
    counts["front"] = counts.system.map(front).fillna(0).astype(int)
    counts["label"] = counts.system.map(label)
    pts = points.copy()
    pts["label"] = pts.system.map(label)
    g = grid_summary(grid, label)
    return {"name": name, "description": study.get("description", ""), "n": len(designs), "ok": int((designs.status == "ok").sum()),
            "failed_n": len(failed), "n_freq": str(study["n_freq"]), "grid": g,
            "counts": Table(counts, (Column("label", "system"), Column("designs", "designs", ".0f"), Column("ok", "evaluated", ".0f"),
                                     Column("fine", "on a finer grid", ".0f"), Column("front", "on the front", ".0f")),
                            size="footnotesize"),
            "points": Table(pts, (Column("label", "system"), Column("FTD", "FTD, m", ".4g"), Column("RTD", "RTD, m", ".4g"),
                                  Column("FSD", "FSD, m", ".4g"), Column("RSD", "RSD, m", ".4g"), Column("HPA", "HPA, g", ".4g"),
                                  Column("WK", "WK, m/s$^2$", ".4g"), Column("power_abs_mean_W", "mean absolute power, W", ".3g")),
                            size="footnotesize"),
            "failed": Table(failed, (Column("design", "design"), Column("reason", "why", width="12cm")), size="footnotesize")
            if len(failed) else None,
            "fronts_figure": Figure("fronts.png", "fronts.pdf", "The two-dimensional fronts of every system, the point designs marked."),
            "resolution": resolution_table(finer, label) if finer is not None and len(finer) else None,
            "provenance": provenance_tables(record)}
