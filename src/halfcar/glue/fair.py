"""The paper run's fair comparison (rule ``fair_comparison``): the weights study's snapshot copied into the run's
tables, and the questions of :func:`halfcar.analysis.fronts.questions` answered from it.

Apart from :mod:`halfcar.glue.fronts` (which runs the weights study) so that the rule's code inputs are only what it
runs: the study's machinery, its settings checks and its figures are not among them.
"""

from __future__ import annotations


def fair_thresholds(rules) -> dict[str, float]:
    """The wording rules' thresholds the fair comparison's answers use (%, of :class:`~halfcar.evidence.wording.Rules`):
    the tie of 'better', the threshold of 'significant', the tolerance of 'comparable'."""
    return {"better": rules.tie_pct, "significant": rules["significant"]["threshold_pct"],
            "comparable": rules["comparable"]["tolerance_pct"]}


def write_fair_comparison(inputs, outputs, log) -> None:
    """The paper run's fair comparison: the weights study's pareto table, point designs and grid check (from its tracked
    snapshot) copied into the run's tables, the fronts its figure draws, and every question of
    :func:`halfcar.analysis.fronts.questions` answered from them, with the thresholds of the wording rules (the tie
    of 'better', 'significant', 'comparable')."""
    import pandas as pd

    from ..analysis.fronts import answers, staircases
    from ..evidence.wording import load_rules
    from ..model.systems import load_systems
    from .io import write_csv

    pareto, points = pd.read_csv(inputs.pareto), pd.read_csv(inputs.points)
    table = answers(pareto, points, fair_thresholds(load_rules(inputs.wording_rules)), load_systems())
    write_csv(outputs.pareto, pareto, allow_missing=True)
    write_csv(outputs.points, points, allow_missing=True)
    write_csv(outputs.convergence, pd.read_csv(inputs.convergence), allow_missing=True)
    write_csv(outputs.resolution, pd.read_csv(inputs.resolution), allow_missing=True)
    write_csv(outputs.answers, table, allow_missing=True)
    write_csv(outputs.fronts, staircases(pareto, points), allow_missing=True)
    log.info("%d designs, %d questions", len(pareto), len(table))
