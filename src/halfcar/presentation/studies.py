"""What the reports of studies show: a population of cars, or the reading search over the paper's readings.

Both are rendered by the report's document model (:mod:`halfcar.presentation.document`) from their templates
(``report/templates/study.j2``, ``diagnosis.j2``); this module prepares the values and tables.
"""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from .document import Column, Figure, Table
from .formats import labeller, pct, provenance_tables, sig
from .report import MODE_WORDS


def study_context(name: str, study: Mapping[str, Any], robustness: pd.DataFrame, cars: pd.DataFrame, distributions: pd.DataFrame,
                  convergence: pd.DataFrame, record: Mapping[str, Any], systems: Mapping[str, Any], n_freq: int) -> dict:
    """A population of cars: the share of cars for which each validated row holds, the headline spreads, the grid check."""
    label = labeller(systems)
    ok = cars[cars.status == "ok"]
    failed = cars[cars.status != "ok"][["car", "reason"]]
    r = robustness.copy()
    r["share"] = [pct(100 * f, 1, False) for f in r.fraction]
    r["interval"] = [f"{100 * lo:.1f}-{100 * hi:.1f} %" for lo, hi in zip(r.ci_low, r.ci_high)]
    r["rule_words"] = r.rule.str.replace("_", " ")
    table = Table(r, (Column("id", "row", width="3.6cm"), Column("rule_words", "rule", width="2.4cm"), Column("n", "cars", ".0f"),
                      Column("holds", "holds", ".0f"), Column("share", "share", numeric=True), Column("interval", "Wilson 95 %", numeric=True),
                      Column("median_margin", "median margin", ".3g")), size="scriptsize")
    cols = [c for c in distributions.columns if c.endswith("_impr_pct")]
    q = distributions[cols].quantile([0.025, 0.5, 0.975]).T
    quantiles = pd.DataFrame([{"what": f"{label(c.split('__')[0])}, {c.removesuffix('_impr_pct').split('__')[1]}",
                               "low": q.loc[c, 0.025], "median": q.loc[c, 0.5], "high": q.loc[c, 0.975]} for c in cols])
    worst = convergence.loc[convergence.rel_diff.abs().idxmax()]
    return {"name": name, "description": study.get("description", ""), "cars": len(cars), "ok": len(ok), "failed_n": len(failed),
            "rho_r": study["rho_r"], "n_freq": str(study["n_freq"]), "pipeline_n_freq": str(n_freq),
            "grid_gap": f"{100 * abs(worst.rel_diff):.2g} %", "grid_where": f"{label(worst['system'])}, {MODE_WORDS[worst['mode']]}, {worst['criterion']}",
            "robustness": table,
            "quantiles": Table(quantiles, (Column("what", "system, criterion"), Column("low", "2.5 %", "+.1f"), Column("median", "median", "+.1f"),
                                           Column("high", "97.5 %", "+.1f")), size="footnotesize"),
            "failed": Table(failed, (Column("car", "car"), Column("reason", "why", width="12cm")), size="footnotesize") if len(failed) else None,
            "fractions": Figure("fractions.png", "fractions.pdf", "The share of cars for which each validated conclusion holds (rows judged "
                                "by a printed value left out), a marker per evaluation road, with its Wilson 95 % interval."),
            "spread": Figure("distributions.png", "distributions.pdf", "The spread of the headline improvements over the cars."),
            "provenance": provenance_tables(record)}


def diagnosis_context(name: str, results: Mapping[str, Any], record: Mapping[str, Any], label_text) -> dict:
    """The reading search: what was tried, the base rate, the explained rows, the best joint reading, whether one
    rho_R meets both groups."""
    from .report import diagnosis_table, explained_rows, joint_table

    s = results["summary"]
    j = s["joint"]
    return {"name": name, "variants": s["variants"], "alternatives": s["alternatives"], "failed": s["failed"], "eligible": s["eligible"],
            "validated": s["validated"], "reproduced": s["reproduced"], "fragile": s["fragile"], "failing": s["failing"],
            "passing": s["passing_under_some"], "explained": s["explained"], "unexplained": s["unexplained"],
            "excluded": s["excluded"], "joint_variant": "the readings in use" if j["variant"] == "base" else label_text(j["variant"]),
            "joint_statements": j["statements_reproduced"], "base_statements": j["base_statements_reproduced"],
            "joint_reproduced": j["reproduced"], "base_reproduced": j["base_reproduced"], "joint_net": f"{j['net']:+d}",
            "rows": diagnosis_table(results["diagnosis"], label_text), "explained_rows": explained_rows(results["diagnosis"], label_text),
            "joint": joint_table(results["joint"]), "rho_in_use": sig(s["rho_in_use"], 3),
            "profile": Figure("rho_r_profile.png", "rho_r_profile.pdf", "The verdict of every slow-active claim at each candidate of the "
                              "slow-active $\\rho_R$ (m$^{-2}$), one column of panels per evaluation road; the value in use is outlined."),
            "provenance": provenance_tables(record)}
