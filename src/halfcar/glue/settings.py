"""Validation of the pipeline's run settings, before any job runs.

The Snakefile calls :func:`check_run_settings` once: the config is checked
by Snakemake's own ``snakemake.utils.validate`` against
``workflow/schemas/config.schema.yaml`` (its error becomes one message naming
the file, the key and the value, an unknown key with the key it resembles),
then the relations a schema cannot express, every data file it names is loaded
and checked (the claims against the wording rules and the systems table), and
the run name is checked, so a bad value stops the run with one message and
nothing is written. These checks are cheap: no model
is solved at parse time. The numerical preflight (:mod:`halfcar.control.preflight`)
is a job of its own that every design job waits for.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, MutableMapping

import yaml

from ..evidence.claims_file import check_document, required_sweep_points
from ..evidence.wording import load_rules
from ..model.params import (InputError, load_bump, load_road, load_vehicle, load_weights, non_finite_error, read_yaml, read_yaml_document,
                            schema_error)
from ..presentation.styles import load_styles
from ..model.readings import Readings
from ..model.systems import load_systems

MIN_POINTS_PER_DECADE = 100
DATA_FILE_KEYS = ("vehicle", "road", "bump", "weights", "reference", "claims", "wording_rules", "ambiguities")
RUN_NAME = re.compile(r"^[A-Za-z0-9_-]+$")
PAPER_RUN = "paper"


@dataclass(frozen=True)
class Layout:
    """Where a run's outputs go: the paper run keeps the top-level paths, a named run builds under report/runs/<run>/."""

    run: str
    tables: str
    figures: str
    report: str
    derived: str

    @classmethod
    def of(cls, run: str) -> "Layout":
        if run == PAPER_RUN:
            return cls(run, "report/tables", "figures", "report", "data/derived")
        base = f"report/runs/{run}"
        return cls(run, f"{base}/tables", f"{base}/figures", base, f"data/derived/runs/{run}")


def speed_tag(speed: float) -> str:
    """``20`` for 20.0 m/s, ``7.5`` for 7.5: the ``v`` part of ``rms_v20.csv``."""
    return f"{float(speed):g}"


def min_n_freq(band_hz) -> int:
    """The fewest log-spaced frequency points that resolve ``band_hz`` (Hz): MIN_POINTS_PER_DECADE a decade."""
    f1, f2 = band_hz
    return math.ceil(MIN_POINTS_PER_DECADE * math.log10(f2 / f1)) + 1


def check_run_settings(config: Mapping[str, Any], schema_path: str | Path, source: str = "workflow/config.yaml") -> Readings:
    """Validate ``config``, the data files it names and the run name; return the readings in force.

    A value that differs from the one in ``source`` came from the command line
    (``--config key=value``); its message says so. Snakemake reads the entries
    of a list or mapping given on the command line as text
    (``--config "speeds=[10.0, 20.0]"`` gives ``['10.0', '20.0']``), so such
    overrides are first converted to numbers where the schema (or the reading's
    default) asks for one; ``config`` is updated in place when it is mutable.
    """
    in_file = _file_values(source)
    if isinstance(config, MutableMapping):
        _coerce_overrides(config, _yaml(schema_path), in_file)
    try:
        readings = _check(config, schema_path, source)
        check_run_name(config, in_file, source)
        return readings
    except InputError as exc:
        raise _relabel(exc, config, source, in_file) from None


# Settings that decide how the work is laid out into jobs, not what any output holds.
LAYOUT_ONLY = frozenset({"run", "fanout"})


def differences(config: Mapping[str, Any], in_file: Mapping[str, Any] | None) -> list[str]:
    """The settings (other than LAYOUT_ONLY) in which ``config`` differs from the config file: ``key = value``."""
    if in_file is None:
        return []
    return [f"{k} = {config[k]!r}" for k in config if k not in LAYOUT_ONLY and _overridden(k, config, in_file)]


def check_run_name(config: Mapping[str, Any], in_file: Mapping[str, Any] | None, source: str) -> None:
    """The run name is a safe folder name, and a run that changes the paper's settings is not the paper run."""
    run = config["run"]
    if not RUN_NAME.match(run):
        raise InputError(source, "run", run, "must be letters, digits, - and _ only (it names the folder report/runs/<run>/); "
                         "for example --config run=my_car")
    changed = differences(config, in_file)
    if run == PAPER_RUN and changed:
        raise InputError(source + " as overridden on the command line (--config/--configfile)", "run", run,
                         f"this run changes {', '.join(changed)} from the paper's settings, so it must not write the paper "
                         "replication's outputs: name it, e.g. --config run=my_car (it then builds into report/runs/my_car/)")


