"""Deterministic, atomic output files.

Every product is written to a temporary file beside its target and renamed
into place, so an interrupted job never leaves a half-written table or figure;
tables use a fixed float format (CSV, by pandas) or full precision (the large
intermediates, ``.npz``), and neither tables nor figures carry timestamps, so
the same inputs give the same bytes.
"""

from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator, Mapping

import numpy as np

from ..model.frames import NPZ, read_table

FLOAT_FORMAT = "%.10g"


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path in the target's folder; rename it to ``path`` on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        os.chmod(tmp_path, 0o644)
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_text(path: str | Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def check_finite(path: str | Path, df, allow_missing: bool = False) -> None:
    """Refuse NaN or infinity in ``df``'s numbers (with ``allow_missing``, NaN is allowed: an empty cell, a value that
    does not exist, such as the results of a car whose evaluation failed)."""
    numeric = df.select_dtypes(include=[np.number])
    values = numeric.to_numpy(dtype=float)
    if allow_missing:
        values = values[~np.isnan(values)]
    if numeric.size and not np.all(np.isfinite(values)):
        bad = numeric.columns[~np.all(np.isfinite(numeric.to_numpy(dtype=float)), axis=0)].tolist()
        raise ValueError(f"{path}: refusing to write non-finite values in columns {bad}")


def write_csv(path: str | Path, df, allow_missing: bool = False) -> None:
    """Write a DataFrame as CSV with a fixed float format; refuses NaN or infinity (see :func:`check_finite`)."""
    check_finite(path, df, allow_missing)
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")


def write_npz(path: str | Path, df) -> None:
    """Write a DataFrame as an ``.npz`` of one array per column, in order, at full precision (text columns as NumPy
    strings, no pickles); refuses NaN or infinity. Read it with :func:`halfcar.model.frames.read_table`."""
    check_finite(path, df)
    columns = {str(c): df[c].to_numpy() for c in df.columns}
    with atomic_path(path) as tmp:
        np.savez(tmp, allow_pickle=False, **{c: v.astype(str) if v.dtype == object else v for c, v in columns.items()})


def write_table(path: str | Path, df, allow_missing: bool = False) -> None:
    """Write a DataFrame in the format its path names: ``.npz`` (:func:`write_npz`) or CSV (:func:`write_csv`)."""
    if Path(path).suffix == NPZ:
        write_npz(path, df)
    else:
        write_csv(path, df, allow_missing)


def write_tables(outputs, tables: Mapping[str, Any], markdown: Mapping[str, Any] | None = None,
                 allow_missing: tuple[str, ...] = ()) -> None:
    """A job's tables as its rule names them: each of ``tables`` (DataFrames by name) to the output of the same name,
    CSV or ``.npz`` as its path says (the names in ``allow_missing`` may hold empty cells, see :func:`check_finite`),
    and for each ``output: table`` or ``output: (table, columns)`` of ``markdown`` that table (those columns) as
    Markdown."""
    from ..presentation.tables import markdown_table

    for key, table in tables.items():
        write_table(outputs[key], table, allow_missing=key in allow_missing)
    for key, spec in (markdown or {}).items():
        name, columns = (spec, None) if isinstance(spec, str) else spec
        table = tables[name] if columns is None else tables[name][list(columns)]
        write_text(outputs[key], markdown_table(table) + "\n")


def jsonable(obj: Any) -> Any:
    """Plain JSON types for nested dicts, lists, arrays and numbers (refuses non-finite numbers)."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, (np.floating, float)):
        value = float(obj)
        if not np.isfinite(value):
            raise ValueError(f"non-finite value {value} in JSON output")
        return value
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (np.bool_,)):
        return bool(obj)
    if isinstance(obj, complex):
        return {"re": obj.real, "im": obj.imag}
    return obj


def write_json(path: str | Path, data: Any) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(jsonable(data), indent=1, sort_keys=True) + "\n")


def read_tables(paths: list[str | Path]):
    """The tables at ``paths`` (CSV or ``.npz``) as one DataFrame (rows in path order)."""
    import pandas as pd

    frames = [read_table(p) for p in paths]
    return frames[0] if len(frames) == 1 else pd.concat(frames, ignore_index=True)


def save_figure(fig, paths: list[str | Path]) -> None:
    """Save a matplotlib figure to each path (PNG/PDF) without timestamps or tool versions."""
    for path in paths:
        path = Path(path)
        fmt = path.suffix.lstrip(".")
        metadata = {"png": {"Software": None}, "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}}.get(fmt, {})
        with atomic_path(path) as tmp:
            # PNG at zlib level 1: a quarter of the drawing time saved, files within 2 % of level 6's size
            extra = {"pil_kwargs": {"compress_level": 1}} if fmt == "png" else {}
            fig.savefig(tmp, format=fmt, metadata=metadata, dpi=150, **extra)
