"""Study files (``data/studies/<name>.yaml``): checked before any job, cut into chunks for the jobs.

A study is a population of cars around the run's car (:mod:`halfcar.model.population`),
evaluated car by car as the pipeline evaluates the paper's car, and judged by
the ledger's code (:mod:`halfcar.evidence.robustness`). Its settings:

``population``  ``kind: monte_carlo`` (``n``, ``seed``, ``distribution`` uniform or normal, relative ``spread``,
                ``parameters``: ``all`` or a list of Table 1 keys), ``kind: grid`` (``parameters``: values per key),
                ``kind: cases`` (``cases``: named changes of the car), or ``kind: readings``: the paper's car under
                the alternative readings of the ambiguity register, alone and in pairs (the reading search,
                :mod:`halfcar.evidence.diagnosis`; ``pairs: false`` tries them one at a time only), or ``kind: weights``:
                (system, weights) designs on log grids of the LQR weights and the passive car over its springs and
                dampers, the trade-off fronts (:mod:`halfcar.glue.fronts`, population :mod:`halfcar.glue.weights_study`)
``rho_r``       ``fixed`` (the paper car's calibrated slow-active rho_R) or ``recalibrate`` (the calibration redone per car;
                not for ``weights``, whose members give their own)
``chunk_size``  cars per job
``n_freq``      frequency points per evaluation (the RMS has converged there: the study report shows it)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from ..model.case import Case
from ..model.params import InputError, check_keys, is_number, load_road, load_vehicle, load_weights, read_yaml_document
from ..model.population import DISTRIBUTIONS, KINDS, TABLE1, cars, vehicle_of
from ..model.readings import Readings
from .weights_study import (DATA_KEYS as WEIGHTS_DATA_KEYS, OPTIONAL_KEYS as WEIGHTS_OPTIONAL, POPULATION_KEYS as WEIGHTS_KEYS,
                            WEIGHTS, members as weight_members)
from .settings import DATA_FILE_KEYS, min_n_freq

STUDY_KEYS = {"description", "population", "rho_r", "chunk_size", "n_freq"}
READINGS = "readings"  # the population kind of the reading search
POPULATION_KEYS = {"monte_carlo": {"kind", "n", "seed", "distribution", "spread", "parameters"},
                   "grid": {"kind", "parameters"}, "cases": {"kind", "cases"}, READINGS: {"kind", "pairs", "entries"},
                   WEIGHTS: WEIGHTS_KEYS}
RHO_R = ("fixed", "recalibrate")
STUDY_FILE = "data/studies/{study}.yaml"
CARS = "cars"  # the kind of study of the populations of cars (monte_carlo, grid, cases)


@dataclass(frozen=True)
class StudyKind:
    """How rule ``study_<name>`` aggregates a kind of study (workflow/scripts/study.py, :func:`halfcar.glue.study_reports.write_study`):
    the rule making its chunks and the chunk files by input name (their path keys), its template (report/templates/<template>.j2),
    the settings and data files (config keys) it reads, its message, and its table in Snakemake's --report (output name,
    caption in workflow/report/). Its outputs: the path table's ``study.*`` and ``<kind>.*`` keys."""

    chunk_rule: str
    chunks: Mapping[str, str]
    template: str
    settings: tuple[str, ...]
    data: tuple[str, ...]
    message: str
    report: tuple[str, str] | None = None


CAR_CHUNKS = {"verdicts": "study_verdicts", "cars": "study_cars"}  # rule study_chunk's files
STUDY_KINDS = {
    CARS: StudyKind("study_chunk", CAR_CHUNKS, "study",
                    ("speed", "preview_time", "rho_r_candidates"), DATA_FILE_KEYS, "robustness table, figures and report",
                    ("robustness", "study.rst")),
    READINGS: StudyKind("study_chunk", CAR_CHUNKS, "diagnosis",
                        ("rho_r_candidates",), DATA_FILE_KEYS,
                        "the diagnosis of every failing row, the rho_R profile, figure and report"),
    WEIGHTS: StudyKind("fronts_chunk", {"chunks": "study_designs"}, "fronts", ("speed", "preview_time"),
                       WEIGHTS_DATA_KEYS, "the pareto table, the point designs, the grid check, the fronts figure and report"),
}