def _yaml(path: str | Path) -> Any:
    return yaml.load(Path(path).read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # libyaml: at every parse


def _file_values(source: str) -> Mapping[str, Any] | None:
    try:
        data = _yaml(source)
    except (OSError, yaml.YAMLError):
        return None
    return data if isinstance(data, Mapping) else None


def validate_config(config: Mapping[str, Any], schema_path: str | Path, source: str) -> None:
    """``config`` against its schema by ``snakemake.utils.validate``; its error, or a NaN or infinity (which no schema
    bound refuses), as one :class:`InputError` on ``source``."""
    from snakemake.exceptions import WorkflowError
    from snakemake.utils import validate

    try:
        validate(dict(config), str(schema_path), set_default=False)
    except WorkflowError as exc:
        cause = exc.__context__  # Snakemake raises its WorkflowError while handling jsonschema's ValidationError
        if cause is None or not hasattr(cause, "validator"):
            raise InputError(source, "<file>", "<config>", str(exc).replace("\n", " ")) from None
        raise schema_error(cause, source) from None
    bad = non_finite_error(config, source)
    if bad:
        raise bad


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
        kinds = {k: "integer" if isinstance(v, int) else "number" for k, v in defaults.items()
                 if isinstance(v, (int, float)) and not isinstance(v, bool)}
        config["readings"] = {k: _as_number(v, kinds[k]) if k in kinds else v for k, v in config["readings"].items()}


def _check(config: Mapping[str, Any], schema_path: str | Path, source: str) -> Readings:
    validate_config(config, schema_path, source)
    f1, f2 = config["band_hz"]
    if not f1 < f2:
        raise InputError(source, "band_hz", list(config["band_hz"]), "must satisfy 0 < f1 < f2 (Hz): the lower edge first")
    needed = min_n_freq(config["band_hz"])
    for key in ("n_freq", "search_n_freq"):
        if config[key] < needed:
            raise InputError(source, key, config[key], f"must be >= {needed} to resolve the band {f1:g}-{f2:g} Hz ({MIN_POINTS_PER_DECADE} points per decade)")
    for key in ("speeds", "preview_times", "rho_r_candidates", "pade_orders"):
        values = list(config[key])
        if len(set(values)) != len(values):
            raise InputError(source, key, values, "must not repeat a value")
    _check_monte_carlo(config["monte_carlo"], config["band_hz"], source)
    for key in DATA_FILE_KEYS:
        path = Path(config[key])
        if not path.is_file():
            raise InputError(source, key, config[key], "must name an existing file (relative paths are from the project folder)")
    readings = _readings(config["readings"], source)
    vehicle = load_vehicle(config["vehicle"])
    load_road(config["road"])
    bump = load_bump(config["bump"])
    load_weights(config["weights"])
    read_yaml(config["reference"], "reference")
    systems = load_systems()
    load_styles()
    rules = load_rules(config["wording_rules"])
    document = read_yaml_document(config["claims"], "claims")
    check_document(document, rules, systems, config["claims"])
    from ..evidence.register import check_entries  # the effects registry lives with the numerics; import only here

    check_entries(read_yaml_document(config["ambiguities"], "ambiguities"), config["ambiguities"], config)
    points = required_sweep_points(document)
    for speed in sorted(points["speeds"]):
        if speed not in config["speeds"]:
            raise InputError(source, "speeds", list(config["speeds"]), f"must contain {speed:g} m/s (a claim of {config['claims']} reads it)")
    for tp in sorted(points["preview_times"]):
        if tp not in config["preview_times"]:
            raise InputError(source, "preview_times", list(config["preview_times"]), f"must contain {tp:g} s (a claim of {config['claims']} reads it)")
    if config["bump_duration"] * config["bump_speed"] < bump.Lb1 + bump.Lb + vehicle.wheelbase:
        needed_s = (bump.Lb1 + bump.Lb + vehicle.wheelbase) / config["bump_speed"]
        raise InputError(source, "bump_duration", config["bump_duration"],
                         f"must let the rear wheel pass the bump: >= (Lb1 + Lb + L) / bump_speed = {needed_s:.4g} s")
    return readings


def _check_monte_carlo(mc: Mapping[str, Any], band_hz, source: str) -> None:
    """The relations among the Monte Carlo settings and with the band (``halfcar.analysis.montecarlo.MonteCarloSettings``
    checks the same when it runs; this module does not import the simulation at start-up)."""
    if mc["max_replicates"] < mc["replicates"]:
        raise InputError(source, "monte_carlo.max_replicates", mc["max_replicates"],
                         f"must be >= monte_carlo.replicates = {mc['replicates']}")
    if mc["record_s"] * band_hz[0] < 1.0:
        raise InputError(source, "monte_carlo.record_s", mc["record_s"],
                         f"must be >= 1 / band_hz[0] = {1.0 / band_hz[0]:g} s (a bin no wider than the band's lower edge)")
    for key in ("dt", "eom_dt"):
        if 2.0 * mc[key] * band_hz[1] >= 1.0:
            raise InputError(source, f"monte_carlo.{key}", mc[key],
                             f"must be < 1 / (2 band_hz[1]) = {0.5 / band_hz[1]:g} s (the band below the Nyquist frequency)")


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


