"""The weights study (``population: kind: weights``): trade-off fronts of the controlled systems and the passive car.

A study file of this kind lists the systems, a log grid of factors on the run's weights per family (the
weights file's Table 6 values times ``10^d`` over ``decades: [lo, hi]``, or over ``factors: [lo, hi]``, ``n``
values, ends included; a weight left out stays at its Table 6 value) and a grid of factors on the passive
car's springs (k1, k2) and dampers (c1, c2). Its members are ``(system, weights)`` designs and passive cars;
they fan out in chunks like the cars of a population (rule ``fronts_chunk``), each evaluated on the
exact-delay road at the run's nominal speed (look-ahead at its nominal preview time) by
:func:`halfcar.analysis.fronts.evaluate_member`, on the study's coarser grid (``n_freq``) or, for a design whose
spectrum has not converged there, on the pipeline's. The aggregation (:func:`halfcar.glue.study_reports.write_fronts_report`) writes
``pareto_v<speed>.csv`` (every evaluated design, ``on_front`` by brute force), the paper's point designs
(``points_v<speed>.csv``: Table 6's weights, Table 1's passive car), the grid's convergence against the
pipeline's on a few designs, every member with its status (``designs.csv``), the fronts figure and a report.

    population:
      kind: weights
      systems: [sa_ic, sa_ic_cr, ...]
      grids: {slow_active: {rho1: {decades: [-2, 2], n: 5}, ...}, fully_active: {...}}
      passive: {spring_scale: {factors: [0.5, 2.0], n: 7}, damper_scale: {factors: [0.5, 4.0], n: 7}}
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from ..analysis.fronts import PASSIVE_SCALES, POWER, WEIGHT_KEYS, evaluate_on_grids
from ..model.systems import get

PARETO_COLUMNS = ["system", *WEIGHT_KEYS, "FTD", "RTD", "FSD", "RSD", "HPA", "WK", POWER, "on_front"]
# designs.csv: every member, what it is and how its evaluation went (its numbers are in the pareto table)
MEMBER_COLUMNS = ["design", "system", *WEIGHT_KEYS, *PASSIVE_SCALES, "status", "n_freq", "reason"]


def grids_of(params: Mapping[str, Any], files: Mapping[str, str], n_freq: int):
    """The study's case (its coarser grid) and the pipeline's (``params["n_freq"]``), from the run's data files."""
    from ..model.case import frequency_grid
    from .studies import base_case

    base = base_case({**params, **files})
    band = tuple(params["band_hz"])
    return base.replace(omega=frequency_grid(band, n_freq)), base.replace(omega=frequency_grid(band, params["n_freq"]))


def evaluate_chunk(study_path: str, files: Mapping[str, str], params: Mapping[str, Any], index: int, out_path: str, log) -> None:
    """Evaluate chunk ``index`` of a weights study: one row per member (design, its weights or scales, status,
    reason, the grid used, the metrics and the actuators' power)."""
    import pandas as pd

    from .io import write_csv
    from .job import progress
    from .studies import chunk, load_study

    live = progress(log)
    study = load_study(study_path, {**params, **files})
    case, fine = grids_of(params, files, study["n_freq"])
    part = chunk(study, index)
    rows = []
    for k, (name, member) in enumerate(part, 1):
        rows.append({"design": name, **member, **evaluate_on_grids(member, case, fine, params["speed"], params["preview_time"])})
        if k % 25 == 0 or k == len(part):
            live.info("%d of %d (%s) %s", k, len(part), name, rows[-1]["status"])
    table = pd.DataFrame(rows)
    write_csv(out_path, table, allow_missing=True)
    log.info("%d designs, %d failed, %d on a finer grid than the study's", len(table), int((table.status != "ok").sum()),
             int((table.n_freq > study["n_freq"]).sum()))


def point_designs(systems, case, fine, params: Mapping[str, Any]):
    """The paper's point designs: each system at the weights file's values (Table 6), the passive car at Table 1,
    evaluated like the members on the study's grid ``case`` or the pipeline's ``fine`` (:func:`grids_of`; a
    DataFrame: system, rho1..rhoR, status, n_freq, metrics, power)."""
    import pandas as pd

    rows = []
    for sid in ["passive", *systems]:
        member = ({"system": sid, "spring_scale": 1.0, "damper_scale": 1.0} if sid == "passive" else
                  {"system": sid, **{k: float(getattr(case.weights_of(get(sid)), k)) for k in WEIGHT_KEYS}})
        row = evaluate_on_grids(member, case, fine, params["speed"], params["preview_time"])
        rows.append({"system": sid, **{k: member.get(k, np.nan) for k in WEIGHT_KEYS}, **row})
    return pd.DataFrame(rows)


def convergence(evaluated, points, case, fine, params: Mapping[str, Any]):
    """The study's grid ``case`` against the pipeline's ``fine`` (:func:`halfcar.analysis.fronts.grid_check`)."""
    from ..analysis.fronts import grid_check

    return grid_check(evaluated, points, case, fine, params["speed"], params["preview_time"])


def pareto_table(designs):
    """The pareto table of the evaluated designs (:data:`PARETO_COLUMNS`, in the members' order; the passive rows have
    no weights and no power), and the evaluated members themselves with the same ``on_front``."""
    from ..analysis.fronts import on_front

    ok = designs[designs.status == "ok"].reset_index(drop=True)
    table = ok.reindex(columns=[c for c in PARETO_COLUMNS if c != "on_front"])
    table["on_front"] = on_front(table)
    return table, ok.assign(on_front=table.on_front)
