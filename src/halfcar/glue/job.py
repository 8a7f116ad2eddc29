"""The job wrapper of the rule scripts, and the helpers they share.

A rule script calls :func:`job` with the ``snakemake`` object and a function
of it. The wrapper first checks that the job runs the checkout's own
``src/halfcar`` (another copy, say a non-editable install, would make an edit
of the code rerun a job that then computes with the old code); the function's
log lines and any exception go to the rule's log file, and the job fails so
Snakemake removes its outputs: bad input with one message, a bug with its
traceback. :func:`progress` gives a long job a logger whose lines are also
shown live on stderr.
"""

from __future__ import annotations

import logging
import sys
import time
from pathlib import Path
from typing import Callable

from . import INTERRUPTED


class WrongCheckout(RuntimeError):
    """The job would import a halfcar other than the checkout's."""


def check_checkout(root: str | Path | None = None) -> Path:
    """The imported package must be ``<root>/src/halfcar`` (``root``: the working directory)."""
    import halfcar

    expected = (Path(root or Path.cwd()) / "src" / "halfcar").resolve()
    actual = Path(halfcar.__file__).resolve().parent
    if actual != expected:
        raise WrongCheckout(
            f"this job would run the halfcar package at {actual}, not the checkout's {expected}; the pipeline puts the "
            "checkout's src/ first on PYTHONPATH: run snakemake from the project folder (or `pip install -e .`), "
            "or remove the other install (`pip uninstall halfcar`)")
    return actual


PROGRESS = "progress"


def progress(log: logging.Logger) -> logging.Logger:
    """The logger a long job reports its progress on: each line goes to the job's log file and, as it happens,
    to stderr, which Snakemake shows between its own progress lines (``halfcar [study_chunk chunk=3]: car 7 of 50``).
    Use it every few seconds, not per inner step; other ``log`` lines stay in the log file only."""
    return log.getChild(PROGRESS)


def _label(snakemake) -> str:
    wildcards = getattr(snakemake, "wildcards", None)
    items = dict(wildcards.items()) if wildcards is not None and hasattr(wildcards, "items") else {}
    return " ".join([snakemake.rule] + [f"{k}={v}" for k, v in items.items()])


def job(snakemake, body: Callable[[object, logging.Logger], None]) -> None:
    """Run a rule script's ``body(snakemake, logger)`` with the checkout guard, a log file and timing.

    Bad input (an :class:`halfcar.model.params.InputError`, say weights with no LQR
    solution found by the preflight) is one message on stderr and exit status 1,
    without a traceback: the message names the file, the key and the value.
    Any other exception is a bug: its traceback is kept (in the log and on stderr).
    Snakemake removes the outputs of a failed job either way. Ctrl-C ends the job with exit status 130 and no
    traceback (its log says it was interrupted).
    """
    from ..model.params import InputError

    log_path = Path(snakemake.log[0])
    log_path.parent.mkdir(parents=True, exist_ok=True)
    logger = logging.getLogger(f"halfcar.{snakemake.rule}")
    logger.handlers.clear()
    handler = logging.FileHandler(log_path, mode="w")
    handler.setFormatter(logging.Formatter("%(levelname)s %(message)s"))
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    live = progress(logger)
    live.handlers.clear()
    stderr = logging.StreamHandler(sys.stderr)
    stderr.setFormatter(logging.Formatter(f"halfcar [{_label(snakemake)}]: %(message)s"))
    live.addHandler(stderr)
    live.setLevel(logging.INFO)
    start = time.perf_counter()
    try:
        check_checkout()
        body(snakemake, logger)
    except InputError as exc:
        logger.error("%s: %s", type(exc).__name__, exc)
        print(f"halfcar: rule {snakemake.rule}: {exc}", file=sys.stderr)
        raise SystemExit(1) from None
    except KeyboardInterrupt:  # Ctrl-C reaches every job: Snakemake reports the interrupted run, not each job's stack
        logger.error("interrupted")
        raise SystemExit(INTERRUPTED) from None
    except Exception as exc:
        logger.exception("%s: %s", type(exc).__name__, exc)
        print(f"halfcar: rule {snakemake.rule} failed: {type(exc).__name__}: {exc}", file=sys.stderr)
        raise
    finally:
        logger.info("elapsed %.3f s", time.perf_counter() - start)
        logger.removeHandler(handler)
        handler.close()
        live.removeHandler(stderr)


def case_of(inputs, params, n_freq_key: str = "n_freq"):
    """The :class:`halfcar.model.case.Case` of a rule: its vehicle and road inputs, its weights (the params' ``weights``,
    the weights its designs read, from the params' ``weights_file``; else a ``weights`` input file; else none), its
    readings and grid params."""
    from ..model.case import Case, frequency_grid
    from ..model.params import WeightTable, load_road, load_vehicle, load_weights, weights_from_mapping
    from ..model.readings import Readings

    if params.get("weights") is not None:
        weights = weights_from_mapping(params.weights, params.get("weights_file") or "weights")
    else:
        weights = load_weights(inputs.weights) if inputs.get("weights") is not None else WeightTable({})
    return Case(load_vehicle(inputs.vehicle), load_road(inputs.road), weights, Readings.from_mapping(params.readings, "config"),
                frequency_grid(params.band_hz, params[n_freq_key]))
