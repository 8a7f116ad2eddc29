"""Validation of the pipeline's run settings, before any job runs.

The Snakefile calls :func:`check_run_settings` once: the config is checked
against ``workflow/schemas/config.schema.json`` plus the relations a schema
cannot express (band order, grid density), and every data file it names is
loaded and checked, so a bad value stops the run with one message naming the
file, the key and the value, and nothing is written.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Mapping

from .params import InputError, load_bump, load_road, load_vehicle, load_weights, validate
from .readings import Readings

MIN_POINTS_PER_DECADE = 100


def check_run_settings(config: Mapping[str, Any], schema_path: str | Path, source: str = "workflow/config.yaml") -> Readings:
    """Validate ``config`` and the data files it names; return the readings in force."""
    schema = json.loads(Path(schema_path).read_text())
    validate(config, schema, source)
    f1, f2 = config["band_hz"]
    if not f1 < f2:
        raise InputError(source, "band_hz", list(config["band_hz"]), "must satisfy 0 < f1 < f2 (Hz)")
    needed = math.ceil(MIN_POINTS_PER_DECADE * math.log10(f2 / f1)) + 1
    if config["n_freq"] < needed:
        raise InputError(source, "n_freq", config["n_freq"], f"must be >= {needed} to resolve the band {f1:g}-{f2:g} Hz ({MIN_POINTS_PER_DECADE} points per decade)")
    for key in ("speeds", "preview_times", "rho_r_candidates"):
        values = list(config[key])
        if len(set(values)) != len(values):
            raise InputError(source, key, values, "must not repeat a value")
    if config["speed"] not in config["speeds"]:
        raise InputError(source, "speed", config["speed"], "must be one of the sweep speeds so the sweep and the tables agree")
    vehicle = load_vehicle(config["vehicle"])
    load_road(config["road"])
    bump = load_bump(config["bump"])
    load_weights(config["weights"])
    for key in ("reference", "claims"):
        if not Path(config[key]).is_file():
            raise InputError(source, key, config[key], "file does not exist")
    readings = Readings.from_mapping(config["readings"], source)
    if config["bump_duration"] * config["bump_speed"] < bump.Lb1 + bump.Lb + vehicle.wheelbase:
        raise InputError(source, "bump_duration", config["bump_duration"], "must let the rear wheel pass the bump (>= (Lb1 + Lb + L) / bump_speed)")
    return readings
