"""The pipeline's plan: which files a run builds, where, and for which systems.

The Snakefile asks this module for every path and list, so the rules stay
declarative. Three tables steer it: the path table (``workflow/paths.yaml``:
every file by key, declared once), the figure table (``workflow/figures.yaml``:
each figure's inputs by path key and the systems it shows) and the systems
table (which systems exist). The run's layout puts the paper run at the
top-level paths and a named run under ``report/runs/<run>/``.
"""

from __future__ import annotations

import string
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from ..evidence.claims_file import calibration_systems, swept_systems
from ..model.frames import NPZ
from ..model.params import InputError, read_yaml_document, table_rows
from ..model.systems import System, load_systems
from .settings import PAPER_RUN, Layout, speed_tag
from .snapshots import folder as snapshot_folder

PATHS_FILE = "workflow/paths.yaml"
FIGURES_FILE = "workflow/figures.yaml"
LAYOUT_FIELDS = ("tables", "figures", "report", "derived")
WILDCARDS = ("system", "study", "chunk", "name")
FIGURE_KEYS = {"id", "file", "function", "inputs", "section", "params"}
# Optional: runs: named draws the figure in named runs only (the paper run's outputs stay as they are); paper in the
# paper run only, and only when the tracked snapshots its inputs read are in the checkout (SNAPSHOT_KEYS);
# systems: the systems it shows (ids of the systems table, or all), drawn in the systems table's order.
FIGURE_OPTIONAL = ("runs", "systems")
FIGURE_RUNS = ("all", "named", "paper")
TABLE_SUFFIXES = (".csv", NPZ)  # what a figure may read: tables, and the large intermediates (halfcar.model.frames)
SECTIONS = ("table5", "fig45", "fig6", "fig78", "fig9", "beyond", "fair")
# Tables the paper run copies from a tracked snapshot (report/snapshots/study_<name>/<file>), by path key:
# the weights study's fronts (make fronts).
FRONTS_SNAPSHOT = str(snapshot_folder("fronts"))
SNAPSHOT_KEYS = {"pareto": "pareto_v{v}.csv", "pareto_points": "points_v{v}.csv", "pareto_resolution": "resolution.csv"}


@dataclass(frozen=True)
class Figure:
    id: str
    file: str
    function: str
    inputs: tuple[str, ...]
    section: str
    params: Mapping[str, Any] = field(default_factory=dict)
    runs: str = "all"
    systems: tuple[str, ...] = ()


def load_paths(path: str | Path = PATHS_FILE) -> dict[str, str]:
    """The path table: key -> pattern, checked (each placeholder a layout field, ``v`` or a wildcard)."""
    source = str(path)
    table = read_yaml_document(path, "path table")
    if not isinstance(table, Mapping) or not table:
        raise InputError(source, "<file>", type(table).__name__, "must be a mapping of key: path")
    allowed = set(LAYOUT_FIELDS) | {"v"} | set(WILDCARDS)
    for key, pattern in table.items():
        if not isinstance(pattern, str) or not pattern:
            raise InputError(source, str(key), pattern, "must be a path")
        for _, name, _, _ in string.Formatter().parse(pattern):
            if name is not None and name not in allowed:
                raise InputError(source, str(key), pattern, f"placeholders must be among {sorted(allowed)}")
    return dict(table)


def load_figures(path: str | Path, paths: Mapping[str, str], systems: Mapping[str, System]) -> list[Figure]:
    """The figure table, checked: unknown keys, input keys (of the path table), systems or sections name the
    file, the row and the key."""
    source = str(path)
    rows = read_yaml_document(path, "figure table")
    out = []
    for where, r in table_rows(rows, source, FIGURE_KEYS, "figure rows", optional=FIGURE_OPTIONAL):
        for key in r["inputs"]:
            if key not in paths or not paths[key].endswith(TABLE_SUFFIXES):
                tables = [k for k, p in paths.items() if p.endswith(TABLE_SUFFIXES)]
                raise InputError(source, f"{where}.inputs", key, f"must be a table key of {PATHS_FILE}: {tables}")
        if r["section"] not in SECTIONS:
            raise InputError(source, f"{where}.section", r["section"], f"must be one of {list(SECTIONS)}")
        if r.get("runs", "all") not in FIGURE_RUNS:
            raise InputError(source, f"{where}.runs", r["runs"], f"must be one of {list(FIGURE_RUNS)}")
        shown = r.get("systems", [])
        if shown == "all":
            shown = list(systems)
        if not isinstance(shown, list) or any(s not in systems for s in shown):
            raise InputError(source, f"{where}.systems", r.get("systems"),
                             f"must be all or a list of system ids of the systems table: {list(systems)}")
        if not isinstance(r["id"], str) or not r["id"].isidentifier():
            raise InputError(source, f"{where}.id", r["id"], "must be a name of letters, digits and _ (rule figure_<id>)")
        out.append(Figure(r["id"], r["file"], r["function"], tuple(r["inputs"]), r["section"], dict(r["params"] or {}),
                          r.get("runs", "all"), tuple(s for s in systems if s in shown)))
    return out


