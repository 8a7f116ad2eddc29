"""Tables for the report: Markdown and LaTeX from one DataFrame, numbers formatted alike."""

from __future__ import annotations

import re
from typing import Iterable

import numpy as np
import pandas as pd

TEX_ESCAPES = {"&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_", "{": r"\{", "}": r"\}",
               "~": r"\textasciitilde{}", "^": r"\textasciicircum{}", "\\": r"\textbackslash{}", "<": r"\textless{}",
               ">": r"\textgreater{}", "\u00a0": "~", "\u201c": "``", "\u201d": "''"}
TEX_RE = re.compile("|".join(re.escape(k) for k in sorted(TEX_ESCAPES, key=len, reverse=True)))


def tex_escape(text) -> str:
    """``text`` with LaTeX's special characters escaped."""
    return TEX_RE.sub(lambda m: TEX_ESCAPES[m.group()], str(text))


def format_cell(value, spec: str = ".4g") -> str:
    """Whole numbers in full, other numbers (not bools) with ``spec``, anything else as text; non-finite numbers as ``-``."""
    if isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_)):
        return str(int(value))  # counts: 1000 cars, not 1e+03
    if isinstance(value, (float, np.floating)):
        return format(float(value), spec) if np.isfinite(float(value)) else "-"
    return str(value)


def markdown_table(df: pd.DataFrame, columns: Iterable[str] | None = None, spec: str = ".4g", headers: dict | None = None) -> str:
    """A GitHub-flavoured Markdown table of ``columns`` of a DataFrame, headers renamed by ``headers``."""
    cols = list(columns or df.columns)
    headers = headers or {}
    lines = ["| " + " | ".join(headers.get(c, c) for c in cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
    for _, row in df.iterrows():
        lines.append("| " + " | ".join(format_cell(row[c], spec).replace("|", "/") for c in cols) + " |")
    return "\n".join(lines)
