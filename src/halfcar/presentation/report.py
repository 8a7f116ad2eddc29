"""Render the replication report (Markdown and LaTeX) from one context of generated tables.

The templates live in ``report/templates``; every number they show comes from
a table the pipeline wrote. The LaTeX template uses ``<< >>`` for values and
``<% %>`` for blocks so that TeX braces need no escaping. Figures come from the
figure table, section by section, each with its caption.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import jinja2
import numpy as np
import pandas as pd

from ..criteria import CRITERIA
from .tables import markdown_table, tex_escape, tex_table


def fmt(value, spec: str = ".4g") -> str:
    if isinstance(value, str):
        return value
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "-"
    return format(float(value), spec)


def largest_mode_shift(rms: pd.DataFrame, label) -> dict:
    """The system and criterion whose improvement over passive drops most from paper to exact mode."""
    paper = rms[rms["mode"] == "paper"].set_index("system")
    exact = rms[rms["mode"] == "exact"].set_index("system")
    best = None
    for sid in paper.index:
        for c in CRITERIA:
            drop = paper.loc[sid, f"{c}_impr_pct"] - exact.loc[sid, f"{c}_impr_pct"]
            if best is None or drop > best["drop"]:
                best = {"system": label(sid), "criterion": c, "paper": paper.loc[sid, f"{c}_impr_pct"],
                        "exact": exact.loc[sid, f"{c}_impr_pct"], "drop": drop}
    return best


ROBUST_FRACTION = 0.95  # a conclusion that holds for at least this share of the cars is called robust
FRAGILE_FRACTION = 0.5  # and one that holds for fewer than this share, fragile


def study_summary(study: pd.DataFrame | None, ledger: pd.DataFrame, settings: Mapping[str, Any] | None) -> dict | None:
    """The study's robustness table beside the paper car's verdicts: which of the paper car's reproduced
    conclusions (claims judged by a rule other than ``printed_value``) hold for most cars, and which do not.
    ``settings``: the study file's settings as its provenance records them (its description)."""
    if study is None:
        return None
    table = study.merge(ledger[["id", "verdict"]].rename(columns={"verdict": "paper_car"}), on="id", how="left")
    conclusions = table[(table.rule != "printed_value") & (table.paper_car == "reproduced")]
    return {"table": table, "cars": int(table.n.max()), "description": (settings or {}).get("description", ""), "conclusions": len(conclusions),
            "robust": int((conclusions.fraction >= ROBUST_FRACTION).sum()), "robust_fraction": ROBUST_FRACTION,
            "fragile": conclusions[conclusions.fraction < FRAGILE_FRACTION], "fragile_fraction": FRAGILE_FRACTION,
            "values_median": float(table[table.rule == "printed_value"].fraction.median())}


def context(tables: Mapping[str, pd.DataFrame], figures: list[dict], settings: Mapping[str, Any], labels: Mapping[str, str],
            evidence: Mapping[str, Any], provenance: Mapping[str, Any], extras: Mapping[str, Any]) -> dict:
    """Everything the templates show.

    ``figures``: per figure its ``file``, ``section``, ``path`` (relative to the
    report) and ``caption``; ``evidence``: the ledger's summary computed by
    the evidence wing; ``extras``: benchmarks and the study summary, if any.
    """
    label = lambda s: labels.get(s, s)  # noqa: E731
    t = {k: v.copy() for k, v in tables.items()}
    for key in ("rms", "design_checks", "bump_peaks", "exact_preview", "actuator_cost", "pade_order"):
        if key in t and "system" in t[key]:
            t[key]["label"] = t[key].system.map(label)
    rms = t["rms"]
    t4, t5 = t["table4_compare"], t["table5_compare"]
    mc = t["monte_carlo"]
    mc_inside = (mc.rms_frequency >= mc.ci_low) & (mc.rms_frequency <= mc.ci_high)
    eom_inside = (mc.rms_frequency >= mc.eom_ci_low) & (mc.rms_frequency <= mc.eom_ci_high)
    coverage = t["monte_carlo_coverage"].set_index("route")
    ledger = t["claims"]
    return {
        "s": settings,
        "t": t,
        "label": label,
        "figures": lambda section: [f for f in figures if f["section"] == section],
        "ledger_for": lambda *prefixes: ledger[ledger.id.str.startswith(tuple(prefixes))],
        "ev": evidence,
        "modal_ok": int((t4[["wn_err_pct", "zeta_err_pct"]].abs() <= evidence["printed_tolerance_pct"]).all(axis=1).sum()),
        "modes": len(t4),
        "t5_max_err_non_hpa": float(t5[t5.criterion != "HPA"].err_pct.abs().max()),
        "t5_hpa": t5[t5.criterion == "HPA"].iloc[0],
        "rms_by_mode": {m: rms[rms["mode"] == m] for m in ("paper", "pade", "exact")},
        "shift": largest_mode_shift(rms, label),
        "max_residual": float(t["design_checks"].riccati_residual.max()),
        "max_real": float(t["design_checks"].max_real_closed_loop.max()),
        "integrator_max": float(t["bump_integrator"].max_abs_diff_rel.max()),
        "integrator_dt": float(t["bump_integrator"].dt_s.iloc[0]),
        "integrator_refine": float(t["bump_integrator"].dt_s.iloc[0] / t["bump_integrator"].reference_dt_s.iloc[0]),
        "cross_max": float(t["cross_check"].wide_vs_covariance_rel.abs().max()),
        "mc": {"inside": int(mc_inside.sum()), "eom_inside": int(eom_inside.sum()), "n": len(mc),
               "halfwidth_max": float(max(mc.halfwidth_pct.max(), mc.eom_halfwidth_pct.max())),
               "halfwidth_median": float(mc.halfwidth_pct.median()),
               "outside": mc[~mc_inside].assign(label=lambda d: d.system.map(label)),
               "replicates_min": int(min(mc.replicates.min(), mc.eom_replicates.min())),
               "replicates_max": int(max(mc.replicates.max(), mc.eom_replicates.max())),
               "duration_max": float(max(mc.duration_s.max(), mc.eom_duration_s.max())), "dt": float(mc.dt_s.iloc[0]),
               "coverage": {route: row.to_dict() for route, row in coverage.iterrows()}},
        "prov": provenance,
        "extras": extras,
        "study": study_summary(extras.get("study"), ledger, extras.get("study_settings")),
    }


def environment(template_dir: str | Path, flavour: str) -> jinja2.Environment:
    if flavour == "tex":
        env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir)), block_start_string="<%",
                                 block_end_string="%>", variable_start_string="<<", variable_end_string=">>",
                                 comment_start_string="<#", comment_end_string="#>", trim_blocks=True, lstrip_blocks=True,
                                 undefined=jinja2.StrictUndefined, keep_trailing_newline=True)
        env.filters["e"] = tex_escape
        env.globals["table"] = tex_table
    else:
        env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir)), trim_blocks=True, lstrip_blocks=True,
                                 undefined=jinja2.StrictUndefined, keep_trailing_newline=True)
        env.filters["e"] = lambda x: x
        env.globals["table"] = markdown_table
    env.filters["f"] = fmt
    return env


def render(template_path: str | Path, ctx: dict, flavour: str) -> str:
    """The report text of one template (``md`` or ``tex``)."""
    template_path = Path(template_path)
    return environment(template_path.parent, flavour).get_template(template_path.name).render(**ctx)
