# The fair comparison (beyond the paper): the weights studies and their fronts (ISO 2631-1's Wk weighting
# table is written by rule passive).

# Weights studies (data/studies/<name>.yaml with population kind weights): (system, weights) designs and passive
# cars, fanned out in chunks of chunk_size, aggregated into report/studies/<name>/. `snakemake -c2 study_<name>`.
from halfcar.glue.dag import FRONTS_SNAPSHOT
from halfcar.glue.weights_study import DATA_KEYS as FRONTS_DATA_KEYS

WEIGHT_STUDIES = [name for name, s in STUDIES.items() if s["population"]["kind"] == WEIGHTS]
FRONTS_DATA = {key: DATA[key] for key in FRONTS_DATA_KEYS}  # what a weights study reads: the car, the road, the weights


FRONTS_CHUNK_PARAMS = dict(**CASE, **NOMINAL)


rule fronts_chunk:
    """One chunk of a weights study's designs: each evaluated on the exact-delay road (metrics and actuator power)."""
    message:
        "study {wildcards.study}: designs, chunk {wildcards.chunk}"
    input:
        code=code_of("fronts_chunk"),
        study="data/studies/{study}.yaml",
        **FRONTS_DATA,
    output:
        PLAN.path("study_designs"),
    wildcard_constraints:
        study="|".join(WEIGHT_STUDIES) or "none",
        chunk=r"\d+",
    params:
        **FRONTS_CHUNK_PARAMS,
        chunk=lambda wc: int(wc.chunk),
    log:
        f"{LOGS}/study_{{study}}_chunk_{{chunk}}.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/fronts_chunk.py"


for _name in WEIGHT_STUDIES:
    _folder = PLAN.path("study_folder", study=_name)
    _params = dict(**CASE, **NOMINAL, name=_name, data_keys=list(FRONTS_DATA_KEYS), git=GIT, settings=SETTINGS)

    rule:
        name:
            f"study_{_name}"
        message:
            f"study {_name}: the pareto table, the point designs, the grid check, the fronts figure and report"
        input:
            code=code_of("fronts_report"),
            study=f"data/studies/{_name}.yaml",
            chunks=study_chunks(_name, "designs"),
            template="report/templates/fronts.j2",
            **FRONTS_DATA,
        output:
            pareto=f"{_folder}/pareto_v{V}.csv",
            points=f"{_folder}/points_v{V}.csv",
            designs=f"{_folder}/designs.csv",
            convergence=f"{_folder}/convergence.csv",
            png=f"{_folder}/fronts.png",
            pdf=f"{_folder}/fronts.pdf",
            md=f"{_folder}/report.md",
            provenance=f"{_folder}/provenance.json",
        params:
            **_params,
        log:
            f"{LOGS}/study_{_name}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/fronts_report.py"


if FRONTS_TABLES:

    rule fair_comparison:
        """The weights study's snapshot in the paper run: its pareto table and point designs copied into the tables,
        and the fair comparison's answers computed from them (the wording rules' thresholds)."""
        message:
            "the fair comparison: fronts from the weights study's snapshot"
        input:
            code=code_of("fair_comparison"),
            preflight=PREFLIGHT,
            pareto=ancient(PLAN.snapshot_file("pareto")),
            points=ancient(PLAN.snapshot_file("pareto_points")),
            convergence=ancient(f"{FRONTS_SNAPSHOT}/convergence.csv"),
            provenance=ancient(f"{FRONTS_SNAPSHOT}/provenance.json"),
            wording_rules=DATA["wording_rules"],
        output:
            pareto=FRONTS_TABLES["pareto"],
            points=FRONTS_TABLES["pareto_points"],
            convergence=FRONTS_TABLES["pareto_convergence"],
            answers=FRONTS_TABLES["fair_comparison"],
        log:
            f"{LOGS}/fair_comparison.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/fair_comparison.py"
