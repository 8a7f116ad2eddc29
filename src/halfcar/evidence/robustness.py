"""How robust the paper's conclusions are to the car: the ledger's verdicts over a population of cars.

Each car of a study is evaluated with the same functions as the pipeline
(:func:`halfcar.analysis.replicate.ledger_tables`) and judged by the same checker code
as the ledger (:func:`halfcar.evidence.claims.check_claims`); a car whose
design fails (unstable or unsolvable) is recorded with its reason and does not
stop the others.
"""

from __future__ import annotations

from typing import Any, Callable, Mapping, Sequence

import pandas as pd

from ..model.case import Case
from ..model.criteria import CRITERIA
from ..analysis.engine import SpectrumError
from ..analysis.intervals import wilson_interval
from ..model.params import Bump, InputError
from ..model.case import RunSettings
from ..analysis.replicate import ledger_tables
from ..analysis.simulate import StepError
from ..control.synthesis import SynthesisError
from ..model.systems import System
from .calibration import FIT, best, search
from .claims import VALIDATED, Tables, check_claims
from .claims_file import compared_systems, swept_systems
from .wording import REPRODUCED, Rules

FAILURES = (SynthesisError, SpectrumError, StepError, InputError, ValueError, ArithmeticError)
HEADLINE_MODE = "exact"


def car_ledger(case: Case, bump: Bump, settings: RunSettings, systems: Mapping[str, System], document: Mapping[str, Any],
               rules: Rules) -> tuple[pd.DataFrame, dict]:
    """The whole ledger of one car (the columns of ``claims.csv``) and the tables it was judged on
    (:func:`halfcar.analysis.replicate.ledger_tables`: ``table4``, ``table5``, ``rms``, ...); the sweeps and bump runs
    are those the claims read. Speeds in m/s, preview times in s, as ``settings`` gives them."""
    swept = swept_systems(document)
    t = ledger_tables(case, bump, settings, systems, list(systems), swept["speed"], swept["preview"], swept["bump"])
    tables = Tables.from_frames(systems, t["table4"], t["table5"], t["rms"], t["psd"], t["speed"], t["preview"], t["bump"])
    return check_claims(document, tables, rules), t


def evaluate_car(case: Case, bump: Bump, settings: RunSettings, systems: Mapping[str, System], document: Mapping[str, Any],
                 rules: Rules, rho_r: str = "fixed", candidates: Sequence[float] = ()) -> tuple[pd.DataFrame, dict]:
    """The ledger rows of one car (id, verdict, margin, basis) and its headline numbers (improvements over passive);
    the sweeps and bump runs are those the claims read."""
    extra = {}
    if rho_r == "recalibrate":
        table, _ = search(case, candidates, settings.speeds, document, rules, systems)
        extra["rhoR"] = best(table, FIT)
        case = case.with_weight("slow_active", rhoR=extra["rhoR"])
    ledger, t = car_ledger(case, bump, settings, systems, document, rules)
    rms = t["rms"][t["rms"]["mode"] == HEADLINE_MODE]
    shown = set(compared_systems(document))
    headline = {f"{r.system}__{c}_impr_pct": float(getattr(r, f"{c}_impr_pct"))
                for r in rms.itertuples(index=False) if r.system in shown for c in CRITERIA}
    return ledger[["id", "rule", "verdict", "margin", "basis"]], {**extra, **headline}


def evaluate_cars(cars: Sequence[tuple[str, Case]], *args, progress: Callable[[int, int, str, str], None] | None = None,
                  **kwargs) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Every car: the long verdict table (car, id, verdict, margin, basis) and one row per car (status, reason, headline).

    ``progress(done, total, car, status)`` is called after each car (``status`` ``ok`` or ``failed``), for a
    job to show how far it is; the other arguments go to :func:`evaluate_car`.
    """
    verdicts, rows = [], []
    for done, (name, case) in enumerate(cars, 1):
        try:
            ledger, headline = evaluate_car(case, *args, **kwargs)
        except FAILURES as exc:
            rows.append({"car": name, "status": "failed", "reason": f"{type(exc).__name__}: {exc}".replace("\n", " ")})
        else:
            verdicts.append(ledger.assign(car=name))
            rows.append({"car": name, "status": "ok", "reason": "", **headline})
        if progress is not None:
            progress(done, len(cars), name, rows[-1]["status"])
    columns = ["car", "id", "rule", "verdict", "margin", "basis"]
    long = pd.concat(verdicts, ignore_index=True) if verdicts else pd.DataFrame(columns=columns)
    return long[columns], pd.DataFrame(rows)


def robustness(verdicts: pd.DataFrame, basis: str = VALIDATED, confidence: float = 0.95) -> pd.DataFrame:
    """For each ledger row of ``basis``: ``id, n, holds, fraction`` (fraction of cars for which it is reproduced),
    in ledger order, with the wording rule that judged it (``printed_value`` rows compare a car's own number
    with the paper's, so they measure how far the car is from the paper's, not whether a conclusion holds)
    and the median margin. ``ci_low``, ``ci_high``: the fraction's Wilson interval at ``confidence`` (the cars are
    independent draws of the population, so the count of cars for which a row holds is binomial)."""
    sub = verdicts[verdicts.basis == basis]
    order = list(dict.fromkeys(sub.id))
    grouped = sub.groupby("id", sort=False)
    out = pd.DataFrame({"id": order})
    out["rule"] = [grouped.get_group(i).rule.iloc[0] for i in order]
    out["n"] = [int(grouped.get_group(i).shape[0]) for i in order]
    out["holds"] = [int((grouped.get_group(i).verdict == REPRODUCED).sum()) for i in order]
    out["fraction"] = out.holds / out.n
    intervals = [wilson_interval(h, n, confidence) for h, n in zip(out.holds, out.n)]
    out["ci_low"] = [lo for lo, _ in intervals]
    out["ci_high"] = [hi for _, hi in intervals]
    out["median_margin"] = [float(grouped.get_group(i).margin.median()) for i in order]
    return out


def study_tables(verdicts: pd.DataFrame, cars: pd.DataFrame, case: Case, document: Mapping[str, Any], speed: float,
                 preview_time: float, study_n_freq: int, n_freq: int, band_hz: tuple[float, float]) -> dict[str, pd.DataFrame]:
    """A study's results from its chunks' ``verdicts`` and ``cars``: the fraction of cars for which each claim holds
    (``robustness``), the cars (``cars``, an empty reason where a car did not fail), the headline improvements of
    the cars that were evaluated (``distributions``) and the study's frequency grid (``study_n_freq`` points)
    against the pipeline's (``n_freq``) on ``case``, the study's base car (``convergence``); m/s, s, Hz."""
    from ..analysis.evaluation import grid_convergence

    cars = cars.assign(reason=cars["reason"].astype(object).where(cars["reason"].notna(), ""))
    headline = [c for c in cars.columns if c.endswith("_impr_pct")]
    return {"robustness": robustness(verdicts), "cars": cars, "distributions": cars[cars.status == "ok"][["car", *headline]],
            "convergence": grid_convergence(compared_systems(document), case, speed, preview_time, study_n_freq, n_freq, band_hz)}
