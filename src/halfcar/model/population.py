"""Populations around a base car (Table 1): cars drawn at random, on a grid, or named cases; and the weights
study's members, designs on grids of the LQR weights (Table 6) and passive cars with scaled springs and dampers."""

from __future__ import annotations

from dataclasses import asdict, fields
from itertools import product
from typing import Any, Mapping, Sequence

import numpy as np

from .params import InputError, Vehicle, Weights
from .systems import System, get

TABLE1 = tuple(f.name for f in fields(Vehicle))
WEIGHT_KEYS = ("rho1", "rho2", "rho3", "rho4", "rhoR")
PASSIVE_SCALES = {"spring_scale": ("k1", "k2"), "damper_scale": ("c1", "c2")}
KINDS = ("monte_carlo", "grid", "cases")
DISTRIBUTIONS = ("uniform", "normal")


def cars(base: Vehicle, spec: Mapping[str, Any], source: str = "study") -> list[tuple[str, dict]]:
    """The population ``spec`` describes, as ``(name, Table 1 values)`` pairs.

    ``kind: monte_carlo``: ``n`` cars, each named parameter (``parameters``: a
    list of Table 1 keys or ``all``) drawn independently as
    ``base * (1 + spread * z)`` with ``z`` uniform on [-1, 1] or standard
    normal, from ``seed``. ``kind: grid``: every combination of the values
    listed per parameter (``parameters: {m: [450, 600], ...}``, absolute SI
    values). ``kind: cases``: named changes of the base car (``cases: {loaded: {m: 700}}``).
    A car with a non-positive parameter is an :class:`InputError` on ``source``
    (the other bounds of a vehicle are checked when the car is built: :func:`vehicle_of`).
    """
    kind = spec["kind"]
    base_values = asdict(base)
    if kind == "monte_carlo":
        names = list(TABLE1) if spec["parameters"] == "all" else list(spec["parameters"])
        rng = np.random.default_rng(int(spec["seed"]))
        shape = (int(spec["n"]), len(names))
        z = rng.uniform(-1.0, 1.0, shape) if spec["distribution"] == "uniform" else rng.standard_normal(shape)
        factors = 1.0 + spec["spread"] * z
        if np.any(factors <= 0):
            i, j = np.argwhere(factors <= 0)[0]
            raise InputError(source, "population.spread", spec["spread"],
                             f"makes {names[j]} non-positive (car {i}: factor {factors[i, j]:.3g}); masses, stiffnesses and "
                             "lengths must stay > 0")
        base_row = np.array([base_values[k] for k in names])
        return [(f"car{i:04d}", {**base_values, **dict(zip(names, (base_row * f).tolist()))}) for i, f in enumerate(factors)]
    if kind == "grid":
        names = list(spec["parameters"])
        out = [(f"grid{i:04d}", {**base_values, **dict(zip(names, map(float, values)))})
               for i, values in enumerate(product(*(spec["parameters"][k] for k in names)))]
    elif kind == "cases":
        out = [(str(name), {**base_values, **{k: float(v) for k, v in changes.items()}}) for name, changes in spec["cases"].items()]
    else:
        raise InputError(source, "population.kind", kind, f"must be one of {list(KINDS)}")
    for name, values in out:
        bad = next((k for k in TABLE1 if not values[k] > 0), None)
        if bad is not None:
            raise InputError(source, f"population.{'parameters' if kind == 'grid' else 'cases.' + name}.{bad}", values[bad],
                             "must be > 0 (masses, stiffnesses and lengths)")
    return out


def vehicle_of(values: Mapping[str, float]) -> Vehicle:
    """The :class:`Vehicle` of one car's values (checked)."""
    return Vehicle(**values)


def log_grid(low: float, high: float, n: int) -> list[float]:
    """``n`` values from ``low`` to ``high`` equally spaced in log (both ends included, the ends exact)."""
    if n == 1:
        return [float(low)]
    values = np.geomspace(float(low), float(high), int(n))
    values[0], values[-1] = float(low), float(high)
    return [float(v) for v in values]


def weight_members(system: System | str, base: Weights, grids: Mapping[str, Sequence[float]]) -> list[dict]:
    """Every combination of the weights listed in ``grids`` (the others at ``base``), one member each:
    ``{"system", "rho1", ..., "rhoR"}``, in the order of :data:`WEIGHT_KEYS` (the last key varies fastest)."""
    sid = get(system).id
    keys = [k for k in WEIGHT_KEYS if k in grids]
    fixed = {k: float(getattr(base, k)) for k in WEIGHT_KEYS}
    return [{"system": sid, **fixed, **dict(zip(keys, values))} for values in product(*(grids[k] for k in keys))]


def passive_members(spring: Sequence[float], damper: Sequence[float]) -> list[dict]:
    """The passive car with its springs (k1, k2) and dampers (c1, c2) scaled: every pair of factors."""
    return [{"system": "passive", "spring_scale": float(s), "damper_scale": float(c)} for s, c in product(spring, damper)]
