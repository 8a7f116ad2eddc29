"""The replication report and a named run's report: what each section shows, built from the generated tables.

The words live in the templates (``report/templates/*.j2``, the neutral markup of
:mod:`halfcar.presentation.document`); this module prepares what they show: formatted values and
:class:`~halfcar.presentation.document.Table` objects, every number read from a table the pipeline wrote,
every system named by its label from the systems table. One
:class:`~halfcar.presentation.document.Document` renders both ``report.md`` and ``report.tex``.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd

from ..model.criteria import BY_NAME, CRITERIA
from ..model.systems import find
from .document import Column, Figure, Table
from .formats import labeller, pct, provenance_tables, sig  # noqa: F401  (the templates' formats, used here and by the studies)

VERDICT_SYMBOL = {"reproduced": "$\\checkmark$", "partly": "$\\sim$", "not reproduced": "$\\times$"}
HOLDS_WORDS = {"reproduced": "holds", "partly": "holds partly", "not reproduced": "does not hold"}
MODES = ("paper", "pade", "exact")
MODE_WORDS = {"paper": "paper mode", "pade": "one Padé road", "exact": "exact-delay road"}
ROBUST_FRACTION = 0.95  # a conclusion that holds for at least this share of the cars is called robust
FRAGILE_FRACTION = 0.5  # and one that holds for fewer than this share, fragile


# --------------------------------------------------------------------------- formatting


def caption_text(path: str | Path) -> str:
    """A caption file (``workflow/report/<figure>.rst``) as one line of markup."""
    return " ".join(line.strip() for line in Path(path).read_text().splitlines() if line.strip())


def unit_text(unit: Any) -> str:
    """A unit in markup: ``m^-2`` becomes ``m$^{-2}$``; no unit is empty."""
    unit = "" if unit is None or (isinstance(unit, float) and not np.isfinite(unit)) else str(unit)
    return unit.replace("^-2", "$^{-2}$").replace("^2", "$^2$")


def largest_mode_shift(rms: pd.DataFrame, label) -> dict:
    """The system and criterion whose improvement over passive drops most from paper mode to the exact road."""
    paper = rms[rms["mode"] == "paper"].set_index("system")
    exact = rms[rms["mode"] == "exact"].set_index("system")
    best = None
    for sid in paper.index:
        for c in CRITERIA:
            drop = paper.loc[sid, f"{c}_impr_pct"] - exact.loc[sid, f"{c}_impr_pct"]
            if best is None or drop > best["drop"]:
                best = {"sid": sid, "system": label(sid), "criterion": c, "paper": paper.loc[sid, f"{c}_impr_pct"],
                        "exact": exact.loc[sid, f"{c}_impr_pct"], "drop": drop}
    return best


# --------------------------------------------------------------------------- the ledger


def ledger_claims(ledger: pd.DataFrame, document: Mapping[str, Any]) -> list[dict]:
    """One record per claim of the claims file, in file order: sentence, rule, paper value, basis and its ledger
    rows by mode (``single``: the row of a claim without a mode)."""
    rows = ledger.set_index("id")
    out = []
    for claim in document["claims"]:
        cid = claim["id"]
        per_mode = {m: rows.loc[f"{cid}@{m}"] for m in MODES if f"{cid}@{m}" in rows.index}
        single = rows.loc[cid] if cid in rows.index else None
        if single is None and not per_mode:
            continue
        first = single if single is not None else next(iter(per_mode.values()))
        out.append({"id": cid, "name": claim.get("name", cid), "where": claim.get("where", ""), "claim": claim["claim"],
                    "rule": claim["rule"], "basis": first.basis, "paper": str(first.paper_value), "modes": per_mode, "single": single})
    return out


def claim_anchor(cid: str) -> str:
    """The link target of a statement's row in the ledger (letters, digits and hyphens: both formats' labels)."""
    return "claim-" + re.sub(r"[^A-Za-z0-9-]+", "-", cid)


def statement_link(row: Mapping[str, Any]) -> str:
    """A statement by its readable name, linked to its ledger row; a calibrated one marked."""
    mark = "$^{c}$" if row["class"] == CALIBRATED_CLASS else ""
    return f"[{row['name']}](#{claim_anchor(row['id'])}){mark}"


CALIBRATED_CLASS = "calibrated"
CLASS_SHORT = {"reproduced": "reproduced", "ambiguous": "ambiguous", "contradicts the paper's model": "contradicts",
               "calibrated": "calibrated", "not diagnosed": "not diagnosed"}


def statement_matrix(statements: pd.DataFrame) -> Table:
    """Page 1: one row per statement, its verdict on each road (a statement without a road in the paper-mode
    column) and its class."""
    rows = []
    for r in statements.to_dict("records"):
        rows.append({"statement": statement_link(r), "paper": VERDICT_SYMBOL[r["verdict"]],
                     "pade": VERDICT_SYMBOL.get(r["verdict_pade"] or "", "·"), "exact": VERDICT_SYMBOL.get(r["verdict_exact"] or "", "·"),
                     "class": CLASS_SHORT[r["class"]]})
    columns = (Column("statement", "statement", width="11.2cm"), Column("paper", "P", numeric=False), Column("pade", "Pd", numeric=False),
               Column("exact", "E", numeric=False), Column("class", "class", width="1.9cm"))
    return Table(pd.DataFrame(rows), columns, size="scriptsize")


def failing_table(statements: pd.DataFrame, label_text) -> Table:
    """Every counted statement that is not reproduced (paper mode), with the number that decides it and, for an
    ambiguous one, the reading that reproduces it."""
    t = statements[statements["class"].isin(["ambiguous", "contradicts the paper's model", "not diagnosed"])]
    rows = [{"statement": statement_link(r), "v": VERDICT_SYMBOL[r["verdict"]], "class": CLASS_SHORT[r["class"]],
             "evidence": r["evidence"] + (f". Reproduced under {label_text(r['explained_by'])}" if r["explained_by"] else "")}
            for r in t.to_dict("records")]
    return Table(pd.DataFrame(rows, columns=["statement", "v", "class", "evidence"]),
                 (Column("statement", "statement", width="5.0cm"), Column("v", "P", numeric=False), Column("class", "class", width="1.6cm"),
                  Column("evidence", "what decides it", width="8.6cm")), size="scriptsize")


def moved_text(rows: Sequence[Mapping[str, Any]]) -> str:
    """Statements whose verdict a rules revision moved, as ``name (before to after); ...``, or ``none``."""
    return "; ".join(f"{statement_link(r)} ({r['verdict_previous']} to {r['verdict']})" for r in rows) or "none"


def first_sentence(text: str) -> str:
    """A rules revision's change as the body states it: up to its first full stop or colon."""
    return re.split(r"[.:](?:\s|$)", text, maxsplit=1)[0]