class _Keep(dict):
    """Formatting leaves a placeholder it has no value for as it is: a rule's wildcard."""

    def __missing__(self, key):
        return "{" + key + "}"


class Plan:
    """Paths and lists of one run."""

    def __init__(self, config: Mapping[str, Any], figures_path: str = FIGURES_FILE, paths_path: str = PATHS_FILE):
        self.layout = Layout.of(config["run"])
        self.v = speed_tag(config["speed"])
        self.paths = load_paths(paths_path)
        self.systems: dict[str, System] = load_systems()
        named = config["run"] != PAPER_RUN
        self.has_fronts = not named and all(Path(self.snapshot_file(k)).is_file() for k in SNAPSHOT_KEYS)
        self.figures = [f for f in load_figures(figures_path, self.paths, self.systems)
                        if f.runs == "all" or (f.runs == "named" and named)
                        or (f.runs == "paper" and not named and (self.has_fronts or not set(f.inputs) & set(SNAPSHOT_KEYS)))]
        # the systems the claims read from the sweeps and the bump runs, whatever the figures show
        document = read_yaml_document(config["claims"], "claims")
        claimed = swept_systems(document)
        speed, preview, bump = list(claimed["speed"]), list(claimed["preview"]), list(claimed["bump"])
        for f in self.figures:
            if "speed_sweeps" in f.inputs:
                speed += f.systems
            if "preview_sweeps" in f.inputs:
                preview += [s for s in f.systems if self.systems[s].look_ahead]
            if "bump_histories" in f.inputs:
                bump += f.systems
        self.speed_systems = [s for s in self.systems if s in speed]
        self.preview_systems = [s for s in self.systems if s in preview]
        self.bump_systems = [s for s in self.systems if s in bump]
        # the systems the rho_R search designs (rule calibration)
        self.calibration_systems = [s for s in self.systems if s in calibration_systems(document)]

    # ------------------------------------------------------------------ paths
    def path(self, key: str, **wildcards: Any) -> str:
        """The file of path-table ``key`` in this run; placeholders without a value stay (rule wildcards)."""
        try:
            pattern = self.paths[key]
        except KeyError:
            raise KeyError(f"no path {key!r} in {PATHS_FILE}; keys are {sorted(self.paths)}") from None
        return pattern.format_map(_Keep({**{k: getattr(self.layout, k) for k in LAYOUT_FIELDS}, "v": self.v, **wildcards}))

    def members(self, key: str) -> list[str]:
        """The systems a per-system key has files for (the swept systems)."""
        return {"speed_sweeps": self.speed_systems, "preview_sweeps": self.preview_systems}[key]

    def files(self, key: str, systems: list[str] | None = None) -> list[str]:
        """The files behind ``key``: one, or one per swept system (of ``systems``, when given)."""
        if "{system}" not in self.paths[key]:
            return [self.path(key)]
        return [self.path(key, system=s) for s in self.members(key) if systems is None or s in systems]

    def study_outputs(self, kind: str, study: str) -> dict[str, str]:
        """The files rule ``study_<study>`` writes for a study of ``kind``: the path table's ``study.*`` and
        ``<kind>.*`` keys, by the name after the dot."""
        keys = [key for key in self.paths if key.split(".")[0] in ("study", kind) and "." in key]
        return {key.split(".", 1)[1]: self.path(key, study=study) for key in keys}

    def snapshot_file(self, key: str) -> str:
        """The tracked snapshot file a snapshot table key is copied from (:data:`SNAPSHOT_KEYS`)."""
        return f"{FRONTS_SNAPSHOT}/{SNAPSHOT_KEYS[key].format(v=self.v)}"

    def figure_paths(self, f: Figure) -> tuple[str, str]:
        return self.path("figure_png", name=f.file), self.path("figure_pdf", name=f.file)

    def figure_inputs(self, file: str) -> dict[str, list[str]]:
        """The input files of figure ``file``, by path key (sweeps: those of the systems it shows)."""
        f = self.figure_by_file(file)
        return {key: self.files(key, list(f.systems)) for key in f.inputs}

    def figure_by_file(self, file: str) -> Figure:
        for f in self.figures:
            if f.file == file:
                return f
        raise KeyError(file)

    def all_figures(self) -> list[str]:
        return [p for f in self.figures for p in self.figure_paths(f)]
