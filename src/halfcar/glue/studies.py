"""Study files (``data/studies/<name>.yaml``): checked before any job, cut into chunks for the jobs.

A study is a population of cars around the run's car (:mod:`halfcar.population`),
evaluated car by car as the pipeline evaluates the paper's car, and judged by
the ledger's code (:mod:`halfcar.evidence.robustness`). Its settings:

``population``  ``kind: monte_carlo`` (``n``, ``seed``, ``distribution`` uniform or normal, relative ``spread``,
                ``parameters``: ``all`` or a list of Table 1 keys), ``kind: grid`` (``parameters``: values per key)
                or ``kind: cases`` (``cases``: named changes of the car)
``rho_r``       ``fixed`` (the paper car's calibrated slow-active rho_R) or ``recalibrate`` (the calibration redone per car)
``chunk_size``  cars per job
``n_freq``      frequency points per evaluation (the RMS has converged there: the study report shows it)
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Mapping

from ..case import DEFAULT_BAND_HZ
from ..params import InputError, check_keys, is_number, load_vehicle, read_yaml_document
from ..population import DISTRIBUTIONS, KINDS, TABLE1, cars
from .settings import min_n_freq

STUDY_KEYS = {"description", "population", "rho_r", "chunk_size", "n_freq"}
POPULATION_KEYS = {"monte_carlo": {"kind", "n", "seed", "distribution", "spread", "parameters"},
                   "grid": {"kind", "parameters"}, "cases": {"kind", "cases"}}
RHO_R = ("fixed", "recalibrate")


def study_names(folder: str | Path = "data/studies") -> list[str]:
    return sorted(p.stem for p in Path(folder).glob("*.yaml"))


def _need(ok: bool, source: str, key: str, value: Any, allowed: str) -> None:
    if not ok:
        raise InputError(source, key, value, allowed)


def load_study(path: str | Path, vehicle_path: str | Path, band_hz=DEFAULT_BAND_HZ) -> dict:
    """The study file, checked, with its cars generated (``study["cars"]``: ``(name, Vehicle)``) and its chunks;
    ``band_hz`` (the run's RMS band) sets the fewest frequency points ``n_freq`` may give."""
    source = str(path)
    data = read_yaml_document(path, "study")
    _need(isinstance(data, Mapping), source, "<file>", type(data).__name__, "must be a mapping of study settings")
    check_keys(data, source, "", STUDY_KEYS, STUDY_KEYS - {"description"})
    pop = data["population"]
    _need(isinstance(pop, Mapping) and pop.get("kind") in KINDS, source, "population.kind",
          pop.get("kind") if isinstance(pop, Mapping) else pop, f"must be one of {list(KINDS)}")
    check_keys(pop, source, "population", POPULATION_KEYS[pop["kind"]], POPULATION_KEYS[pop["kind"]])
    if pop["kind"] == "monte_carlo":
        n = pop["n"]
        _need(isinstance(n, int) and not isinstance(n, bool) and n >= 1, source, "population.n", n, "must be a whole number >= 1 (cars)")
        _need(isinstance(pop["seed"], int) and not isinstance(pop["seed"], bool), source, "population.seed", pop["seed"], "must be a whole number")
        _need(pop["distribution"] in DISTRIBUTIONS, source, "population.distribution", pop["distribution"], f"must be one of {list(DISTRIBUTIONS)}")
        _need(is_number(pop["spread"]) and pop["spread"] >= 0, source, "population.spread", pop["spread"], "must be a number >= 0 (relative)")
        names = pop["parameters"]
        _need(names == "all" or (isinstance(names, list) and names), source, "population.parameters", names,
              "must be 'all' or a list of Table 1 keys")
        for k in ([] if names == "all" else names):
            _need(k in TABLE1, source, "population.parameters", k, f"is not a Table 1 parameter ({list(TABLE1)})")
    elif pop["kind"] == "grid":
        _need(isinstance(pop["parameters"], Mapping) and pop["parameters"], source, "population.parameters", pop["parameters"],
              "must map Table 1 keys to lists of values")
        for k, values in pop["parameters"].items():
            _need(k in TABLE1, source, f"population.parameters.{k}", values, f"is not a Table 1 parameter ({list(TABLE1)})")
            _need(isinstance(values, list) and values and all(is_number(v) for v in values), source,
                  f"population.parameters.{k}", values, "must be a non-empty list of numbers")
    else:
        _need(isinstance(pop["cases"], Mapping) and pop["cases"], source, "population.cases", pop["cases"],
              "must map case names to changes of the car (an empty population has no cars)")
        for name, changes in pop["cases"].items():
            _need(isinstance(changes, Mapping), source, f"population.cases.{name}", changes, "must map Table 1 keys to values")
            for k, v in changes.items():
                _need(k in TABLE1, source, f"population.cases.{name}.{k}", v, f"is not a Table 1 parameter ({list(TABLE1)})")
    _need(data["rho_r"] in RHO_R, source, "rho_r", data["rho_r"], f"must be one of {list(RHO_R)}")
    size = data["chunk_size"]
    _need(isinstance(size, int) and not isinstance(size, bool) and size >= 1, source, "chunk_size", size, "must be a whole number >= 1 (cars per job)")
    fewest = min_n_freq(band_hz)
    _need(isinstance(data["n_freq"], int) and data["n_freq"] >= fewest, source, "n_freq", data["n_freq"],
          f"must be a whole number >= {fewest} (to resolve the band {band_hz[0]:g}-{band_hz[1]:g} Hz)")
    population = cars(load_vehicle(vehicle_path), pop, source)
    _need(len(population) >= 1, source, "population", pop, "has no cars")
    return {**data, "cars": population, "chunks": math.ceil(len(population) / size)}


def chunk(study: Mapping[str, Any], index: int) -> list:
    size = study["chunk_size"]
    return study["cars"][index * size:(index + 1) * size]
