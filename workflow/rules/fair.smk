# The fair comparison (beyond the paper), from the tracked snapshot of the weights study (rule study_fronts in
# studies.smk; ISO 2631-1's Wk weighting table is written by rule passive).
from halfcar.glue.dag import FRONTS_SNAPSHOT

if FRONTS_TABLES:

    FRONTS_SNAPSHOT_FILES = dict(pareto=PLAN.snapshot_file("pareto"), points=PLAN.snapshot_file("pareto_points"),
                                 convergence=f"{FRONTS_SNAPSHOT}/convergence.csv", resolution=PLAN.snapshot_file("pareto_resolution"),
                                 provenance=f"{FRONTS_SNAPSHOT}/provenance.json")

    rule fair_comparison:
        """The weights study's snapshot in the paper run: its pareto table and point designs copied into the tables,
        and the fair comparison's answers computed from them (the wording rules' thresholds)."""
        priority: 10  # the report waits for it: before the figure jobs
        message:
            "the fair comparison: fronts from the weights study's snapshot"
        input:
            code=code_of("fair_comparison"),
            **{key: ancient(path) for key, path in FRONTS_SNAPSHOT_FILES.items()},
            wording_rules=DATA["wording_rules"],
        output:
            pareto=FRONTS_TABLES["pareto"],
            points=FRONTS_TABLES["pareto_points"],
            convergence=FRONTS_TABLES["pareto_convergence"],
            resolution=FRONTS_TABLES["pareto_resolution"],
            answers=FRONTS_TABLES["fair_comparison"],
            fronts=FRONTS_TABLES["pareto_fronts"],
        params:
            snapshot=tracked(FRONTS_SNAPSHOT_FILES.values()),
        log:
            f"{LOGS}/fair_comparison.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/fair_comparison.py"