def kind_of(study: Mapping[str, Any]) -> str:
    """The kind of a loaded study (:data:`STUDY_KINDS`): ``readings``, ``weights``, or ``cars`` for a population of cars."""
    kind = study["population"]["kind"]
    return kind if kind in (READINGS, WEIGHTS) else CARS


def study_names(folder: str | Path = "data/studies") -> list[str]:
    return sorted(p.stem for p in Path(folder).glob("*.yaml"))


def _need(ok: bool, source: str, key: str, value: Any, allowed: str) -> None:
    if not ok:
        raise InputError(source, key, value, allowed)


def base_case(config: Mapping[str, Any]) -> Case:
    """The run's case (its vehicle, road, weights and readings) without a frequency grid's cost: the base of a study."""
    return Case(load_vehicle(config["vehicle"]), load_road(config["road"]), load_weights(config["weights"]),
                Readings.from_mapping(config.get("readings"), "config"))


def load_study(path: str | Path, config: Mapping[str, Any]) -> dict:
    """The study file, checked, with its members generated (``study["cars"]``: ``(name, member)``, a member being
    a car's Table 1 values or, for the reading search, ``{"changes": ...}``) and its chunks. ``config`` is the run's
    (its vehicle, road, weights, readings, ambiguities, rho_r_candidates and band_hz: the RMS band sets the
    fewest frequency points ``n_freq`` may give)."""
    source = str(path)
    band_hz = tuple(config["band_hz"])
    data = read_yaml_document(path, "study")
    _need(isinstance(data, Mapping), source, "<file>", type(data).__name__, "must be a mapping of study settings")
    pop = data.get("population")
    weights = isinstance(pop, Mapping) and pop.get("kind") == WEIGHTS  # its designs carry their own rho_R
    check_keys(data, source, "", STUDY_KEYS - ({"rho_r"} if weights else set()), STUDY_KEYS - {"description", *(["rho_r"] if weights else [])})
    pop = data["population"]
    kinds = (*KINDS, READINGS, WEIGHTS)
    _need(isinstance(pop, Mapping) and pop.get("kind") in kinds, source, "population.kind",
          pop.get("kind") if isinstance(pop, Mapping) else pop, f"must be one of {list(kinds)}")
    check_keys(pop, source, "population", POPULATION_KEYS[pop["kind"]], POPULATION_KEYS[pop["kind"]] - {"entries", *WEIGHTS_OPTIONAL})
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
    elif weights:
        pass  # checked as its members are generated (halfcar.glue.weights_study.members)
    elif pop["kind"] == READINGS:
        _need(isinstance(pop["pairs"], bool), source, "population.pairs", pop["pairs"], "must be true or false")
        register = read_yaml_document(config["ambiguities"], "ambiguity register")
        known = [e["id"] for e in register]
        for entry in pop.get("entries", known):
            _need(entry in known, source, "population.entries", entry, f"is not an entry of {config['ambiguities']} ({known})")
    else:
        _need(isinstance(pop["cases"], Mapping) and pop["cases"], source, "population.cases", pop["cases"],
              "must map case names to changes of the car (an empty population has no cars)")
        for name, changes in pop["cases"].items():
            _need(isinstance(changes, Mapping), source, f"population.cases.{name}", changes, "must map Table 1 keys to values")
            for k, v in changes.items():
                _need(k in TABLE1, source, f"population.cases.{name}.{k}", v, f"is not a Table 1 parameter ({list(TABLE1)})")
    _need(weights or data["rho_r"] in RHO_R, source, "rho_r", data.get("rho_r"), f"must be one of {list(RHO_R)}")
    size = data["chunk_size"]
    _need(isinstance(size, int) and not isinstance(size, bool) and size >= 1, source, "chunk_size", size, "must be a whole number >= 1 (cars per job)")
    fewest = min_n_freq(band_hz)
    _need(isinstance(data["n_freq"], int) and data["n_freq"] >= fewest, source, "n_freq", data["n_freq"],
          f"must be a whole number >= {fewest} (to resolve the band {band_hz[0]:g}-{band_hz[1]:g} Hz)")
    population = (reading_variants(config, pop["pairs"], pop.get("entries")) if pop["kind"] == READINGS
                  else weight_members(pop, source, config) if weights else cars(load_vehicle(config["vehicle"]), pop, source))
    _need(len(population) >= 1, source, "population", pop, "has no cars")
    return {**data, "cars": population, "chunks": math.ceil(len(population) / size)}


