"""A named run's car against the paper's car on the same road: the paper's car judged on the run's road and speed
(its whole ledger, by the code of the robustness studies), the road's own effect, and the conclusions whose
verdict differs between the two cars."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ..analysis.road_tables import road_effect
from ..model.case import Case, RunSettings
from ..model.params import load_bump, load_road, read_yaml_document
from ..model.systems import load_systems
from .robustness import car_ledger
from .wording import load_rules


def verdict_changes(yours: pd.DataFrame, theirs: pd.DataFrame, names: tuple[str, str] = ("yours", "paper_car")) -> pd.DataFrame:
    """The rows whose verdict differs between two ledgers of the same statements.

    Parameters
    ----------
    yours, theirs : pandas.DataFrame
        Ledgers with at least the columns ``id`` and ``verdict``: the claim rows of ``claims.csv``, or one row per
        statement; the same ids in both.
    names : tuple of str
        Suffixes of the two ledgers' columns in the result.

    Returns
    -------
    pandas.DataFrame
        One row per id whose verdicts differ, in the order of ``yours``: ``id``, then every other column of both
        ledgers, suffixed ``_<name>`` (``verdict_yours``, ``verdict_paper_car``). Empty when no verdict differs.

    Raises
    ------
    ValueError
        If the two ledgers do not hold the same ids (they were judged by different claims files).
    """
    if set(yours.id) != set(theirs.id) or yours.id.duplicated().any() or theirs.id.duplicated().any():
        raise ValueError("the two ledgers must hold the same ids, once each")
    both = yours.merge(theirs, on="id", how="left", suffixes=tuple(f"_{n}" for n in names))
    return both[both[f"verdict_{names[0]}"] != both[f"verdict_{names[1]}"]].reset_index(drop=True)


def paper_car_tables(files: Mapping[str, Any], case: Case, settings: RunSettings) -> dict[str, pd.DataFrame]:
    """The paper's car on a named run's road, for the run's report.

    Parameters
    ----------
    files : mapping
        The rule's input files by name: ``paper_road`` (the paper's road file), ``bump``, ``claims`` and
        ``wording_rules``.
    case : halfcar.Case
        The paper's vehicle and weights on the run's road, with the run's readings and frequency grid.
    settings : halfcar.RunSettings
        The run's speeds (m/s) and preview times (s); the nominal point is ``settings.speed``.

    Returns
    -------
    dict of pandas.DataFrame
        ``table4`` (passive modes), ``table5`` (passive RMS), ``rms`` (every system in every mode at the nominal
        speed) and ``claims`` (the whole ledger, the columns of ``claims.csv``) of the paper's car on the run's
        road; ``road_effect``: the paper's passive car on the paper's road against the run's road
        (:func:`halfcar.analysis.road_tables.road_effect`).
    """
    ledger, t = car_ledger(case, load_bump(files["bump"]), settings, load_systems(), read_yaml_document(files["claims"], "claims"),
                           load_rules(files["wording_rules"]))
    return {"table4": t["table4"], "table5": t["table5"], "rms": t["rms"], "claims": ledger,
            "road_effect": road_effect(case, load_road(files["paper_road"]), settings.speed)}
