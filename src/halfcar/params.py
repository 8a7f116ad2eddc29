"""Parameters of the vehicle, the road, the bump and the LQR weights.

Values come from YAML files (``data/paper/*.yaml`` for the paper's car) and are
checked against the JSON schemas shipped with the package, so the library API
and the Snakemake pipeline refuse the same bad inputs with the same message:
``<file>: <key> = <value>: <what is allowed>``.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

import yaml


class InputError(ValueError):
    """Bad input: the message names the source, the key and the value."""

    def __init__(self, source: str, key: str, value: Any, allowed: str):
        self.source, self.key, self.value, self.allowed = str(source), key, value, allowed
        super().__init__(f"{source}: {key} = {value!r}: {allowed}")


@lru_cache(maxsize=None)
def schema(kind: str) -> dict:
    """The JSON schema of a data file kind (``vehicle``, ``road``, ``bump``, ``weights``)."""
    text = resources.files("halfcar").joinpath("schemas", f"{kind}.schema.json").read_text()
    return json.loads(text)


def _describe(error) -> str:
    """Turn a jsonschema error into 'what is allowed', with the unit if known."""
    s = error.schema
    unit = f" ({s['description']})" if isinstance(s, dict) and "description" in s else ""
    v = error.validator
    if v == "exclusiveMinimum":
        return f"must be > {error.validator_value}{unit}"
    if v == "minimum":
        return f"must be >= {error.validator_value}{unit}"
    if v == "maximum":
        return f"must be <= {error.validator_value}{unit}"
    if v == "exclusiveMaximum":
        return f"must be < {error.validator_value}{unit}"
    if v == "type":
        return f"must be of type {error.validator_value}{unit}"
    if v == "minItems":
        return f"must have at least {error.validator_value} entries"
    if v == "enum":
        return f"must be one of {error.validator_value}"
    return error.message


def validate(data: Any, kind: str | Mapping, source: str) -> None:
    """Check ``data`` against the schema ``kind`` (a name or a schema); raise one :class:`InputError`.

    Missing and unknown keys are reported first (they are the usual typo),
    then the first violated bound in schema order.
    """
    import jsonschema

    if not isinstance(data, Mapping):
        raise InputError(source, "<file>", type(data).__name__, "must be a mapping of keys to values")
    validator = jsonschema.Draft202012Validator(schema(kind) if isinstance(kind, str) else kind)
    errors = sorted(validator.iter_errors(data), key=lambda e: (e.validator not in ("required", "additionalProperties"), list(e.path)))
    if not errors:
        return
    err = errors[0]
    prefix = ".".join(str(p) for p in err.path)
    if err.validator == "required":
        missing = [k for k in err.validator_value if k not in err.instance]
        key = ".".join(filter(None, [prefix, missing[0]]))
        raise InputError(source, key, "<missing>", "required key is missing")
    if err.validator == "additionalProperties":
        allowed = set(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - allowed)
        key = ".".join(filter(None, [prefix, extra[0]]))
        raise InputError(source, key, err.instance[extra[0]], f"unknown key; allowed keys are {sorted(allowed)}")
    value = err.instance
    if isinstance(value, float) and not math.isfinite(value):
        raise InputError(source, prefix, value, "must be a finite number")
    raise InputError(source, prefix or "<file>", value, _describe(err))


def _finite(data: Mapping[str, Any], source: str, prefix: str = "") -> None:
    for key, value in data.items():
        if isinstance(value, Mapping):
            _finite(value, source, f"{prefix}{key}.")
        elif isinstance(value, float) and not math.isfinite(value):
            raise InputError(source, f"{prefix}{key}", value, "must be a finite number")


def read_yaml(path: str | Path, kind: str) -> dict:
    """Read and validate a data file; the error names ``path``."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise InputError(path, "<file>", str(path), f"{kind} file does not exist") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise InputError(path, "<file>", "unparsable", f"is not valid YAML ({exc.__class__.__name__})") from None
    _finite(data if isinstance(data, Mapping) else {}, str(path))
    validate(data, kind, str(path))
    return data


@dataclass(frozen=True)
class Vehicle:
    """Half-car parameters of Table 1 (SI units; ``omega_c_hz`` in Hz).

    a, b: CG to front / rear axle (m); k1, k2: suspension springs (N/m);
    kt1, kt2: tyres (N/m); m (kg), I (kg m^2): sprung mass and pitch inertia;
    m1, m2: unsprung masses (kg); d: driver seat to CG (m); c1, c2: dampers
    (N s/m); omega_c_hz, zeta_c: actuator low-pass filter of eq 16-17.
    """

    a: float
    b: float
    k1: float
    k2: float
    kt1: float
    kt2: float
    m: float
    I: float
    m1: float
    m2: float
    d: float
    c1: float
    c2: float
    omega_c_hz: float
    zeta_c: float

    def __post_init__(self):
        validate(asdict(self), "vehicle", "Vehicle(...)")

    @property
    def wheelbase(self) -> float:
        """L = a + b, m."""
        return self.a + self.b

    @property
    def omega_c(self) -> float:
        """Actuator filter cut-off, rad/s."""
        return 2.0 * math.pi * self.omega_c_hz

    def delay(self, speed: float) -> float:
        """Wheelbase delay tau = L / v, s."""
        check_speed(speed)
        return self.wheelbase / speed

    def replace(self, **changes) -> "Vehicle":
        return Vehicle(**{**asdict(self), **changes})


@dataclass(frozen=True)
class Road:
    """Random road of eq 38 (Table 2): alpha (1/m), sigma2 (m^2)."""

    alpha: float
    sigma2: float

    def __post_init__(self):
        validate(asdict(self), "road", "Road(...)")


@dataclass(frozen=True)
class Bump:
    """Sine bump of eq 48-51 (Table 3): height h, length Lb, start distance Lb1 (m)."""

    h: float
    Lb: float
    Lb1: float

    def __post_init__(self):
        validate(asdict(self), "bump", "Bump(...)")


@dataclass(frozen=True)
class Weights:
    """Weighting factors of eq 73-74 for one family (Table 6).

    rho1 on the driver acceleration, rho2 on tyre deflections, rho3 on
    suspension deflections, rho4 on their integrals, rhoR on the inputs.
    """

    rho1: float
    rho2: float
    rho3: float
    rho4: float
    rhoR: float

    def __post_init__(self):
        validate({"fully_active": asdict(self), "slow_active": asdict(self)}, "weights", "Weights(...)")

    def replace(self, **changes) -> "Weights":
        return Weights(**{**asdict(self), **changes})


FAMILIES = ("slow_active", "fully_active")


def load_vehicle(path: str | Path) -> Vehicle:
    return Vehicle(**read_yaml(path, "vehicle"))


def load_road(path: str | Path) -> Road:
    return Road(**read_yaml(path, "road"))


def load_bump(path: str | Path) -> Bump:
    return Bump(**read_yaml(path, "bump"))


def load_weights(path: str | Path) -> dict[str, Weights]:
    data = read_yaml(path, "weights")
    return {fam: Weights(**{k: v for k, v in data[fam].items() if k != "source"}) for fam in FAMILIES}


def check_speed(speed: float, source: str = "speed") -> float:
    if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
        raise InputError(source, "speed", speed, "must be a finite number > 0 m/s (the wheelbase delay is L/v)")
    return float(speed)


def check_preview_time(preview_time: float, source: str = "preview_time") -> float:
    if not (isinstance(preview_time, (int, float)) and math.isfinite(preview_time) and preview_time >= 0):
        raise InputError(source, "preview_time", preview_time, "must be a finite number >= 0 s")
    return float(preview_time)
