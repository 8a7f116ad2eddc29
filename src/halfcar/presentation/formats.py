"""Number formats and the provenance block the reports share (every report of the package formats alike)."""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np
import pandas as pd

from .document import Column, Table


def labeller(systems: Mapping[str, Any]):
    """``sid -> label``: the systems table's label of a system id, the id itself for one the table lacks."""
    return lambda sid: systems[sid].label if sid in systems else sid


def sig(x: Any, digits: int = 3) -> str:
    """``x`` to ``digits`` significant digits, without an exponent for everyday magnitudes (markup)."""
    try:
        x = float(x)
    except (TypeError, ValueError):
        return str(x)
    if not np.isfinite(x):
        return "–"
    if x == 0:
        return "0"
    if 1e-4 <= abs(x) < 1e6:
        decimals = max(0, digits - 1 - int(math.floor(math.log10(abs(x)))))
        return f"{x:.{decimals}f}"
    mantissa, exponent = f"{x:.{digits - 1}e}".split("e")
    return f"${mantissa} \\times 10^{{{int(exponent)}}}$"


def pct(x: Any, decimals: int = 1, sign: bool = True) -> str:
    """``+12.3 %``."""
    x = float(x)
    if not np.isfinite(x):
        return "–"
    return f"{x:{'+' if sign else ''}.{decimals}f}\u00a0%"  # a no-break space: the number keeps its unit


def provenance_tables(record: Mapping[str, Any]) -> dict:
    files = pd.DataFrame([{"key": k, "path": f"`{v['path']}`", "sha": f"`{v['sha256'][:16]}…`"} for k, v in record["data_files"].items()])
    settings = "; ".join(f"`{k}` = {v}" for k, v in record["settings"].items() if k != "readings") + \
        "; readings: " + (", ".join(f"`{k}` = {v}" for k, v in record["settings"].get("readings", {}).items()) or "the defaults")
    versions = ", ".join(f"{k} {v}" for k, v in record["versions"].items())
    return {"files": Table(files, (Column("key", "data file"), Column("path", "path"), Column("sha", "SHA-256 (first 16 hex digits)")),
                           size="footnotesize"),
            "settings": settings, "versions": versions, "commit": record["git"].get("commit") or "(not a git checkout)",
            "dirty": bool(record["git"].get("dirty"))}