def reading_variants(config: Mapping[str, Any], pairs: bool = True, entries=None) -> list[tuple[str, dict]]:
    """The reading search's members: the base case, every plausible alternative of the register (of ``entries``
    only, if given), and (``pairs``) every pair of alternatives of two entries that are no calibration's, as
    ``(name, record)``."""
    from ..evidence.diagnosis import alternatives, calibration_entries, variant_record, variants

    register = read_yaml_document(config["ambiguities"], "ambiguity register")
    register = [e for e in register if entries is None or e["id"] in entries]
    tried, _ = alternatives(register, config["ambiguities"], config, base_case(config))
    profiled = calibration_entries(read_yaml_document(config["claims"], "claims"))
    chosen = variants(tried, profiled) if pairs else variants(tried, profiled)[: len(tried) + 1]
    return [(r["variant"], r) for r in map(variant_record, chosen)]


def member_case(study: Mapping[str, Any], member: Mapping[str, Any], base: Case) -> Case:
    """The case of one study member: ``base`` with the member's car, or under the member's readings."""
    if study["population"]["kind"] == READINGS:
        from ..evidence.diagnosis import apply_changes, parse_changes

        return apply_changes(base, parse_changes(member["changes"]))
    return base.replace(vehicle=vehicle_of(member))


def chunk(study: Mapping[str, Any], index: int) -> list:
    size = study["chunk_size"]
    return study["cars"][index * size:(index + 1) * size]


def evaluate_chunk(study_path: str, files: Mapping[str, str], params: Mapping[str, Any], index: int, verdicts_path: str,
                   members_path: str, log) -> None:
    """Evaluate chunk ``index`` of a study and write its verdicts (member, id, rule, verdict, margin, basis) and its
    members (their parameters, status and reason, headline numbers). ``files`` are the run's data files by config
    key, ``params`` the run's settings (band_hz, n_freq, readings, speeds, ... as the rule passes them)."""
    import pandas as pd

    from ..model.case import frequency_grid
    from ..evidence.robustness import evaluate_cars
    from ..evidence.wording import load_rules
    from ..model.params import load_bump
    from ..model.case import RunSettings
    from ..model.systems import load_systems
    from .io import write_csv
    from .job import progress

    live = progress(log)
    config = {**params, **files}
    study = load_study(study_path, config)
    base = base_case(config).replace(omega=frequency_grid(tuple(params["band_hz"]), study["n_freq"]))
    cases, invalid = [], []
    for name, member in chunk(study, index):
        try:
            cases.append((name, member_case(study, member, base)))
        except InputError as exc:
            invalid.append({"car": name, "status": "failed", "reason": f"InputError: {exc}"})
    verdicts, rows = evaluate_cars(cases, load_bump(files["bump"]), RunSettings.from_config(params), load_systems(),
                                   read_yaml_document(files["claims"], "claims"), load_rules(files["wording_rules"]),
                                   rho_r=study["rho_r"], candidates=params["rho_r_candidates"],
                                   progress=lambda done, total, name, status: live.info("%d of %d (%s) %s", done, total, name, status))
    members = pd.DataFrame([{"car": name, **member} for name, member in chunk(study, index)])
    table = members.merge(pd.concat([rows, pd.DataFrame(invalid)], ignore_index=True)[
        [c for c in rows.columns if c not in members.columns or c == "car"]], on="car", how="left")
    write_csv(verdicts_path, verdicts)
    write_csv(members_path, table, allow_missing=True)
    log.info("%d members, %d failed", len(table), int((table.status != "ok").sum()))