def value_text(row) -> str:
    """Our value with its unit."""
    value, unit = str(row.reproduced_value), unit_text(row.unit)
    return f"{value} {unit}".strip()


def mode_cell(row) -> str:
    margin_unit = unit_text(row.margin_unit)
    return f"{value_text(row)}; {row.verdict}, {row.cases}; margin {sig(row.margin, 3)} {margin_unit}".rstrip()


def ledger_table(claims: Sequence[dict]) -> Table:
    """Appendix A: every claim once, with its value, verdict, cases and margin in each mode."""
    rows = []
    for c in claims:
        cells = {f"m_{m}": mode_cell(c["modes"][m]) if m in c["modes"] else "" for m in MODES}
        if c["single"] is not None:
            cells["m_exact"] = mode_cell(c["single"]) + " (no road mode)"
        basis = " *Calibrated*: not counted." if c["basis"] == "calibrated" else ""
        rows.append({"claim": f"**{c['name']}** (`{c['id']}`; {c['where']}; rule: {c['rule'].replace('_', ' ')}). {c['claim']}.{basis}",
                     "paper_value": c["paper"], "anchor": claim_anchor(c["id"]), **cells})
    columns = (Column("claim", "claim", width="5.1cm"), Column("paper_value", "paper", width="1.6cm"),
               Column("m_paper", "paper mode", width="3.0cm"), Column("m_pade", "one Padé road", width="3.0cm"),
               Column("m_exact", "exact-delay road", width="3.0cm"))
    return Table(pd.DataFrame(rows), columns, size="scriptsize", anchor="ledger", row_anchor="anchor")


# --------------------------------------------------------------------------- tables of the body


def table4(compare: pd.DataFrame) -> Table:
    t = compare.copy()
    t["mode"] = t.mode_by_shape.str.replace("_", " ")
    columns = (Column("paper_label", "paper's row"), Column("mode", "mode by shape"),
               Column("wn_paper", "$\\omega_n$ paper, rad/s", ".4g"), Column("wn_ours", "$\\omega_n$ ours, rad/s", ".4g"),
               Column("wn_err_pct", "error, %", "+.2f"), Column("zeta_paper", "$\\zeta$ paper", ".3g"),
               Column("zeta_ours", "$\\zeta$ ours", ".3g"), Column("zeta_err_pct", "error, %", "+.2f"))
    return Table(t, columns, size="footnotesize")


def table5(compare: pd.DataFrame) -> Table:
    t = compare.copy()
    t["name"] = t.criterion.map(lambda c: f"{BY_NAME[c].label} ({c}), {BY_NAME[c].unit}")
    columns = (Column("name", "criterion"), Column("paper", "paper", ".4g"), Column("ours", "ours", ".4g"),
               Column("err_pct", "error, %", "+.2f"))
    return Table(t, columns, size="footnotesize")


def improvements(rms: pd.DataFrame, systems: Sequence[str], label, modes: Sequence[str]) -> Table:
    """Improvement over passive (%) of each criterion, one row per system and mode."""
    rows = []
    r = rms.set_index(["system", "mode"])
    for sid in systems:
        for m in modes:
            rows.append({"system": label(sid), "mode": MODE_WORDS[m], **{c: r.loc[(sid, m), f"{c}_impr_pct"] for c in CRITERIA}})
    columns = (Column("system", "system"), Column("mode", "road")) + tuple(Column(c, f"{c}, %", "+.1f") for c in CRITERIA)
    return Table(pd.DataFrame(rows), columns, size="footnotesize")


def rms_table(rms: pd.DataFrame, mode: str, label) -> Table:
    """Appendix: every system's RMS in one mode, with its improvement over passive."""
    t = rms[rms["mode"] == mode].copy()
    t["label"] = t.system.map(label)
    columns = (Column("label", "system"),) + tuple(Column(c, f"{c}, {BY_NAME[c].unit}", ".4g") for c in CRITERIA) + \
        tuple(Column(f"{c}_impr_pct", f"{c}, %", "+.1f") for c in CRITERIA)
    return Table(t, columns, size="scriptsize", caption=f"{MODE_WORDS[mode].capitalize()}: RMS and improvement over passive in % (positive is better).")


def bump_table(peaks: pd.DataFrame, label) -> Table:
    t = peaks.copy()
    t["label"] = t.system.map(label)
    t["unit"] = t.signal.map(lambda c: BY_NAME[c].unit)
    t["peak_text"] = [f"{sig(p, 3)} {u}" for p, u in zip(t.peak, t.unit)]
    t["residual_text"] = [f"{sig(p, 3)} {u}" for p, u in zip(t.residual_rms, t.unit)]
    t["settles"] = [f"{s:.2f}" + (" (censored)" if c else "") for s, c in zip(t.settle_time_s, t.censored.astype(bool))]
    columns = (Column("label", "system"), Column("signal", "signal"), Column("peak_text", "peak", numeric=True),
               Column("t_peak_s", "at, s", ".3g"), Column("settles", "settles, s", numeric=True),
               Column("residual_text", "residual RMS", numeric=True))
    return Table(t, columns, size="scriptsize")


