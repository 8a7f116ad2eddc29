"""Populations of cars around a base car (Table 1): random, on a grid, or named cases."""

from __future__ import annotations

from dataclasses import asdict, fields
from itertools import product
from typing import Any, Mapping

import numpy as np

from .params import InputError, Vehicle

TABLE1 = tuple(f.name for f in fields(Vehicle))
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
