"""The slow-active rho_R, fitted to a declared subset of the paper's claims (ambiguity A1).

Table 6 prints one rho_R (1.3e-4, for force inputs in N); the slow-active
input is a displacement demand in m, so its weight is not given. Each
candidate value is scored on the ``fit`` claims of ``claims.yaml`` only: the
score is the sum over their rows (every evaluation mode) of the distance of
our value from the paper's, in units of the half-width of the claim's
reproduced band (``-margin / half-width``; below 0 inside the band). The
lowest score wins (ties: the smaller rho_R). The same code then fits the
``held_out`` claims instead, so the register shows how the choice and the
verdicts move when the roles of the two subsets are swapped.
"""

from __future__ import annotations

import math
from typing import Any, Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

from ..model.case import Case
from ..analysis.evaluation import EVALUATION_MODES, speed_sweep
from ..model.systems import System
from .claims import Tables, check_claims
from .claims_file import searched_calibration, swept_systems
from .wording import Rules

FIT, HELD_OUT = "fit", "held_out"


def half_width(claim: Mapping[str, Any], rules: Rules) -> float:
    """Half-width of a claim's reproduced band, in its unit (the scale of the calibration score)."""
    rule = claim["rule"]
    p = rules.params.get(rule, {})
    if rule == "in_range":
        return (claim["range"][1] - claim["range"][0]) / 2.0
    if rule in ("about", "up_to", "limited_to"):
        return max(p["tolerance_rel"] * abs(claim["paper_value"]), p["floor"])
    if rule in ("negligible", "comparable"):
        return p["tolerance_pct"]
    if rule == "printed_value":
        return p["tolerance_rel"] * abs(claim["paper_value"])
    if rule == "significant":
        return p["threshold_pct"]
    if rule == "more_than":
        return abs(claim["paper_value"])
    return max(rules.tie_pct, 1.0)


def subsets(document: Mapping[str, Any]) -> tuple[set[str], set[str]]:
    """The claim ids rho_R is fitted to and those it predicts (the searched calibration of the claims file)."""
    cal = searched_calibration(document)
    return set(cal.get(FIT, [])), set(cal.get(HELD_OUT, []))


def sweep_tables(case: Case, speeds: Iterable[float], systems: Mapping[str, System], ids: Sequence[str],
                 document: Mapping[str, Any], reference: Mapping[str, pd.DataFrame] | None = None) -> dict[str, pd.DataFrame]:
    """Speed sweeps of the systems the claims ``ids`` read (``reference`` supplies those that do not depend on rho_R)."""
    out = dict(reference or {})
    for sid in swept_systems(document, set(ids))["speed"]:
        if sid not in out:
            out[sid] = speed_sweep(systems[sid], case, speeds)
    return out


def score(ledger: pd.DataFrame, document: Mapping[str, Any], rules: Rules) -> float:
    """The sum over the ledger's rows of ``-margin / half-width``."""
    claims = {c["id"]: c for c in document["claims"]}
    total = 0.0
    for r in ledger.itertuples(index=False):
        base = r.id.split("@")[0]
        total += -float(r.margin) / half_width(claims[base], rules) if math.isfinite(r.margin) else 1e6
    return total


def search(case: Case, candidates: Iterable[float], speeds: Iterable[float], document: Mapping[str, Any], rules: Rules,
           systems: Mapping[str, System]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Score every candidate on both subsets (the calibration claims read only the speed sweeps).

    Returns the search table (one row per candidate and subset) and the rows
    of the calibration claims under each candidate (long).
    """
    speeds = list(speeds)
    fit, held = subsets(document)
    # the passive car and the fully active designs do not depend on the slow-active rho_R
    fixed = {sid: speed_sweep(systems[sid], case, speeds) for sid in swept_systems(document, fit | held)["speed"]
             if systems[sid].plant != "slow_active"}
    rows, details = [], []
    for rho in candidates:
        c = case.with_weight("slow_active", rhoR=float(rho))
        sweeps = sweep_tables(c, speeds, systems, sorted(fit | held), document, fixed)
        tables = Tables.from_frames(systems, speed=sweeps)
        ledger = check_claims(document, tables, rules, EVALUATION_MODES, only=fit | held)
        ledger.insert(0, "rhoR", float(rho))
        details.append(ledger)
        for subset, ids in ((FIT, fit), (HELD_OUT, held)):
            part = ledger[ledger.id.str.split("@").str[0].isin(ids)]
            rows.append({"rhoR": float(rho), "subset": subset, "score": score(part, document, rules),
                         "reproduced": int((part.verdict == "reproduced").sum()), "rows": len(part)})
    return pd.DataFrame(rows), pd.concat(details, ignore_index=True)


def best(search_table: pd.DataFrame, subset: str = FIT) -> float:
    """The candidate with the lowest score on ``subset`` (ties: the smaller rho_R)."""
    part = search_table[search_table.subset == subset].sort_values(["score", "rhoR"])
    return float(part.rhoR.iloc[0])


def held_out_check(search_table: pd.DataFrame, details: pd.DataFrame) -> pd.DataFrame:
    """For each way round (fit on one subset, predict the other): the chosen rho_R and every calibration row's verdict."""
    out = []
    for fitted, predicted in ((FIT, HELD_OUT), (HELD_OUT, FIT)):
        rho = best(search_table, fitted)
        chosen = details[np.isclose(details.rhoR, rho)]
        for r in chosen.itertuples(index=False):
            fitted_row = (r.basis == "calibrated") == (fitted == FIT)
            out.append({"fitted_on": fitted, "rhoR": rho, "id": r.id, "role": "fitted" if fitted_row else "predicted",
                        "reproduced_value": r.reproduced_value, "verdict": r.verdict, "margin": r.margin})
    return pd.DataFrame(out)