# --------------------------------------------------------------------------- the verdicts


CLASS_WORDS = {"reproduced": "reproduced", "explained by a reading": "a reading", "unexplained": "unexplained",
               "not diagnosed": "not diagnosed"}
FLIPS_SEPARATOR = " | "  # halfcar.evidence.diagnosis.FLIPS_SEPARATOR, between variants


def words(value: Any) -> str:
    """A text cell as read back from a CSV file: a missing one is empty."""
    return value if isinstance(value, str) else ""


def variants_text(value: Any, label_text) -> str:
    """A list of variants (separated by |) in words, or a dash."""
    names = [n for n in words(value).split(FLIPS_SEPARATOR) if n]
    return "; or ".join(label_text(n) for n in names) if names else "–"


def diagnosis_table(diagnosis: pd.DataFrame, label_text) -> Table:
    """Appendix: every validated row that is not reproduced, its class, the eligible variants that reproduce it and
    the best of them with its net effect on the ledger, and the calibrations whose other values change its verdict."""
    t = diagnosis[diagnosis["class"] != "reproduced"].copy()
    t["v"] = t.verdict.map(VERDICT_SYMBOL)
    t["what"] = t["class"].map(CLASS_WORDS)
    t["reading"] = [label_text(e) if words(e) else "–" for e in t.explained_by]
    t["passes"] = [variants_text(p, label_text) for p in t.get("passes_under", pd.Series("", index=t.index))]
    t["net"] = [f"{int(n):+d}" if c == "explained by a reading" else "–" for n, c in zip(t.best_net_rows.fillna(0), t["class"])]
    t["calibration"] = t.depends_on.fillna("").replace("", "–")
    columns = (Column("id", "row", width="3.0cm"), Column("v", "now", numeric=False), Column("what", "explained by", width="1.6cm"),
               Column("reading", "the explaining reading", width="3.0cm"), Column("net", "net rows", numeric=True),
               Column("passes", "every reading that passes it", width="4.2cm"), Column("readings_tried", "tried", ".0f"),
               Column("calibration", "moved by", width="1.0cm"))
    return Table(t, columns, size="scriptsize")


def joint_table(joint: pd.DataFrame) -> Table:
    t = joint.copy()
    t["mode"] = t["mode"].map(MODE_WORDS)
    t["rho"] = t.rhoR_all_reproduced.fillna("").astype(str).replace("", "none")
    columns = (Column("mode", "road"), Column("group", "claims"), Column("rows", "rows", ".0f"),
               Column("rho", "$\\rho_R$ (m$^{-2}$) reproducing every row"))
    return Table(t, columns, size="footnotesize")


def rules_table(rules: Mapping[str, Any]) -> Table:
    t = pd.DataFrame([{"rule": k.replace("_", " "), "words": v["words"], "test": v["test"]} for k, v in rules["rules"].items()])
    return Table(t, (Column("rule", "rule", width="2.2cm"), Column("words", "the paper's words", width="5.8cm"),
                     Column("test", "test", width="8.4cm")), size="scriptsize")


# --------------------------------------------------------------------------- beyond the paper


def exact_preview_table(ep: pd.DataFrame, label) -> Table:
    t = ep[ep["mode"] == "exact"].copy()
    t["label"] = t.system.map(label)
    columns = (Column("label", "system"), Column("preview_s", "$t_p$, s", ".2g")) + \
        tuple(Column(f"{c}_impr_pct", f"{c}, %", "+.1f") for c in CRITERIA)
    return Table(t, columns, size="footnotesize", caption="Improvement over passive on the exact-delay road, in % (positive is better).")


# The Monte Carlo's two routes in monte_carlo_v<speed>.csv: estimate, interval, replicates, simulated seconds, step.
MC_ROUTE_COLUMNS = {"main": ("rms_time", "ci_low", "ci_high", "replicates", "duration_s", "dt_s"),
                    "eom": ("rms_eom", "eom_ci_low", "eom_ci_high", "eom_replicates", "eom_duration_s", "eom_dt_s")}
MC_ROUTE_WORDS = {"main": "the PSD chain's closed loop", "eom": "the equations of motion"}


def count_range(values: pd.Series) -> str:
    """``8`` or ``8 to 47``: the least and the most of whole counts."""
    low, high = int(values.min()), int(values.max())
    return f"{low}" if low == high else f"{low} to {high}"


def criterion_value(criterion: str, value: float, sign: bool = False) -> str:
    """A criterion's value in the report's units: deflections in mm, HPA in g."""
    x, unit = (value, "g") if criterion == "HPA" else (1e3 * value, "mm")
    return f"{'+' if sign and x > 0 else ''}{sig(x, 3)} {unit}"


