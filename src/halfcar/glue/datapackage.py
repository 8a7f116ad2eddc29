"""The data dictionary of ``report/tables/``: a Frictionless Data Package descriptor from ``workflow/tables.yaml``.

Every CSV in the folder must be described there, and every one of its columns (with a type, a unit, or ``-``
for a dimensionless number or a word, and a meaning): a table or column the dictionary does not know is an
error, so a new output cannot go undescribed.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path
from typing import Any, Mapping

from ..model.criteria import CRITERIA
from ..model.params import InputError, read_yaml_document

FIELD_KEYS = ("type", "unit", "description")
TYPES = ("string", "number", "integer", "boolean")


def _expand(columns: Mapping[str, Any]) -> dict[str, dict]:
    """``{c}`` names for each criterion."""
    out = {}
    for name, spec in (columns or {}).items():
        for expanded in ([name.replace("{c}", c) for c in CRITERIA] if "{c}" in name else [name]):
            out[expanded] = dict(spec)
    return out


def load_dictionary(path: str | Path) -> tuple[dict[str, dict], dict[str, dict]]:
    """The shared column definitions and the tables of the dictionary file, checked."""
    source = str(path)
    data = read_yaml_document(path, "data dictionary")
    shared = _expand(data.get("columns"))
    tables = {}
    for name, table in (data.get("tables") or {}).items():
        tables[name] = {"description": table.get("description", ""), "columns": _expand(table.get("columns"))}
    for where, spec in [(f"columns.{k}", v) for k, v in shared.items()] + \
            [(f"tables.{t}.columns.{k}", v) for t, table in tables.items() for k, v in table["columns"].items()]:
        for key in FIELD_KEYS:
            if key not in spec:
                raise InputError(source, f"{where}.{key}", "<missing>", "every column gives a type, a unit ('-' if none) and a description")
        if spec["type"] not in TYPES:
            raise InputError(source, f"{where}.type", spec["type"], f"must be one of {list(TYPES)}")
    return shared, tables


def header(path: Path) -> list[str]:
    with open(path, newline="") as fh:
        return next(csv.reader(fh), [])


def descriptor(folder: str | Path, dictionary: str | Path, name: str = "halfcar-preview-tables") -> dict:
    """The Data Package describing every CSV of ``folder`` (paths relative to it)."""
    folder = Path(folder)
    shared, tables = load_dictionary(dictionary)
    resources = []
    for csv_path in sorted(folder.glob("*.csv")):
        file = csv_path.name
        name = next((n for n in tables if re.fullmatch(re.escape(n).replace(r"\{v\}", r"[0-9.]+"), file)), None)
        if name is None:
            raise InputError(str(dictionary), f"tables.{file}", "<missing>", f"{folder / file} is not described in the data dictionary")
        table = tables[name]
        fields = []
        for column in header(csv_path):
            spec = table["columns"].get(column) or shared.get(column)
            if spec is None:
                raise InputError(str(dictionary), f"tables.{file}.columns.{column}", "<missing>",
                                 f"column {column} of {file} is not described in the data dictionary")
            fields.append({"name": column, "type": spec["type"], "unit": spec["unit"], "description": spec["description"]})
        resources.append({"name": re.sub(r"[^a-z0-9_.-]", "-", csv_path.stem.lower()), "path": file, "profile": "tabular-data-resource",
                          "format": "csv", "mediatype": "text/csv", "encoding": "utf-8", "description": table["description"],
                          "schema": {"fields": fields, "missingValues": [""]}})
    return {"name": name, "profile": "tabular-data-package", "resources": resources}
