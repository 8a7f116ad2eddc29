"""Validation of the pipeline's run settings, before any job runs.

The Snakefile calls :func:`check_run_settings` once: the config is checked
against ``workflow/schemas/config.schema.json`` plus the relations a schema
cannot express (band order, grid density), and every data file it names is
loaded and checked, so a bad value stops the run with one message naming the
file, the key and the value, and nothing is written.

The reference values and the claims ledger are checked against their schemas
too (``reference`` and ``claims`` in ``halfcar/schemas``), with unique claim
ids and known claim kinds.

Beyond the schemas, three checks need the model itself and stay cheap (about
ten 20-state Riccati solutions, a few tenths of a second at most): the passive
car must be stable; the weights must give a stabilising LQR design for each
family at the nominal, bump and extreme sweep speeds (:func:`check_designs`),
so weights that make the Riccati problem unsolvable are reported as a bad entry
of the weights file rather than as a failed job; and so must the smallest and
largest slow-active rho_R candidates of the search.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict
from pathlib import Path
from typing import Any, Iterable, Mapping, MutableMapping

import yaml

from .params import InputError, Road, Vehicle, Weights, load_bump, load_road, load_vehicle, load_weights, read_yaml, validate
from .readings import Readings

MIN_POINTS_PER_DECADE = 100
DATA_FILE_KEYS = ("vehicle", "road", "bump", "weights", "reference", "claims")
# Systems synthesised at start-up, per family: the look-ahead preview does not
# change the Riccati problem and the wheelbase preview only adds the stable
# Padé states, so the IC design stands for its family.
CHECK_SYSTEMS = {"slow_active": ("sa_ic",), "fully_active": ("fa_ic",)}


def check_run_settings(config: Mapping[str, Any], schema_path: str | Path, source: str = "workflow/config.yaml") -> Readings:
    """Validate ``config`` and the data files it names; return the readings in force.

    A value that differs from the one in ``source`` came from the command line
    (``--config key=value``); its message says so. Snakemake reads the entries
    of a list or mapping given on the command line as text
    (``--config "speeds=[10.0, 20.0]"`` gives ``['10.0', '20.0']``), so such
    overrides are first converted to numbers where the schema (or the reading's
    default) asks for one; ``config`` is updated in place when it is mutable.
    """
    in_file = _file_values(source)
    if isinstance(config, MutableMapping):
        _coerce_overrides(config, json.loads(Path(schema_path).read_text()), in_file)
    try:
        return _check(config, schema_path, source)
    except InputError as exc:
        raise _relabel(exc, config, source, in_file) from None


def _file_values(source: str) -> Mapping[str, Any] | None:
    try:
        data = yaml.safe_load(Path(source).read_text())
    except (OSError, yaml.YAMLError):
        return None
    return data if isinstance(data, Mapping) else None


def _overridden(key: str, config: Mapping[str, Any], in_file: Mapping[str, Any] | None) -> bool:
    if in_file is None or key not in config:
        return False
    return key not in in_file or not (in_file[key] == config[key] or repr(in_file[key]) == repr(config[key]))  # NaN != NaN


def _relabel(exc: InputError, config: Mapping[str, Any], source: str, in_file: Mapping[str, Any] | None) -> InputError:
    if exc.source != source or not isinstance(config, Mapping):
        return exc
    if _overridden(exc.key.split(".")[0].split("[")[0], config, in_file):
        return InputError(f"{source} as overridden on the command line (--config/--configfile)", exc.key, exc.value, exc.allowed)
    return exc


def _as_number(value: Any, kind: str) -> Any:
    """``'20.0'`` as 20.0 (``kind`` ``number``) or ``'400'`` as 400 (``integer``); anything else unchanged."""
    if not isinstance(value, str):
        return value
    try:
        number = float(value)
    except ValueError:
        return value
    return int(number) if kind == "integer" and number.is_integer() else number


def _coerce(value: Any, prop: Mapping[str, Any]) -> Any:
    kind = prop.get("type")
    if kind in ("number", "integer"):
        return _as_number(value, kind)
    if kind == "array" and isinstance(value, list) and isinstance(prop.get("items"), Mapping):
        return [_coerce(v, prop["items"]) for v in value]
    return value


def _coerce_overrides(config: MutableMapping[str, Any], schema: Mapping[str, Any], in_file: Mapping[str, Any] | None) -> None:
    """Numbers given as text on the command line become numbers (values from the config file are left alone)."""
    if in_file is None:
        return
    for key, prop in schema.get("properties", {}).items():
        if _overridden(key, config, in_file):
            config[key] = _coerce(config[key], prop)
    if _overridden("readings", config, in_file) and isinstance(config.get("readings"), Mapping):
        defaults = Readings().as_dict()
        config["readings"] = {
            k: _as_number(v, "integer") if isinstance(defaults.get(k), int) and not isinstance(defaults.get(k), bool) else v
            for k, v in config["readings"].items()
        }


def _check(config: Mapping[str, Any], schema_path: str | Path, source: str) -> Readings:
    schema = json.loads(Path(schema_path).read_text())
    validate(config, schema, source)
    f1, f2 = config["band_hz"]
    if not f1 < f2:
        raise InputError(source, "band_hz", list(config["band_hz"]), "must satisfy 0 < f1 < f2 (Hz): the lower edge first")
    needed = math.ceil(MIN_POINTS_PER_DECADE * math.log10(f2 / f1)) + 1
    if config["n_freq"] < needed:
        raise InputError(source, "n_freq", config["n_freq"], f"must be >= {needed} to resolve the band {f1:g}-{f2:g} Hz ({MIN_POINTS_PER_DECADE} points per decade)")
    for key in ("speeds", "preview_times", "rho_r_candidates"):
        values = list(config[key])
        if len(set(values)) != len(values):
            raise InputError(source, key, values, "must not repeat a value")
    if config["speed"] not in config["speeds"]:
        raise InputError(source, "speed", config["speed"], f"must be one of the sweep speeds {list(config['speeds'])} so the sweep and the tables agree")
    for key in DATA_FILE_KEYS:
        path = Path(config[key])
        if not path.is_file():
            raise InputError(source, key, config[key], "must name an existing file (relative paths are from the project folder)")
    readings = _readings(config["readings"], source)
    vehicle = load_vehicle(config["vehicle"])
    road = load_road(config["road"])
    bump = load_bump(config["bump"])
    weights = load_weights(config["weights"])
    read_yaml(config["reference"], "reference")
    check_claims_file(config["claims"])
    if config["bump_duration"] * config["bump_speed"] < bump.Lb1 + bump.Lb + vehicle.wheelbase:
        needed_s = (bump.Lb1 + bump.Lb + vehicle.wheelbase) / config["bump_speed"]
        raise InputError(source, "bump_duration", config["bump_duration"],
                         f"must let the rear wheel pass the bump: >= (Lb1 + Lb + L) / bump_speed = {needed_s:.4g} s")
    check_passive_stable(vehicle, config["vehicle"], readings)
    speeds = sorted({float(config["speed"]), float(config["bump_speed"]), float(min(config["speeds"])), float(max(config["speeds"]))})
    check_designs(vehicle, road, weights, config["weights"], speeds, readings)
    check_rho_r_candidates(vehicle, road, weights, config["rho_r_candidates"], float(config["speed"]), readings, source)
    return readings


def _readings(data: Any, source: str) -> Readings:
    """The readings overrides, every failure named as ``readings.<key>`` of ``source``."""
    try:
        return Readings.from_mapping(data, source)
    except InputError as exc:
        if exc.source == source:
            raise
        raise InputError(source, f"readings.{exc.key}", exc.value, exc.allowed) from None
    except TypeError as exc:  # pragma: no cover - from_mapping checks the keys first
        raise InputError(source, "readings", data, f"must map reading names to values ({exc})") from None


def check_claims_file(path: str | Path) -> None:
    """The claims ledger definition: its schema, unique ids and known kinds."""
    claims = read_yaml(path, "claims")["claims"]
    try:
        from .claims import CHECKERS
    except ImportError:  # pragma: no cover - the ledger module is optional for the science
        CHECKERS = None
    seen = set()
    for i, claim in enumerate(claims):
        if claim["id"] in seen:
            raise InputError(path, f"claims[{i}].id", claim["id"], "must be unique (another claim has this id)")
        seen.add(claim["id"])
        if CHECKERS is not None and claim["kind"] not in CHECKERS:
            raise InputError(path, f"claims[{i}].kind", claim["kind"], f"must be one of {sorted(CHECKERS)}")


def check_passive_stable(vehicle: Vehicle, source: str, readings: Readings = Readings()) -> None:
    """The passive car must be asymptotically stable, or its PSDs are unbounded."""
    import numpy as np

    from .models import passive

    lam = np.linalg.eigvals(passive(vehicle, readings.driver_side).A)
    worst = float(lam.real.max())
    if not worst < 0:
        raise InputError(source, "<file>", _compact(asdict(vehicle)),
                         f"the passive car is not stable (largest real part of its eigenvalues {worst:.3g} 1/s); "
                         "springs, tyres, masses and dampers must all be > 0")


def check_designs(vehicle: Vehicle, road: Road, weights: Mapping[str, Weights], source: str,
                  speeds: Iterable[float], readings: Readings = Readings()) -> None:
    """Synthesise each family's designs at ``speeds``; a failure is an :class:`InputError` on ``source``.

    The key named is the family (``slow_active`` or ``fully_active``), the
    value its weights, and the text says which design failed and why.
    """
    from .synthesis import SynthesisError, design

    for family, systems in CHECK_SYSTEMS.items():
        for speed in speeds:
            for sid in systems:
                try:
                    design(sid, vehicle, road, weights, speed, 0.0, readings)
                except SynthesisError as exc:
                    raise InputError(source, family, _compact(asdict(weights[family])),
                                     f"these weights give no usable LQR design for this vehicle ({exc}); rho4 and rhoR must be > 0 "
                                     "and the weights must penalise every unstable or integrating state") from None


def check_rho_r_candidates(vehicle: Vehicle, road: Road, weights: Mapping[str, Weights], candidates: Iterable[float],
                           speed: float, readings: Readings, source: str) -> None:
    """The extreme slow-active ``rho_R`` candidates of the search must give a design at the nominal speed."""
    from .synthesis import SynthesisError, design

    candidates = list(candidates)
    extremes = sorted({candidates.index(min(candidates)), candidates.index(max(candidates))})
    for i, rho in ((i, candidates[i]) for i in extremes):
        w = dict(weights)
        w["slow_active"] = weights["slow_active"].replace(rhoR=float(rho))
        try:
            design("sa_ic", vehicle, road, w, speed, 0.0, readings)
        except SynthesisError as exc:
            raise InputError(source, f"rho_r_candidates[{i}]", rho, f"gives no usable slow-active design ({exc})") from None


def _compact(values: Mapping[str, float]) -> dict:
    return {k: float(f"{v:.6g}") for k, v in values.items()}