def monte_carlo_summary(mc: pd.DataFrame, coverage: pd.DataFrame | None, pade: Sequence[str] = (), label=lambda s: s) -> dict:
    """What the report says of the time-domain Monte Carlo, every number from a column of ``mc``
    (``monte_carlo_v<speed>.csv``, a row per system and criterion): per route its pooled intervals that hold the
    frequency-domain value, their half-widths, the replicates per system and the seconds it simulated (a system's
    counts stand on each of its rows and are counted once), its step; and, for the systems ``pade`` (designed on a
    Padé model), how the second route's difference from the design's own road meets the frequency domain's."""
    systems = mc.drop_duplicates("system").set_index("system")
    seconds_by_route = [systems[columns[4]].sum() for columns in MC_ROUTE_COLUMNS.values()]
    out = {"n": len(mc), "seeds": int(systems.seed.nunique()), "total_s": f"{sum(seconds_by_route):,.0f}"}
    for route, (est, low, high, replicates, seconds, step) in MC_ROUTE_COLUMNS.items():
        half = 50.0 * (mc[high] - mc[low]) / mc[est]
        out[route] = {"inside": int(((mc.rms_frequency >= mc[low]) & (mc.rms_frequency <= mc[high])).sum()),
                      "half_median": pct(half.median(), 2, False), "half_max": pct(half.max(), 2, False),
                      "replicates": count_range(systems[replicates]), "seconds": f"{systems[seconds].sum():,.0f}",
                      "dt": f"{sig(1e3 * systems[step].iloc[0], 3)} ms"}
    out["inside"] = out["main"]["inside"]  # page 1's count
    out["pade"] = pade_error_summary(mc[mc.system.isin(pade)], label) if len(pade) else None
    out["coverage"] = None
    if coverage is not None and len(coverage):
        rows = []
        for r in coverage.itertuples(index=False):
            rows.append({"route": MC_ROUTE_WORDS.get(str(r.route), str(r.route)), "intervals": int(r.intervals), "inside": int(r.inside),
                         "coverage": pct(100 * r.coverage, 1, False), "wilson": f"{100 * r.wilson_low:.1f}-{100 * r.wilson_high:.1f} %"})
        out["coverage"] = Table(pd.DataFrame(rows), (Column("route", "route"), Column("intervals", "intervals", ".0f"),
                                                     Column("inside", "holding the frequency value", ".0f"),
                                                     Column("coverage", "coverage", numeric=True),
                                                     Column("wilson", "Wilson 95 % interval", numeric=True)), size="footnotesize")
    return out


def pade_error_summary(rows: pd.DataFrame, label) -> dict:
    """The Padé designs on the true delay: how often the second route's interval of its difference from the design's
    own road holds the frequency domain's difference (exact minus paper); of the differences wider than that
    interval, how often the interval excludes zero; and the largest relative difference, both ways."""
    gap, low, high = rows.design_road_gap, rows.design_road_gap_eom_low, rows.design_road_gap_eom_high
    large = gap.abs() > high - low
    top = rows.loc[(gap / rows.rms_design_road).abs().idxmax()]
    c = str(top.criterion)
    value = lambda column: criterion_value(c, top[column], sign=True)  # noqa: E731
    return {"n": len(rows), "holds": int(((low <= gap) & (gap <= high)).sum()), "large": int(large.sum()),
            "apart": int((large & ((low > 0) | (high < 0))).sum()), "system": label(top.system), "criterion": c,
            "own": criterion_value(c, top.rms_design_road), "gap": value("design_road_gap"),
            "gap_pct": pct(100 * top.design_road_gap / top.rms_design_road), "eom": value("design_road_gap_eom"),
            "eom_range": f"{value('design_road_gap_eom_low')} to {value('design_road_gap_eom_high')}"}


def actuator_summary(cost: pd.DataFrame, sa: str, fa: str, label) -> dict:
    by = cost.groupby("system")
    p_sa, p_fa = by.power_abs_mean_W.sum()[sa], by.power_abs_mean_W.sum()[fa]
    return {"sa": label(sa), "fa": label(fa), "p_sa": sig(p_sa, 3), "p_fa": sig(p_fa, 3), "ratio": sig(p_sa / p_fa, 2),
            "f_sa": sig(by.force_rms_N.max()[sa], 3), "f_fa": sig(by.force_rms_N.max()[fa], 3)}


def study_summary(study: pd.DataFrame | None, ledger: pd.DataFrame, settings: Mapping[str, Any] | None,
                  statements: pd.DataFrame | None = None) -> dict | None:
    """The robustness study beside the paper car's verdicts: which of the paper car's reproduced conclusions (rows
    judged by a rule other than ``printed_value``) hold for most cars, and which do not (named by their
    statements' names, with the road)."""
    if study is None:
        return None
    table = study.merge(ledger[["id", "verdict"]].rename(columns={"verdict": "paper_car"}), on="id", how="left")
    conclusions = table[(table.rule != "printed_value") & (table.paper_car == "reproduced")]
    fragile = conclusions[conclusions.fraction < FRAGILE_FRACTION]
    names = dict(zip(statements.id, statements.name)) if statements is not None else {}
    shown = [f"{names.get(i.split('@')[0], i.split('@')[0])}" + (f", {MODE_WORDS[i.split('@')[1]]}" if "@" in i else "")
             for i in fragile.id]
    t = table[table.rule != "printed_value"].copy()
    t["share"] = [pct(100 * f, 1, False) for f in t.fraction]
    has_ci = "ci_low" in t
    t["interval"] = [f"{100 * lo:.1f}-{100 * hi:.1f} %" for lo, hi in zip(t.ci_low, t.ci_high)] if has_ci else "–"
    columns = (Column("id", "row", width="3.4cm"), Column("paper_car", "paper car", width="2.0cm"), Column("n", "cars", ".0f"),
               Column("holds", "holds", ".0f"), Column("share", "share", numeric=True), Column("interval", "Wilson 95 %", numeric=True))
    return {"cars": int(table.n.max()), "description": (settings or {}).get("description", ""), "conclusions": len(conclusions),
            "robust": int((conclusions.fraction >= ROBUST_FRACTION).sum()), "robust_pct": f"{100 * ROBUST_FRACTION:.0f} %",
            "fragile": "; ".join(shown), "fragile_n": len(fragile), "fragile_pct": f"{100 * FRAGILE_FRACTION:.0f} %",
            "values_median": sig(table[table.rule == "printed_value"].fraction.median(), 2),
            "table": Table(t, columns, size="scriptsize")}


def data_dictionary_table(package: Mapping[str, Any]) -> Table:
    """Appendix: every table of ``report/tables/`` with its columns, units and meaning (the Data Package)."""
    rows = []
    for res in package["resources"]:
        cols = "; ".join(f"`{f['name']}` ({unit_text(f.get('unit', '')) or 'dimensionless'}): {f.get('description', '')}"
                         for f in res["schema"]["fields"])
        rows.append({"file": f"`{res['path']}`", "what": res.get("description", ""), "columns": cols})
    return Table(pd.DataFrame(rows), (Column("file", "file", width="3.2cm"), Column("what", "what it holds", width="3.6cm"),
                                      Column("columns", "columns: unit, meaning", width="9.4cm")), size="scriptsize")


