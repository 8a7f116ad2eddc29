"""The figure jobs: one figure of the figure table (workflow/figures.yaml) a job, drawn by ``workflow/scripts/figure.py``.

A figure job's params are its row of the figure table and the run settings its titles may name, so that an
edit of one row reruns that figure only; its inputs are the tables the row names (:meth:`halfcar.glue.dag.Plan.figure_inputs`).
"""

from __future__ import annotations

import logging
from typing import Any, Mapping

from .dag import Figure

# The run settings a figure's title may name ("{speed:g}", ...), with the Monte Carlo's confidence level.
TITLE_SETTINGS = ("speed", "preview_time", "bump_speed", "bump_preview_time", "bump_duration", "band_hz")


def figure_settings(config: Mapping[str, Any]) -> dict:
    """The run settings of ``config`` that a figure's title may name (speeds in m/s, times in s, the band in Hz)."""
    return {**{key: config[key] for key in TITLE_SETTINGS}, "confidence": config["monte_carlo"]["confidence"]}


def figure_params(figure: Figure, settings: Mapping[str, Any]) -> dict:
    """A figure job's params: its row of the figure table, and the run settings its titles may name."""
    return {"function": figure.function, "tables": list(figure.inputs), "systems": list(figure.systems),
            "params": dict(figure.params), "settings": dict(settings)}


def draw(inputs, params, outputs, log: logging.Logger) -> None:
    """Draw one figure (``params.figure``, :func:`figure_params`) from its input tables (``inputs``: path key ->
    files) to its PNG and PDF (``outputs.png``, ``outputs.pdf``)."""
    from ..presentation.figures import draw_figure
    from .io import read_tables, save_figure

    f = params.figure
    tables = {key: read_tables(inputs[key]) for key in f["tables"]}
    paths = [outputs.png, outputs.pdf]
    save_figure(draw_figure(f["function"], tables, f["systems"], f["params"], f["settings"]), paths)
    log.info("wrote %s", paths)
