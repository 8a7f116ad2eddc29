"""The figure jobs: one figure of the figure table (workflow/figures.yaml) a job, drawn in the Snakemake process.

A job start costs 0.5-0.7 s of Python and imports and a figure 0.1-0.5 s of drawing, so figure jobs with a
process each made the figures half the CPU time of a rebuild, and jobs of several figures made a one-figure
target draw its neighbours. The figure rules' ``run:`` blocks call :func:`draw_in_process` instead: in the local
profile Snakemake runs them in its own threads (``force-use-threads``), matplotlib is imported once, and a figure
job costs its drawing. One figure is drawn at a time (a lock, and the profile's ``drawing`` resource, so that a
waiting figure does not hold a core): matplotlib's text and font caches are not meant for threads.
"""

from __future__ import annotations

import logging
import threading
from typing import Any, Mapping

from .dag import Figure
from .job import job_in_process

DRAWING = threading.Lock()
# The run settings a figure's title may name ("{speed:g}", ...), with the Monte Carlo's confidence level.
TITLE_SETTINGS = ("speed", "preview_time", "bump_speed", "bump_preview_time", "bump_duration", "band_hz")


def figure_settings(config: Mapping[str, Any]) -> dict:
    return {**{key: config[key] for key in TITLE_SETTINGS}, "confidence": config["monte_carlo"]["confidence"]}


def figure_params(figure: Figure, settings: Mapping[str, Any]) -> dict:
    """A figure job's params: its row of the figure table, and the run settings its titles may name."""
    return {"function": figure.function, "tables": list(figure.inputs), "systems": list(figure.systems),
            "params": dict(figure.params), "settings": dict(settings)}


def draw(sm, log: logging.Logger) -> None:
    """Draw one figure from its input tables (``sm.input``: ``<path key>`` -> files) to its PNG and PDF."""
    from ..presentation.figures import draw_figure
    from .io import read_tables, save_figure

    f = sm.params.figure
    tables = {key: read_tables(sm.input[key]) for key in f["tables"]}
    paths = [sm.output["png"], sm.output["pdf"]]
    with DRAWING:
        save_figure(draw_figure(f["function"], tables, f["systems"], f["params"], f["settings"]), paths)
    log.info("wrote %s", paths)


def draw_in_process(rule: str, input, output, params, log, wildcards) -> None:
    """A figure rule's ``run:`` block."""
    job_in_process(rule, input, output, params, log, wildcards, draw)