def figure_blocks(figures: Sequence[Mapping[str, Any]]) -> dict[str, Figure]:
    """The figures by figure-table id, with their captions; paths relative to the report."""
    return {f["id"]: Figure(f["path"], f["path"][:-4] + ".pdf", f["caption"], anchor=f"fig-{f['id']}") for f in figures}


def explained_rows(diagnosis: pd.DataFrame, label_text) -> list[dict]:
    """The rows a reading explains, with the reading and its net effect on the ledger (rows)."""
    t = diagnosis[diagnosis["class"] == "explained by a reading"]
    return [{"id": r.id, "reading": label_text(r.explained_by), "net": f"{int(r.best_net_rows):+d}"} for r in t.itertuples()]


def statement_row_ids(statements: pd.DataFrame, ledger: pd.DataFrame) -> dict[str, str]:
    """Each statement's verdict row in the ledger: its paper-mode row, or its only row."""
    ids = set(ledger.id)
    return {sid: f"{sid}@paper" if f"{sid}@paper" in ids else sid for sid in statements.id}


def search_summary(statements: pd.DataFrame, ledger: pd.DataFrame, diagnosis: pd.DataFrame | None,
                   effects: pd.DataFrame | None, label_text) -> dict | None:
    """What the reading search says of the statements (paper mode): the eligible variants tried, how many
    reproduced statements some of them turn (the base rate), how many failing ones some of them reproduce,
    and how many of those a variant explains (it reproduces them with a net effect on the ledger of at least
    zero); and the best joint reading."""
    if diagnosis is None or effects is None or "statements_reproduced" not in effects:
        return None  # no reading search, or a snapshot older than its statement counts
    main = statement_row_ids(statements, ledger)
    d = diagnosis.set_index("id")
    counted = statements[statements.basis != CALIBRATED_CLASS]
    reproduced = counted[counted["class"] == "reproduced"]
    failing = counted[counted["class"] != "reproduced"]
    passes = [sid for sid in failing.id if main[sid] in d.index and words(d.loc[main[sid]].get("passes_under", ""))]
    eligible = effects[effects.eligible.astype(str).str.lower() == "true"] if "eligible" in effects else effects.iloc[:0]
    profiled = effects[(effects["size"] > 0) & ~effects.variant.isin(eligible.variant)]
    pool = pd.concat([effects[effects.variant == "base"], eligible])
    best = pool.sort_values(["statements_reproduced", "reproduced", "size", "net"], ascending=[False, False, True, False],
                            kind="stable").iloc[0]
    base = effects[effects.variant == "base"].iloc[0]
    return {"eligible": len(eligible), "profiled": len(profiled),
            "readings": sum(1 for n in eligible.variant if "; " not in n), "pairs": sum(1 for n in eligible.variant if "; " in n),
            "reproduced": len(reproduced), "fragile": int((reproduced.fragile_under != "").sum()),
            "fragile_pct": pct(100 * (reproduced.fragile_under != "").mean(), 0, False) if len(reproduced) else "–",
            "failing": len(failing), "passes": len(passes),
            "passes_pct": pct(100 * len(passes) / len(failing), 0, False) if len(failing) else "–",
            "explained": int((counted["class"] == "ambiguous").sum()),
            "best": "the readings in use" if best.variant == "base" else label_text(best.variant),
            "best_is_base": best.variant == "base",
            "best_counts": {"reproduced": int(best.statements_reproduced), "partly": int(best.statements_partly),
                            "not": int(best.statements_not_reproduced), "net": f"{int(best.net):+d}"},
            "base_counts": {"reproduced": int(base.statements_reproduced), "partly": int(base.statements_partly),
                            "not": int(base.statements_not_reproduced)},
            "fragile_list": [f"{statement_link(r)} (under {variants_text(r['fragile_under'], label_text)})"
                             for r in reproduced[reproduced.fragile_under != ""].to_dict("records")]}


def road_finding(rms: pd.DataFrame, systems: Mapping[str, Any], label) -> dict:
    """The largest drop from paper mode to the exact-delay road (:func:`largest_mode_shift`), beside the same
    plant and look-ahead without wheelbase preview in paper mode: how much of the paper-mode gain is the Padé
    model's."""
    shift = largest_mode_shift(rms, label)
    shifted = systems[shift["sid"]]
    alone = find(systems, plant=shifted.plant, look_ahead=shifted.look_ahead, wheelbase="none")
    paper = rms[rms["mode"] == "paper"].set_index("system")
    out = {**shift, "paper": pct(shift["paper"]), "exact": pct(shift["exact"]), "alone": None}
    if alone is not None and alone.id != shift["sid"]:
        value = paper.loc[alone.id, f"{shift['criterion']}_impr_pct"]
        out["alone"] = {"system": label(alone.id), "value": pct(value), "added": f"{shift['paper'] - value:+.1f}\u00a0percentage points"}
    return out


# --------------------------------------------------------------------------- the paper replication's report


