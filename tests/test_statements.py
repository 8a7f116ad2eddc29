"""The judgement (halfcar.evidence.statements): one row per statement, judged in paper mode, classed by the reading
search's diagnosis, on small made-up ledgers."""

from __future__ import annotations

import pandas as pd

from halfcar.evidence.statements import AMBIGUOUS, CONTRADICTS, NOT_DIAGNOSED, readable, statements, summary
from halfcar.evidence.wording import NOT, PARTLY, REPRODUCED

DOC = {"claims": [{"id": i, "name": f"name of {i}", "where": "Fig 1", "claim": f"sentence {i}", "rule": "about"}
                  for i in ("t", "a", "b", "c", "d", "e")]}


def row(rid, verdict, previous=None, basis="validated"):
    return {"id": rid, "verdict": verdict, "verdict_previous": previous or verdict, "basis": basis, "evidence": f"why {rid}",
            "evidence_value": 1.0, "evidence_unit": "%"}


LEDGER = pd.DataFrame([
    row("t", REPRODUCED),  # no road
    *[row(f"a@{m}", v) for m, v in (("paper", REPRODUCED), ("pade", REPRODUCED), ("exact", NOT))],
    *[row(f"b@{m}", v, NOT) for m, v in (("paper", PARTLY), ("pade", NOT), ("exact", NOT))],
    *[row(f"c@{m}", NOT) for m in ("paper", "pade", "exact")],
    *[row(f"d@{m}", NOT, basis="calibrated") for m in ("paper", "pade", "exact")],
    *[row(f"e@{m}", v, PARTLY) for m, v in (("paper", NOT), ("pade", REPRODUCED), ("exact", REPRODUCED))],
])
DIAGNOSIS = pd.DataFrame([
    {"id": "t", "class": REPRODUCED, "flips_under": "A3=x:y", "explained_by": ""},
    {"id": "a@paper", "class": REPRODUCED, "flips_under": "", "explained_by": ""},
    {"id": "b@paper", "class": "explained by a reading", "flips_under": "", "explained_by": "A4=k:v"},
    {"id": "c@paper", "class": "unexplained", "flips_under": "", "explained_by": ""},
])


def test_a_statement_is_its_paper_mode_row_and_the_roads_are_columns():
    st = statements(LEDGER, DOC, DIAGNOSIS).set_index("id")
    assert list(st.index) == ["t", "a", "b", "c", "d", "e"]
    assert (st.loc["a", "verdict"], st.loc["a", "verdict_pade"], st.loc["a", "verdict_exact"]) == (REPRODUCED, REPRODUCED, NOT)
    assert (st.loc["t", "verdict_pade"], st.loc["t", "verdict_exact"]) == ("", "")
    assert st.loc["b", "evidence"] == "why b@paper" and st.loc["b", "name"] == "name of b"


def test_the_classes_follow_the_diagnosis_and_the_calibrations():
    st = statements(LEDGER, DOC, DIAGNOSIS).set_index("id")
    assert dict(st["class"]) == {"t": REPRODUCED, "a": REPRODUCED, "b": AMBIGUOUS, "c": CONTRADICTS, "d": "calibrated",
                                 "e": NOT_DIAGNOSED}  # e's row is not in the (stale) diagnosis
    assert st.loc["b", "explained_by"] == "A4=k:v" and st.loc["t", "fragile_under"] == "A3=x:y"
    without = statements(LEDGER, DOC).set_index("id")
    assert set(without.loc[["b", "c", "e"], "class"]) == {NOT_DIAGNOSED}


def test_the_headline_counts_statements_once_and_lists_what_a_revision_moved():
    s = summary(readable(statements(LEDGER, DOC, DIAGNOSIS)))
    assert s["n"] == 5 and s["n_calibrated"] == 1
    assert s["classes"] == {REPRODUCED: 2, AMBIGUOUS: 1, CONTRADICTS: 1, NOT_DIAGNOSED: 1}
    assert s["verdicts"] == {REPRODUCED: 2, PARTLY: 1, NOT: 2} and s["previous"] == {REPRODUCED: 2, PARTLY: 1, NOT: 2}
    assert (s["robust"], s["fragile"]) == (1, 1)
    assert s["exact_road"] == {"n": 1, "holds": 0}  # a holds in paper mode but not on the exact road; t has no road
    assert [r["id"] for r in s["moved_up"]] == ["b"] and [r["id"] for r in s["moved_down"]] == ["e"]
