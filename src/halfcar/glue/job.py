"""The job wrapper of the rule scripts, and the helpers they share.

A rule script calls :func:`job` with the ``snakemake`` object and a function
of it. The wrapper first checks that the job runs the checkout's own
``src/halfcar`` (another copy, say a non-editable install, would make an edit
of the code rerun a job that then computes with the old code); the function's
log lines and any exception go to the rule's log file, and the exception is
re-raised so Snakemake removes the job's outputs.
"""

from __future__ import annotations

import logging
import sys
import time
from pathlib import Path
from typing import Callable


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


def job(snakemake, body: Callable[[object, logging.Logger], None]) -> None:
    """Run ``body(snakemake, logger)`` with the checkout guard, a log file and timing."""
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
        check_checkout()
        body(snakemake, logger)
    except Exception as exc:
        logger.error("%s: %s", type(exc).__name__, exc)
        print(f"halfcar: rule {snakemake.rule} failed: {type(exc).__name__}: {exc}", file=sys.stderr)
        raise
    finally:
        logger.info("elapsed %.3f s", time.perf_counter() - start)
        handler.close()


def case_of(inputs, params, n_freq_key: str = "n_freq"):
    """The :class:`halfcar.case.Case` of a rule: its vehicle, road and weights inputs, its readings and grid params."""
    from ..case import Case
    from ..readings import Readings

    return Case.from_files(inputs.vehicle, inputs.road, inputs.weights, Readings.from_mapping(params.readings, "config"),
                           params.band_hz, params[n_freq_key])
