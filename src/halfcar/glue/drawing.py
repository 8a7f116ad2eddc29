"""The figure jobs: the figures of the figure table (workflow/figures.yaml), drawn by ``workflow/scripts/figure.py``.

A figure job starts a Python with matplotlib and pandas (about a second) to draw figures of a few tenths of a second.
With ``fanout: grouped`` one job draws every figure whose tables come from the same rules (the figures of the nominal
tables, of the sweeps, ...): a target such as ``figures/fig6_rsd_vs_speed.png`` still builds only the jobs it reads
from, and draws its neighbours. With ``fanout: per_system`` (a cluster) each figure is a job of its own. A job's params
are its figures' rows with the run settings their titles name; its inputs, each row's tables by ``<id>__<path key>``.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

# (Figure: a row of the figure table, halfcar.glue.dag.Figure, named in annotations only. A figure job imports this
# module and not the pipeline's plan, whose imports would cost it a fifth of a second and rerun it on their edits.)

# The run settings a figure's title may name ("{speed:g}", ...), with the Monte Carlo's confidence level.
TITLE_SETTINGS = ("speed", "preview_time", "bump_speed", "bump_preview_time", "bump_duration", "band_hz")
SEPARATOR = "__"  # between a figure's id and a path key in a figure job's input and output names


@dataclass(frozen=True)
class FigureJob:
    """One figure rule: its name and the figures it draws (in figure-table order)."""

    name: str
    figures: tuple[Figure, ...]


def figure_settings(config: Mapping[str, Any]) -> dict:
    """The run settings of ``config`` that a figure's title may name (speeds in m/s, times in s, the band in Hz)."""
    return {**{key: config[key] for key in TITLE_SETTINGS}, "confidence": config["monte_carlo"]["confidence"]}


def figure_params(figure: Figure, settings: Mapping[str, Any]) -> dict:
    """A figure's part of its job's params: its row of the figure table, and the run settings its titles may name."""
    return {"id": figure.id, "function": figure.function, "tables": list(figure.inputs), "systems": list(figure.systems),
            "params": dict(figure.params), "settings": dict(settings)}


def figure_jobs(figures: Sequence[Figure], input_files: Callable[[Figure], list[str]],
                producer: Callable[[str], str | None], grouped: bool) -> list[FigureJob]:
    """The figure rules: with ``grouped``, one per set of rules the figures' input files come from (``producer``: the
    rule that writes a file, ``None`` for a tracked file no rule writes), named ``figures_<rules>``; otherwise one per
    figure, ``figure_<id>``."""
    if not grouped:
        return [FigureJob(f"figure_{f.id}", (f,)) for f in figures]
    groups: dict[tuple[str, ...], list[Figure]] = {}
    for f in figures:
        rules = tuple(sorted({rule for rule in map(producer, input_files(f)) if rule is not None}))
        groups.setdefault(rules, []).append(f)
    return [FigureJob("_".join(("figures",) + rules), tuple(members)) for rules, members in groups.items()]


def draw(figure: Mapping[str, Any], inputs, outputs, log: logging.Logger) -> None:
    """Draw one figure of a figure job (``figure``: :func:`figure_params`) from its input tables (``inputs``:
    ``<id>__<path key>`` -> files) to its PNG and PDF (``outputs``: ``<id>__png``, ``<id>__pdf``)."""
    from ..presentation.figures import draw_figure
    from .io import read_tables, save_figure

    name = figure["id"] + SEPARATOR
    tables = {key: read_tables(inputs[name + key]) for key in figure["tables"]}
    paths = [outputs[name + "png"], outputs[name + "pdf"]]
    save_figure(draw_figure(figure["function"], tables, figure["systems"], figure["params"], figure["settings"]), paths)
    log.info("wrote %s", paths)
