"""The weights study's population (``population: kind: weights``): its checks and its members, the
``(system, weights)`` designs on log grids of each family's LQR weights and the passive cars over their springs
and dampers. What the study runs and writes is :mod:`halfcar.glue.fronts`; the file's form is described there."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from ..model.population import PASSIVE_SCALES, WEIGHT_KEYS, log_grid, passive_members, weight_members
from ..model.params import FAMILIES, InputError, check_keys, is_number, load_weights

DATA_KEYS = ("vehicle", "road", "weights")  # the data files the study reads (its snapshot is stale when one changes)
WEIGHTS = "weights"  # the population kind
POPULATION_KEYS = {"kind", "systems", "grids", "passive", "search_evaluations"}
OPTIONAL_KEYS = {"search_evaluations"}  # designs each search of the resolution table may evaluate (0 or absent: no search)
GRID_KEYS = ({"decades", "n"}, {"factors", "n"}, {"values"})


def _need(ok: bool, source: str, key: str, value: Any, allowed: str) -> None:
    if not ok:
        raise InputError(source, key, value, allowed)


def grid_values(spec: Any, source: str, where: str) -> list[float]:
    """The factors a grid spec gives: ``{decades: [lo, hi], n}`` (``10^lo .. 10^hi``) or ``{factors: [lo, hi], n}``;
    or, for ``{values: [...]}``, the weights themselves (:func:`absolute`)."""
    _need(isinstance(spec, Mapping) and set(spec) in GRID_KEYS, source, where, spec,
          "must be {decades: [low, high], n: count}, {factors: [low, high], n: count} (log-spaced, ends included) or "
          "{values: [v1, v2, ...]} (the weights themselves, >= 0)")
    if "values" in spec:
        values = spec["values"]
        _need(isinstance(values, list) and values and all(is_number(v) and v >= 0 for v in values) and len(set(values)) == len(values),
              source, f"{where}.values", values, "must be a list of distinct numbers >= 0")
        return [float(v) for v in values]
    n = spec["n"]
    _need(isinstance(n, int) and not isinstance(n, bool) and n >= 1, source, f"{where}.n", n, "must be a whole number >= 1")
    key = "decades" if "decades" in spec else "factors"
    ends = spec[key]
    _need(isinstance(ends, list) and len(ends) == 2 and all(is_number(e) for e in ends), source, f"{where}.{key}", ends,
          "must be two numbers [low, high]")
    if key == "factors":
        _need(0 < ends[0] <= ends[1], source, f"{where}.factors", ends, "must satisfy 0 < low <= high")
        return log_grid(ends[0], ends[1], n)
    _need(ends[0] <= ends[1], source, f"{where}.decades", ends, "must satisfy low <= high")
    return [float(10.0 ** float(e)) for e in np.linspace(ends[0], ends[1], n)] if n > 1 else [float(10.0 ** ends[0])]


def absolute(spec: Any) -> bool:
    """Whether a grid spec gives the weights themselves (``values``), not factors on the weights file's."""
    return isinstance(spec, Mapping) and "values" in spec


def members(pop: Mapping[str, Any], source: str, config: Mapping[str, Any]) -> list[tuple[str, dict]]:
    """The checked population of a weights study, as ``(name, member)``: every system's designs, then the passive cars."""
    from ..model.systems import load_systems

    check_keys(pop, source, "population", POPULATION_KEYS, POPULATION_KEYS - OPTIONAL_KEYS)
    evaluations = pop.get("search_evaluations", 0)
    _need(isinstance(evaluations, int) and not isinstance(evaluations, bool) and evaluations >= 0, source,
          "population.search_evaluations", evaluations, "must be a whole number >= 0 (designs a search may evaluate; 0: none)")
    systems = load_systems()
    chosen = pop["systems"]
    _need(isinstance(chosen, list) and chosen, source, "population.systems", chosen, "must be a non-empty list of controlled systems")
    for sid in chosen:
        _need(sid in systems and systems[sid].controlled, source, "population.systems", sid,
              f"must be a controlled system of the systems table ({sorted(s for s in systems if systems[s].controlled)})")
    grids = pop["grids"]
    _need(isinstance(grids, Mapping), source, "population.grids", grids, f"must map families ({list(FAMILIES)}) to weight grids")
    base = load_weights(config["weights"])
    factors: dict[str, dict[str, list[float]]] = {}
    for family, spec in grids.items():
        _need(family in FAMILIES, source, f"population.grids.{family}", spec, f"is not a family ({list(FAMILIES)})")
        _need(isinstance(spec, Mapping) and spec, source, f"population.grids.{family}", spec, "must map weights to grids")
        factors[family] = {}
        for key, g in spec.items():
            where = f"population.grids.{family}.{key}"
            _need(key in WEIGHT_KEYS, source, where, g, f"is not a weight ({list(WEIGHT_KEYS)})")
            _need(absolute(g) or getattr(base[family], key) > 0, source, where, g,
                  f"is 0 in {config['weights']}: factors cannot move it (the fully active rho1 is 'not applicable', Table 6); "
                  "give its values instead ({values: [...]})")
            factors[family][key] = grid_values(g, source, where)
    out: list[tuple[str, dict]] = []
    for sid in chosen:
        family = systems[sid].plant
        _need(family in factors, source, f"population.grids.{family}", "<missing>", f"{sid} is {family}: give its grid")
        own = base.of(systems[sid])  # the family's weights with the system's own values of the weights file
        values = {k: fs if absolute(grids[family][k]) else [getattr(own, k) * f for f in fs]
                  for k, fs in factors[family].items()}
        out += [(f"{sid}_{i:04d}", m) for i, m in enumerate(weight_members(sid, own, values))]
    passive = pop["passive"]
    _need(isinstance(passive, Mapping) and set(passive) == set(PASSIVE_SCALES), source, "population.passive", passive,
          f"must give grids of {sorted(PASSIVE_SCALES)}")
    scales = {k: grid_values(passive[k], source, f"population.passive.{k}") for k in PASSIVE_SCALES}
    out += [(f"passive_{i:03d}", m) for i, m in enumerate(passive_members(scales["spring_scale"], scales["damper_scale"]))]
    return out
