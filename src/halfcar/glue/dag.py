"""The pipeline's plan: which files a run builds, where, and for which systems.

The Snakefile asks this module for every path and list, so the rules stay
declarative: the systems table (which systems, which sweeps), the figure
table (``workflow/figures.yaml``) and the run's layout (the paper run at the
top-level paths, a named run under ``report/runs/<run>/``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from ..evidence.claims_file import swept_systems
from ..params import InputError, read_yaml_document, table_rows
from ..systems import System, load_systems, with_tag
from .settings import PAPER_RUN, Layout, speed_tag

FIGURE_KEYS = {"id", "file", "function", "inputs", "section", "params"}
# Optional: runs: named draws the figure in named runs only (the paper run's outputs stay as they are); paper in the
# paper run only, and only when the tracked snapshots its data keys read are in the checkout (SNAPSHOT_KEYS).
FIGURE_RUNS = ("all", "named", "paper")
DATA_KEYS = ("passive_psd", "psd_nominal", "rms", "speed_sweeps", "preview_sweeps", "bump_histories", "pade_order",
             "monte_carlo", "actuator_cost", "road_psd", "road", "pareto", "pareto_points")
SECTIONS = ("table5", "fig45", "fig6", "fig78", "fig9", "beyond", "fair")
# Data keys copied into the paper run's tables from a tracked snapshot (report/snapshots/study_<name>/<file>):
# the weights study's fronts (make fronts).
FRONTS_SNAPSHOT = "report/snapshots/study_fronts"
SNAPSHOT_KEYS = {"pareto": "pareto_v{v}.csv", "pareto_points": "points_v{v}.csv"}


@dataclass(frozen=True)
class Figure:
    id: str
    file: str
    function: str
    inputs: tuple[str, ...]
    section: str
    params: Mapping[str, Any] = field(default_factory=dict)
    runs: str = "all"


def load_figures(path: str | Path) -> list[Figure]:
    """The figure table, checked (unknown keys, data keys or sections name the file, the row and the key)."""
    source = str(path)
    rows = read_yaml_document(path, "figure table")
    out = []
    for where, r in table_rows(rows, source, FIGURE_KEYS, "figure rows", optional=("runs",)):
        for key in r["inputs"]:
            if key not in DATA_KEYS:
                raise InputError(source, f"{where}.inputs", key, f"must be one of {list(DATA_KEYS)}")
        if r["section"] not in SECTIONS:
            raise InputError(source, f"{where}.section", r["section"], f"must be one of {list(SECTIONS)}")
        if r.get("runs", "all") not in FIGURE_RUNS:
            raise InputError(source, f"{where}.runs", r["runs"], f"must be one of {list(FIGURE_RUNS)}")
        out.append(Figure(r["id"], r["file"], r["function"], tuple(r["inputs"]), r["section"], dict(r["params"] or {}),
                          r.get("runs", "all")))
    return out


class Plan:
    """Paths and lists of one run."""

    def __init__(self, config: Mapping[str, Any], figures_path: str = "workflow/figures.yaml"):
        self.layout = Layout.of(config["run"])
        self.v = speed_tag(config["speed"])
        self.systems: dict[str, System] = load_systems()
        named = config["run"] != PAPER_RUN
        self.has_fronts = not named and all(Path(self.snapshot_file(k)).is_file() for k in SNAPSHOT_KEYS)
        self.figures = [f for f in load_figures(figures_path) if f.runs == "all" or (f.runs == "named" and named)
                        or (f.runs == "paper" and not named and (self.has_fronts or not set(f.inputs) & set(SNAPSHOT_KEYS)))]
        self.figure_systems = {f.id: list(self.systems) if f.params.get("systems") == "all"
                               else [s.id for s in with_tag(f.id, self.systems)] for f in self.figures}
        # the systems the claims read from the sweeps, whatever the figures show
        self.claim_sweeps = swept_systems(read_yaml_document(config["claims"], "claims"))
        speed, preview = list(self.claim_sweeps["speed"]), list(self.claim_sweeps["preview"])
        for f in self.figures:
            if "speed_sweeps" in f.inputs:
                speed += self.figure_systems[f.id]
            if "preview_sweeps" in f.inputs:
                preview += [s for s in self.figure_systems[f.id] if self.systems[s].look_ahead]
        self.speed_systems = [s for s in self.systems if s in speed]
        self.preview_systems = [s for s in self.systems if s in preview]
        self.bump_systems = [s.id for s in self.systems.values() if {"fig9", "fig9_table"} & set(s.figures)]

    # ------------------------------------------------------------------ paths
    def table(self, name: str) -> str:
        return f"{self.layout.tables}/{name}"

    def derived(self, name: str) -> str:
        return f"{self.layout.derived}/{name}"

    def speed_sweep(self, system: str) -> str:
        return self.derived(f"sweeps/speed_{system}.csv")

    def preview_sweep(self, system: str) -> str:
        return self.derived(f"sweeps/preview_{system}.csv")

    def snapshot_file(self, key: str) -> str:
        """The tracked snapshot file a snapshot data key is copied from (:data:`SNAPSHOT_KEYS`)."""
        return f"{FRONTS_SNAPSHOT}/{SNAPSHOT_KEYS[key].format(v=self.v)}"

    def figure_paths(self, f: Figure) -> tuple[str, str]:
        return f"{self.layout.figures}/{f.file}.png", f"{self.layout.figures}/{f.file}.pdf"

    def data(self, key: str, figure: Figure | None = None) -> list[str]:
        """The files behind a data key (for sweeps: those of the figure's systems)."""
        members = self.figure_systems[figure.id] if figure is not None else list(self.systems)
        if key == "speed_sweeps":
            return [self.speed_sweep(s) for s in members if s in self.speed_systems]
        if key == "preview_sweeps":
            return [self.preview_sweep(s) for s in members if s in self.preview_systems]
        return [{"passive_psd": self.derived("spectra/passive_psd.csv"),
                 "psd_nominal": self.derived(f"spectra/psd_v{self.v}.csv"),
                 "rms": self.table(f"rms_v{self.v}.csv"),
                 "bump_histories": self.derived("sim/bump_histories.csv"),
                 "pade_order": self.table(f"pade_order_v{self.v}.csv"),
                 "monte_carlo": self.table(f"monte_carlo_v{self.v}.csv"),
                 "actuator_cost": self.table(f"actuator_cost_v{self.v}.csv"),
                 "road_psd": self.derived("spectra/road_psd.csv"),
                 "road": self.table("road.csv"),
                 "pareto": self.table(f"pareto_v{self.v}.csv"),
                 "pareto_points": self.table(f"pareto_points_v{self.v}.csv")}[key]]

    def figure_by_file(self, file: str) -> Figure:
        for f in self.figures:
            if f.file == file:
                return f
        raise KeyError(file)

    def all_figures(self) -> list[str]:
        return [p for f in self.figures for p in self.figure_paths(f)]
