"""Glue shared by the Snakemake rule scripts (kept out of the science modules).

A rule script calls :func:`job` with the ``snakemake`` object and a function
of it; the function's log lines and any exception go to the rule's log file,
and the exception is re-raised so Snakemake removes the job's outputs.
"""

from __future__ import annotations

import json
import logging
import sys
import time
from pathlib import Path
from typing import Callable

from .params import load_road, load_vehicle, load_weights
from .readings import Readings

# The science modules (scipy, pandas) load inside the helpers that need them,
# so a figure job does not import what only the computing jobs use.


def job(snakemake, body: Callable[[object, logging.Logger], None]) -> None:
    log_path = Path(snakemake.log[0])
    log_path.parent.mkdir(parents=True, exist_ok=True)
    logger = logging.getLogger(f"halfcar.{snakemake.rule}")
    logger.handlers.clear()
    handler = logging.FileHandler(log_path, mode="w")
    handler.setFormatter(logging.Formatter("%(levelname)s %(message)s"))
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    start = time.perf_counter()
    try:
        body(snakemake, logger)
    except Exception as exc:
        logger.error("%s: %s", type(exc).__name__, exc)
        print(f"halfcar: rule {snakemake.rule} failed: {type(exc).__name__}: {exc}", file=sys.stderr)
        raise
    finally:
        logger.info("elapsed %.3f s", time.perf_counter() - start)
        handler.close()


def grid(params):
    """The frequency grid (rad/s) of the rule's ``band_hz`` and ``n_freq`` params."""
    from .frequency import frequency_grid

    return frequency_grid(params.band_hz, params.n_freq)


def readings(params) -> Readings:
    return Readings.from_mapping(params.readings, "config")


def vehicle_road(inputs):
    return load_vehicle(inputs.vehicle), load_road(inputs.road)


def weights(inputs):
    return load_weights(inputs.weights)


def load_design(path: str | Path):
    """A :class:`halfcar.synthesis.Design` written by the synthesis stage."""
    from .synthesis import design_from_dict

    return design_from_dict(json.loads(Path(path).read_text()))