def context(tables: Mapping[str, pd.DataFrame], figures: Sequence[Mapping[str, Any]], settings: Mapping[str, Any],
            systems: Mapping[str, Any], evidence: Mapping[str, Any], record: Mapping[str, Any], extras: Mapping[str, Any],
            document: Mapping[str, Any], rules: Mapping[str, Any], label_text=lambda s: s) -> dict:
    """Everything the replication report's template shows.

    ``tables``: the report's tables by key; ``figures``: per figure its ``id``, ``path`` (PNG, relative to the
    report) and ``caption``; ``systems``: the systems table; ``evidence``: the ledger's summary from the evidence
    wing; ``record``: the run's provenance; ``extras``: benchmarks, snapshots and the study summary;
    ``document``, ``rules``: the claims and wording-rules files; ``label_text``: the words of a reading label.
    """
    label = labeller(systems)
    t = tables
    ledger = t["claims"]
    claims = ledger_claims(ledger, document)
    st_table = t["statements"]
    st = evidence["statements"]
    t4, t5 = t["table4_compare"], t["table5_compare"]
    hpa = t5[t5.criterion == "HPA"].iloc[0]
    others = t5[t5.criterion != "HPA"]
    rms = t["rms"]
    road = road_finding(rms, systems, label)
    fig5_systems = list(dict.fromkeys(s for c in document["claims"] if c["id"].startswith("F5-") for k in ("better", "than")
                                      for s in c.get(k, [])))
    ep = t["exact_preview"]
    shifted = systems[road["sid"]]
    twin = find(systems, plant=shifted.plant, look_ahead=shifted.look_ahead, wheelbase="exact")
    twin = twin.id if twin else None  # the same design with the exact delay instead of the Padé model
    crx = ep[(ep["mode"] == "exact") & (ep.system == twin)] if twin else ep.iloc[:0]
    best_crx = crx.loc[crx.preview_s.idxmax()] if len(crx) else None
    joint = t.get("rho_r_joint")
    joint_both = None
    if joint is not None:
        both = joint[joint.group.str.contains(" and ")]
        met = both[both.rhoR_all_reproduced.fillna("").astype(str) != ""]
        joint_both = {"modes": [MODE_WORDS[m] for m in met["mode"]], "rhos": list(met.rhoR_all_reproduced.astype(str)),
                      "none": [MODE_WORDS[m] for m in both[both.rhoR_all_reproduced.fillna("").astype(str) == ""]["mode"]]}
    mc = monte_carlo_summary(t["monte_carlo"], t.get("monte_carlo_coverage"),
                             [sid for sid, s in systems.items() if s.wheelbase == "pade"], label)
    checks = t["design_checks"]
    integ = t["bump_integrator"]
    snapshots = extras.get("snapshots", {})
    readings_snapshot = snapshots.get("study_readings")
    study = study_summary(extras.get("study"), ledger, extras.get("study_settings"), st_table)
    from .fronts import fair_summary  # (it formats with this module's helpers)

    sa_ic, fa_ic = (find(systems, plant=plant, wheelbase="none", look_ahead=False).id for plant in ("slow_active", "fully_active"))
    history = evidence["history"]
    return {
        "run": record["run"], "speed": f"{settings['speed']:g}", "preview_time": f"{settings['preview_time']:g}",
        "band": f"{settings['band_hz'][0]:g}-{settings['band_hz'][1]:g} Hz", "n_freq": str(settings["n_freq"]),
        "bump_speed": f"{settings['bump_speed']:g}", "bump_preview": f"{settings['bump_preview_time']:g}",
        "bump_duration": f"{settings['bump_duration']:g}",
        "st": st, "counts": evidence["validated"], "n_validated": evidence["n_validated"],
        "calibrated": evidence["calibrated"], "n_calibrated": evidence["n_calibrated"], "calibrations": evidence["calibrations"],
        "history": history, "revision": {**history[-1], "short": first_sentence(history[-1]["change"])},
        "previous_revision": history[-2] if len(history) > 1 else None,
        "partly": evidence["partly"], "tie": sig(evidence["tie_pct"], 2),
        "matrix": statement_matrix(st_table), "failing": failing_table(st_table, label_text),
        "moved_up": moved_text(st["moved_up"]), "moved_down": moved_text(st["moved_down"]),
        "ledger": ledger_table(claims), "rules": rules_table(rules),
        "table4": table4(t4), "table5": table5(t5),
        "modal_ok": int((t4[["wn_err_pct", "zeta_err_pct"]].abs() <= evidence["printed_tolerance_pct"]).all(axis=1).sum()),
        "modes_n": len(t4), "printed_tol": pct(evidence["printed_tolerance_pct"], 0, False),
        "t5_others": pct(others.err_pct.abs().max(), 2, False), "t5_hpa": sig(hpa.ours, 4), "t5_hpa_paper": sig(hpa.paper, 4),
        "t5_hpa_err": pct(hpa.err_pct, 1), "hpa_tried": evidence["hpa_tried"],
        "shift": road,
        "crx": None if best_crx is None else {"system": label(best_crx.system), "criterion": road["criterion"],
                                              "value": pct(best_crx[f"{road['criterion']}_impr_pct"]), "HPA": pct(best_crx.HPA_impr_pct)},
        "improvements": improvements(rms, fig5_systems, label, ("paper", "exact")),
        "rms_tables": [rms_table(rms, m, label) for m in MODES],
        "bump": bump_table(t["bump_peaks"], label),
        "search": search_summary(st_table, ledger, t.get("diagnosis"), t.get("diagnosis_readings"), label_text),
        "diagnosis_table": diagnosis_table(t["diagnosis"], label_text) if "diagnosis" in t else None,
        "readings_snapshot": readings_snapshot["text"] if readings_snapshot else "",
        "joint": joint_table(joint) if joint is not None else None, "joint_both": joint_both,
        "rho_in_use": f"{extras['rho_in_use']:g}" if extras.get("rho_in_use") is not None else "",
        "exact_preview": exact_preview_table(ep, label),
        "pade": pade_summary(t["pade_order"], label),
        "mc": mc, "actuators": actuator_summary(t["actuator_cost"], sa_ic, fa_ic, label),
        "study": study, "study_snapshot": snapshots.get("study_table1_pm10", {}).get("text", ""),
        "snapshots": [{"name": name, "text": s_.get("with_commit", s_["text"])} for name, s_ in snapshots.items()],
        "fair": fair_summary(t, label, snapshots.get("study_fronts")),
        "checks": {"residual": sig(checks.riccati_residual.max(), 2), "max_real": sig(checks.max_real_closed_loop.max(), 3),
                   "cross": sig(t["cross_check"].wide_vs_covariance_rel.abs().max(), 2), "rk4": sig(integ.max_abs_diff_rel.max(), 2),
                   "rk4_dt": sig(integ.dt_s.iloc[0], 3), "refine": f"{integ.dt_s.iloc[0] / integ.reference_dt_s.iloc[0]:.0f}"},
        "register": [{"id": r.id, "paper": r.paper_text, "reading": r.reading_chosen, "alternatives": r.alternatives, "effect": r.effect}
                     for r in t["ambiguities"].itertuples(index=False)],
        "figures": figure_blocks(figures),
        "provenance": provenance_tables(record),
        "bench": {name: b.get("summary", "") for name, b in extras.get("bench", {}).items()},
        "bench_commit": bench_commit(extras.get("bench", {})),
        "dictionary": data_dictionary_table(extras["datapackage"]) if extras.get("datapackage") else None,
    }


