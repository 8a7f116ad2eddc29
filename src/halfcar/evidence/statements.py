"""The judgement: one row per statement of the paper, judged on the paper's own method.

The ledger (:mod:`halfcar.evidence.claims`) holds the cases behind each statement: one row per claim and,
where the evaluation road matters, one per road (``@paper``, ``@pade``, ``@exact``). A statement is the
claim itself. Its verdict is the paper-mode row's (each design on its own design road, as eqs 84-88
evaluate it), or the only row of a claim without a road (Tables 4-5, the bump); the Padé and exact-delay
roads are columns of robustness. Its class:

* ``calibrated``: a choice the paper leaves open was fitted to it (data/paper/claims.yaml); not counted;
* ``reproduced``: its verdict is reproduced;
* ``ambiguous``: it fails under the declared readings, and a reading the register lists as plausible, that
  the text does not contradict and that is no calibration re-fitted, reproduces it without making the whole
  ledger worse (the reading search's ``explained by a reading``);
* ``contradicts the paper's model``: it fails under the declared readings and no such reading reproduces
  it; its evidence says by how much.

A reproduced statement is *fragile* when some plausible reading turns it (the search's ``flips_under``).
"""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from .claims import CALIBRATED
from .wording import NOT, PARTLY, REPRODUCED

AMBIGUOUS, CONTRADICTS, NOT_DIAGNOSED = "ambiguous", "contradicts the paper's model", "not diagnosed"
CLASSES = (REPRODUCED, AMBIGUOUS, CONTRADICTS, CALIBRATED)
ROADS = ("paper", "pade", "exact")
STATEMENT_COLUMNS = ["id", "name", "section", "sentence", "rule", "basis", "verdict", "verdict_pade", "verdict_exact", "class",
                     "evidence", "evidence_value", "evidence_unit", "verdict_previous", "fragile_under", "explained_by"]
EXPLAINED = "explained by a reading"  # the reading search's class (halfcar.evidence.diagnosis)


def _rows_of(ledger: pd.DataFrame) -> dict[str, dict[str, pd.Series]]:
    """Each claim's ledger rows by road (``""``: the row of a claim without a road)."""
    out: dict[str, dict[str, pd.Series]] = {}
    for _, r in ledger.iterrows():
        cid, _, road = str(r.id).partition("@")
        out.setdefault(cid, {})[road] = r
    return out


def statements(ledger: pd.DataFrame, document: Mapping[str, Any], diagnosis: pd.DataFrame | None = None) -> pd.DataFrame:
    """The statements table (:data:`STATEMENT_COLUMNS`, in the claims file's order) from the ledger, the claims
    ``document`` and, when there is one, the reading search's ``diagnosis`` of the ledger's rows (matched to
    today's verdicts: :func:`halfcar.evidence.diagnosis.matched_to_ledger`). Without a diagnosis a failing
    statement cannot be told ambiguous from contradicting: its class is ``not diagnosed``."""
    rows = _rows_of(ledger)
    diag = diagnosis.set_index("id") if diagnosis is not None else None
    out = []
    for claim in document["claims"]:
        by_road = rows.get(claim["id"])
        if not by_road:
            continue
        main = by_road.get("paper", by_road.get(""))
        record = {"id": claim["id"], "name": claim.get("name", claim["id"]), "section": claim.get("where", ""),
                  "sentence": claim["claim"], "rule": claim["rule"], "basis": main.basis, "verdict": main.verdict,
                  "verdict_pade": by_road["pade"].verdict if "pade" in by_road else "",
                  "verdict_exact": by_road["exact"].verdict if "exact" in by_road else "",
                  "evidence": main.evidence, "evidence_value": main.evidence_value, "evidence_unit": main.evidence_unit,
                  "verdict_previous": main.verdict_previous, "fragile_under": "", "explained_by": ""}
        found = diag.loc[main.id] if diag is not None and main.id in diag.index else None
        if main.basis == CALIBRATED:
            record["class"] = CALIBRATED
        elif main.verdict == REPRODUCED:
            record["class"] = REPRODUCED
            if found is not None:
                record["fragile_under"] = _text(found.get("flips_under", ""))
        elif found is None or found["class"] == NOT_DIAGNOSED:
            record["class"] = NOT_DIAGNOSED
        elif found["class"] == EXPLAINED:
            record.update({"class": AMBIGUOUS, "explained_by": _text(found.get("explained_by", ""))})
        else:
            record["class"] = CONTRADICTS
        out.append(record)
    return pd.DataFrame(out, columns=STATEMENT_COLUMNS)


TEXT_COLUMNS = ("verdict_pade", "verdict_exact", "fragile_under", "explained_by", "evidence", "evidence_unit", "verdict_previous")


def readable(table: pd.DataFrame) -> pd.DataFrame:
    """The statements table as read back from its CSV file, its missing words empty again."""
    return table.assign(**{c: table[c].map(_text) for c in TEXT_COLUMNS})


def _text(value: Any) -> str:
    return "" if value is None or (isinstance(value, float) and value != value) else str(value)


def summary(table: pd.DataFrame) -> dict:
    """The headline of the statements table: counts of the counted (not calibrated) statements by class and by
    verdict; how many reproduced ones are robust (no plausible reading turns them) and how many hold on the
    exact-delay road too; the counts under the rules' previous revision, and every statement that moved."""
    counted = table[table.basis != CALIBRATED]
    reproduced = counted[counted["class"] == REPRODUCED]
    on_road = reproduced[reproduced.verdict_exact != ""]
    previous = {v: int((counted.verdict_previous == v).sum()) for v in (REPRODUCED, PARTLY, NOT)}
    moved = counted[counted.verdict != counted.verdict_previous]
    return {
        "n": len(counted), "n_calibrated": int((table.basis == CALIBRATED).sum()),
        "classes": {c: int((counted["class"] == c).sum()) for c in (*CLASSES[:3], NOT_DIAGNOSED)},
        "verdicts": {v: int((counted.verdict == v).sum()) for v in (REPRODUCED, PARTLY, NOT)},
        "robust": int((reproduced.fragile_under == "").sum()), "fragile": int((reproduced.fragile_under != "").sum()),
        "exact_road": {"n": len(on_road), "holds": int((on_road.verdict_exact == REPRODUCED).sum())},
        "pade_road": {"n": len(on_road), "holds": int((on_road.verdict_pade == REPRODUCED).sum())},
        "previous": previous,
        "moved_up": [r for r in moved.to_dict("records") if _rank(r["verdict"]) > _rank(r["verdict_previous"])],
        "moved_down": [r for r in moved.to_dict("records") if _rank(r["verdict"]) < _rank(r["verdict_previous"])],
    }


def _rank(verdict: str) -> int:
    return {NOT: 0, PARTLY: 1, REPRODUCED: 2}.get(verdict, -1)
