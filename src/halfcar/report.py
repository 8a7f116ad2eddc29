"""Render the replication report (Markdown and LaTeX) from generated files.

The templates live in ``report/templates``; every number they show comes from
a table the pipeline wrote, passed in through :func:`load_context`. The LaTeX
templates use ``<< >>`` for values and ``<% %>`` for blocks so that TeX braces
need no escaping.
"""

from __future__ import annotations

import json
import platform
import re
from importlib import metadata
from pathlib import Path
from typing import Iterable

import jinja2
import numpy as np
import pandas as pd

from .claims import verdict_counts
from .frequency import CRITERIA
from .io import format_cell, markdown_table
from .systems import get

KEY_PACKAGES = ("numpy", "scipy", "pandas", "matplotlib", "snakemake", "jinja2", "PyYAML", "jsonschema")
TEX_ESCAPES = {"&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_", "{": r"\{", "}": r"\}",
               "~": r"\textasciitilde{}", "^": r"\textasciicircum{}", "\\": r"\textbackslash{}", "<": r"\textless{}",
               ">": r"\textgreater{}"}
TEX_RE = re.compile("|".join(re.escape(k) for k in sorted(TEX_ESCAPES, key=len, reverse=True)))


def tex_escape(text) -> str:
    return TEX_RE.sub(lambda m: TEX_ESCAPES[m.group()], str(text))


def fmt(value, spec: str = ".4g") -> str:
    if isinstance(value, str):
        return value
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "-"
    return format(float(value), spec)


def tex_table(df: pd.DataFrame, columns: Iterable[str] | None = None, spec: str = ".4g", headers: dict | None = None,
              widths: dict | None = None, size: str = r"\small") -> str:
    """A longtable; columns listed in ``widths`` wrap at the given width."""
    cols = list(columns or df.columns)
    headers = headers or {}
    widths = widths or {}
    colspec = "".join(f"p{{{widths[c]}}}" if c in widths else "l" for c in cols)
    head = " & ".join(r"\textbf{" + tex_escape(headers.get(c, c)) + "}" for c in cols) + r" \\"
    lines = [size, r"\begin{longtable}{" + colspec + "}", r"\toprule", head, r"\midrule", r"\endhead"]
    for _, row in df.iterrows():
        lines.append(" & ".join(tex_escape(format_cell(row[c], spec)) for c in cols) + r" \\")
    lines += [r"\bottomrule", r"\end{longtable}", r"\normalsize"]
    return "\n".join(lines)


def versions() -> dict:
    out = {"python": platform.python_version()}
    for pkg in KEY_PACKAGES:
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def load_context(paths: dict, settings: dict) -> dict:
    """Everything the templates show, read from the generated files in ``paths``."""
    read = {k: pd.read_csv(v) for k, v in paths.items() if str(v).endswith(".csv")}
    rms = read["rms"]
    ledger = read["claims"]
    t5 = read["table5_compare"]
    t4 = read["table4_compare"]
    label = lambda s: get(s).label  # noqa: E731
    rms = rms.assign(label=rms.system.map(label))
    checks = read["design_checks"].assign(label=lambda d: d.system.map(label))
    bench = {}
    for key in ("bench_engine", "bench_pipeline", "bench_sweeps"):
        p = paths.get(key)
        if p and Path(p).is_file():
            bench[key] = json.loads(Path(p).read_text())
    peaks = read["bump_peaks"].assign(label=lambda d: d.system.map(label))
    integrator = read["bump_integrator"]
    cross = read["cross_check"]
    register = read["ambiguities"]
    search = read["rho_search"]
    by_mode = {m: rms[rms["mode"] == m] for m in ("paper", "exact")}
    shift = _largest_mode_shift(rms)
    counts = verdict_counts(ledger)
    modal_ok = int((t4[["wn_err_pct", "zeta_err_pct"]].abs() <= 2.0).all(axis=1).sum())
    return {
        "settings": settings,
        "rms": rms,
        "rms_by_mode": by_mode,
        "ledger": ledger,
        "counts": counts,
        "n_claims": len(ledger),
        "t4": t4,
        "t5": t5,
        "modal_ok": modal_ok,
        "t5_max_err_non_hpa": float(t5[t5.criterion != "HPA"].err_pct.abs().max()),
        "t5_hpa": t5[t5.criterion == "HPA"].iloc[0],
        "hpa_readings": read["hpa_readings"],
        "checks": checks,
        "max_residual": float(checks.riccati_residual.max()),
        "max_real": float(checks.max_real_closed_loop.max()),
        "peaks": peaks,
        "integrator_max": float(integrator.max_abs_diff_rel.max()),
        "integrator_dt": float(integrator.dt_s.iloc[0]),
        "cross": cross,
        "cross_max": float(cross.wide_vs_lyapunov_rel.abs().max()),
        "register": register,
        "search": search,
        "bench": bench,
        "versions": versions(),
        "label": label,
        "shift": shift,
        "claims_for": lambda *prefixes: ledger[ledger.id.str.startswith(tuple(prefixes))],
    }


def _largest_mode_shift(rms: pd.DataFrame) -> dict:
    """The system and criterion whose improvement over passive drops most from paper to exact mode."""
    paper = rms[rms["mode"] == "paper"].set_index("system")
    exact = rms[rms["mode"] == "exact"].set_index("system")
    best = None
    for sid in paper.index:
        for c in CRITERIA:
            drop = paper.loc[sid, f"{c}_impr_pct"] - exact.loc[sid, f"{c}_impr_pct"]
            if best is None or drop > best["drop"]:
                best = {"system": get(sid).label, "criterion": c, "paper": paper.loc[sid, f"{c}_impr_pct"],
                        "exact": exact.loc[sid, f"{c}_impr_pct"], "drop": drop}
    return best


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
        env.globals["table"] = markdown_table
    env.filters["f"] = fmt
    return env


def render(template_path: str | Path, context: dict, flavour: str) -> str:
    template_path = Path(template_path)
    env = environment(template_path.parent, flavour)
    return env.get_template(template_path.name).render(**context)