def bench_commit(bench: Mapping[str, Mapping]) -> str:
    """The commit the benchmark snapshot was measured at (``make bench`` records it), as the report says it."""
    gits = [b.get("environment", {}).get("git") or {} for b in bench.values()]
    commits = {g.get("commit") for g in gits} - {None}
    if len(commits) != 1:
        return "an unrecorded commit"
    return f"commit {commits.pop()[:7]}" + (" with uncommitted changes" if any(g.get("dirty") for g in gits) else "")


def pade_summary(po: pd.DataFrame, label) -> dict:
    """Order 2 (the paper's) and the highest order against the exact-delay design, per plant: the largest RMS gap."""
    out = []
    for plant, sub in po.groupby("plant", sort=False):
        exact = sub[sub.kind == "exact"].iloc[0]
        pade = sub[sub.kind == "pade"].set_index("pade_order")
        gap = lambda n: max(abs(pade.loc[n, c] / exact[c] - 1) for c in CRITERIA) * 100  # noqa: E731
        top = int(pade.index.max())
        out.append({"system": label(sub.system.iloc[0]), "exact": label(exact.design), "two": pct(gap(2), 1, False),
                     "top": top, "top_gap": pct(gap(top), 2, False)})
    return {"plants": out, "orders": f"{int(po[po.kind == 'pade'].pade_order.min())}-{int(po[po.kind == 'pade'].pade_order.max())}"}


# --------------------------------------------------------------------------- a named run: your car


def differences_table(rows: Sequence[Mapping[str, Any]]) -> Table:
    t = pd.DataFrame(rows, columns=["what", "key", "paper", "yours"])
    return Table(t, (Column("what", "what"), Column("key", "key"), Column("paper", "paper's", numeric=True),
                     Column("yours", "yours", numeric=True)), size="footnotesize")


def beside(paper: float, yours: float) -> str:
    """Your value and, in brackets, your improvement over the paper car's in % (positive when yours is lower)."""
    return f"{sig(yours, 4)} ({pct(100 * (1 - yours / paper))})" if paper else sig(yours, 4)


def changed(paper: float, yours: float) -> str:
    """Your value and, in brackets, its change from the paper car's in % (positive when yours is higher): for
    quantities that are neither better nor worse, such as a natural frequency."""
    return f"{sig(yours, 4)} ({pct(100 * (yours / paper - 1))})" if paper else sig(yours, 4)


def road_summary(effect: pd.DataFrame, road: pd.DataFrame | None, paper_road: Mapping[str, float]) -> dict:
    """The road's own effect (``road_effect.csv``) as the report shows it, and, when the run's road differs from the
    paper's in sigma2 only, the factor every RMS then takes (sqrt of the sigma2 ratio) beside the measured ratios."""
    t = effect.copy()
    t["name"] = t.criterion.map(lambda c: f"{BY_NAME[c].label} ({c}), {BY_NAME[c].unit}")
    table = Table(t, (Column("name", "criterion"), Column("reference_road", "paper's road", ".4g"),
                      Column("this_road", "your road", ".4g"), Column("ratio", "ratio", ".4g"),
                      Column("improvement_pct", "improvement, %", "+.1f")), size="footnotesize",
                  caption="The paper's passive car on the exact-delay road; improvement in % is positive when your road "
                          "gives the lower RMS.")
    out = {"table": table, "same": bool(np.allclose(t.ratio, 1.0, rtol=1e-9)), "sigma_only": None}
    if road is not None:
        mine = {q: float(v) for q, v in zip(road.quantity, road.value) if q in ("alpha", "sigma2")}
        if np.isclose(mine["alpha"], paper_road["alpha"], rtol=1e-12) and not np.isclose(mine["sigma2"], paper_road["sigma2"], rtol=1e-12):
            ratio = mine["sigma2"] / paper_road["sigma2"]
            out["sigma_only"] = {"ratio": sig(ratio, 3), "factor": sig(np.sqrt(ratio), 4),
                                 "low": sig(t.ratio.min(), 4), "high": sig(t.ratio.max(), 4)}
    return out


def conclusion_rows(ledger: pd.DataFrame) -> pd.DataFrame:
    """The ledger rows that are conclusions: not a printed value (the paper car's own numbers, compared apart)."""
    return ledger[ledger.rule != "printed_value"]


def holds_counts(ledger: pd.DataFrame) -> dict:
    words = conclusion_rows(ledger).verdict.map(HOLDS_WORDS)
    return {"holds": int((words == "holds").sum()), "partly": int((words == "holds partly").sum()),
            "fails": int((words == "does not hold").sum())}


