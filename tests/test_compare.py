"""Your car against the paper's car on the same road: the verdicts that differ between two ledgers, and the road's own
effect on the paper's car (a physics invariant: the model is linear in the road)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from halfcar.analysis.road_tables import road_effect
from halfcar.evidence.compare import verdict_changes
from halfcar.model.criteria import CRITERIA
from halfcar.model.params import Road


def ledger(verdicts: dict[str, str], **columns) -> pd.DataFrame:
    return pd.DataFrame({"id": list(verdicts), "verdict": list(verdicts.values()), **columns})


def test_only_the_rows_whose_verdicts_differ_in_the_order_of_the_first_ledger():
    yours = ledger({"F6-limit-17@pade": "not reproduced", "F5-ride@exact": "reproduced", "C1-damps": "partly"},
                   margin=[-1.0, 2.0, 0.1])
    theirs = ledger({"C1-damps": "reproduced", "F5-ride@exact": "reproduced", "F6-limit-17@pade": "reproduced"},
                    margin=[0.3, 1.5, 0.5])
    out = verdict_changes(yours, theirs)
    assert list(out.id) == ["F6-limit-17@pade", "C1-damps"]
    assert list(out.verdict_yours) == ["not reproduced", "partly"] and list(out.verdict_paper_car) == ["reproduced", "reproduced"]
    assert list(out.margin_yours) == [-1.0, 0.1] and list(out.margin_paper_car) == [0.5, 0.3]


def test_statement_rows_without_a_road_suffix_and_no_difference():
    """One row per statement (statements.csv: an id without @mode) works as well; equal ledgers give no row."""
    statements = ledger({"F4-marginal": "reproduced", "C2-correlation": "not reproduced"})
    assert verdict_changes(statements, statements.iloc[::-1]).empty
    out = verdict_changes(statements, ledger({"F4-marginal": "reproduced", "C2-correlation": "partly"}), names=("a", "b"))
    assert list(out.columns) == ["id", "verdict_a", "verdict_b"] and list(out.id) == ["C2-correlation"]


@pytest.mark.parametrize("theirs", [{"A": "reproduced"}, {"A": "reproduced", "B": "partly", "C": "partly"}])
def test_ledgers_of_other_statements_are_refused(theirs):
    with pytest.raises(ValueError, match="same ids"):
        verdict_changes(ledger({"A": "reproduced", "B": "partly"}), ledger(theirs))


def test_a_road_that_differs_only_in_sigma2_scales_every_rms_alike(case, road):
    """RMS is linear in the road's amplitude: sigma2 four times larger doubles every RMS, whatever the criterion."""
    rough = case.replace(road=Road(alpha=road.alpha, sigma2=4.0 * road.sigma2))
    t = road_effect(rough, road, 20.0).set_index("criterion")
    assert list(t.index) == list(CRITERIA)
    assert np.allclose(t.ratio, 2.0, rtol=1e-10) and np.allclose(t.improvement_pct, -100.0, rtol=1e-8)
    assert np.allclose(t.this_road, 2.0 * t.reference_road, rtol=1e-10)
    same = road_effect(case, road, 20.0)
    assert np.allclose(same.ratio, 1.0, rtol=1e-12) and np.allclose(same.improvement_pct, 0.0, atol=1e-9)


def test_a_road_with_another_constant_changes_each_criterion_by_its_own_factor(case, road):
    """A larger alpha moves the road filter's corner alpha v up (the same variance sigma2, spread to higher frequencies):
    the tyre deflections, excited near wheel hop, grow more than the body's suspension deflections."""
    t = road_effect(case.replace(road=Road(alpha=4.0 * road.alpha, sigma2=road.sigma2)), road, 20.0).set_index("criterion")
    assert t.ratio.max() / t.ratio.min() > 1.1
    assert t.loc["FTD", "ratio"] > t.loc["FSD", "ratio"]
