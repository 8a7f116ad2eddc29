"""How figures draw each system: its colour and line style (``styles.yaml`` beside this module).

Presentation only: the systems table (:mod:`halfcar.model.systems`) says what a system is, this table how it looks,
so a colour edit reruns the figures and the report and no computation. A system without a row is drawn in
grey, dashed, so a new system row needs no style to be drawn.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from ..model.params import InputError, read_yaml_document, table_rows

STYLES_FILE = "styles.yaml"
LINESTYLES = ("-", "--", "-.", ":")
HEX_DIGITS = set("0123456789abcdefABCDEF")


@dataclass(frozen=True)
class Style:
    """``colour``: "#rrggbb"; ``linestyle``: a matplotlib line style of LINESTYLES."""

    colour: str
    linestyle: str


UNSTYLED = Style("#7f7f7f", "--")


def default_path() -> Path:
    return Path(str(resources.files("halfcar.presentation").joinpath(STYLES_FILE)))


def parse_styles(rows: Any, source: str) -> dict[str, Style]:
    """The style rows, checked; an :class:`InputError` names the file, the row and the key."""
    out = {}
    for where, row in table_rows(rows, source, ("id", "colour", "linestyle"), "style rows"):
        colour = row["colour"]
        if not (isinstance(colour, str) and len(colour) == 7 and colour[0] == "#" and set(colour[1:]) <= HEX_DIGITS):
            raise InputError(source, f"{where}.colour", colour, "must be a colour like '#1f77b4'")
        if row["linestyle"] not in LINESTYLES:
            raise InputError(source, f"{where}.linestyle", row["linestyle"], f"must be one of {list(LINESTYLES)}")
        out[row["id"]] = Style(colour, row["linestyle"])
    return out


@lru_cache(maxsize=4)
def _load(path: str) -> Mapping[str, Style]:
    return parse_styles(read_yaml_document(path, "style table"), path)


def load_styles(path: str | Path | None = None) -> dict[str, Style]:
    """The style table at ``path`` (default: the package's), checked."""
    return dict(_load(str(path or default_path())))


def style(system_id: str) -> Style:
    """How figures draw ``system_id`` (grey, dashed without a row)."""
    return _load(str(default_path())).get(system_id, UNSTYLED)