def changes_table(changes: pd.DataFrame) -> Table:
    """The conclusions whose verdict differs between your car and the paper's on the same road: one row per statement
    and pair of verdicts, with the evaluation roads where that pair holds."""
    t = changes.assign(statement=changes.id.str.split("@").str[0],
                       road=[MODE_WORDS[i.split("@")[1]] if "@" in i else "–" for i in changes.id])
    rows = [{"statement": f"**{sid}**. {sub.claim_yours.iloc[0]}.", "road": ", ".join(sub.road),
             "paper_car": HOLDS_WORDS[theirs], "yours": HOLDS_WORDS[mine]}
            for (sid, theirs, mine), sub in t.groupby(["statement", "verdict_paper_car", "verdict_yours"], sort=False)]
    return Table(pd.DataFrame(rows), (Column("statement", "the paper's statement", width="8.6cm"),
                                      Column("road", "evaluation road", width="2.6cm"), Column("paper_car", "paper's car", width="1.9cm"),
                                      Column("yours", "your car", width="1.9cm")), size="scriptsize")


def run_context(tables: Mapping[str, pd.DataFrame], figures: Sequence[Mapping[str, Any]], settings: Mapping[str, Any],
                systems: Mapping[str, Any], record: Mapping[str, Any], differences: Sequence[Mapping[str, Any]],
                document: Mapping[str, Any], paper_road: Mapping[str, float], changes: pd.DataFrame,
                speed_caveat: str | None = None) -> dict:
    """Everything a named run's report shows: what differs from the paper's settings; this car beside the paper's car
    on the same road and speed (the run's), so that a difference is the car's; the road's own effect apart; and the
    paper's conclusions whose verdict differs between the two cars (the same rules, never "reproduced").
    ``paper_road``: the paper's road (alpha 1/m, sigma2 m^2); ``changes``: the conclusion rows whose verdicts differ
    (:func:`halfcar.evidence.compare.verdict_changes` of :func:`conclusion_rows` of both ledgers); ``speed_caveat``: why
    the run's speed is doubtful, if it is (:func:`halfcar.model.params.speed_caveat`)."""
    label = labeller(systems)
    t = tables
    t4 = t["table4"].merge(t["paper_table4"], on="mode", suffixes=("", "_paper"))
    t4["mode_name"] = t4["mode"].str.replace("_", " ")
    t4["wn"] = [changed(p, y) for p, y in zip(t4.wn_rad_s_paper, t4.wn_rad_s)]
    t4["z"] = [changed(p, y) for p, y in zip(t4.zeta_paper, t4.zeta)]
    table4 = Table(t4, (Column("mode_name", "mode"), Column("wn_rad_s_paper", "paper car $\\omega_n$, rad/s", ".4g"),
                        Column("wn", "yours (change)", numeric=True), Column("zeta_paper", "paper car $\\zeta$", ".3g"),
                        Column("z", "yours (change)", numeric=True)), size="footnotesize",
                   caption="The change in brackets is in %, positive when yours is higher.")
    t5 = t["table5"].merge(t["paper_table5"], on=["criterion", "unit"], suffixes=("", "_paper"))
    t5["name"] = t5.criterion.map(lambda c: f"{BY_NAME[c].label} ({c}), {BY_NAME[c].unit}")
    t5["yours"] = [beside(p, y) for p, y in zip(t5.rms_paper, t5.rms)]
    table5 = Table(t5, (Column("name", "criterion"), Column("rms_paper", "paper car", ".4g"),
                        Column("yours", "yours (improvement)", numeric=True)), size="footnotesize",
                   caption="Both cars on your road; the improvement in brackets is in %, positive when your RMS is lower.")
    rms = t["rms"][t["rms"]["mode"] == "exact"].set_index("system")
    ref = t["paper_rms"][t["paper_rms"]["mode"] == "exact"].set_index("system")
    rows = [{"system": label(s), **{c: beside(ref.loc[s, c], rms.loc[s, c]) for c in CRITERIA}} for s in rms.index if s in ref.index]
    rms_table = Table(pd.DataFrame(rows), (Column("system", "system"),) +
                      tuple(Column(c, f"{c}, {BY_NAME[c].unit}", numeric=True) for c in CRITERIA), size="scriptsize",
                      caption="RMS of your car on your road, exact-delay evaluation, and in brackets its improvement over the "
                              "paper's car on the same road, in % (positive when your RMS is lower).")
    yours, paper = t["claims"], t["paper_claims"]
    differ = dict(zip(changes.id, changes.verdict_paper_car))
    conclusions = []
    for c in ledger_claims(yours, document):
        if c["rule"] == "printed_value":
            continue  # a printed value is the paper car's own number: compared above, not a conclusion
        rows_by_mode = dict(c["modes"]) if c["single"] is None else {"exact": c["single"]}
        cells = {m: "" for m in MODES}
        for m, r in rows_by_mode.items():
            theirs = differ.get(r.name)
            cells[m] = HOLDS_WORDS[r.verdict] + (f" (paper's car: {HOLDS_WORDS[theirs]})" if theirs else "")
        conclusions.append({"claim": f"**{c['id']}** ({c['where']}). {c['claim']}.", **cells})
    conc = Table(pd.DataFrame(conclusions), (Column("claim", "the paper's statement", width="8.0cm"),
                                             Column("paper", "paper mode", width="2.4cm"), Column("pade", "one Padé road", width="2.4cm"),
                                             Column("exact", "exact-delay road", width="2.4cm")), size="scriptsize")
    kinds = {row.get("kind") for row in differences}
    return {"run": record["run"], "speed": f"{settings['speed']:g}", "speed_caveat": speed_caveat,
            "differences": differences_table(differences), "n_differences": len(differences),
            "car_changed": bool(kinds & {"vehicle", "weights"}), "table4": table4, "table5": table5, "rms": rms_table,
            "road": road_summary(t["road_effect"], t.get("road"), paper_road),
            "changes": changes_table(changes) if len(changes) else None, "n_changes": len(changes),
            "n_conclusions": len(conclusion_rows(yours)), "yours": holds_counts(yours), "paper_car": holds_counts(paper),
            "conclusions": conc, "figures": figure_blocks(figures), "provenance": provenance_tables(record)}
