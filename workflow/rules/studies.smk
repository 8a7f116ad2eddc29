# Studies: populations of cars (data/studies/<name>.yaml), fanned out in chunks of
# chunk_size cars, aggregated into report/studies/<name>/. `snakemake -c2 study_<name>`.
from halfcar.glue.studies import load_study, study_names

STUDIES = {name: load_study(f"data/studies/{name}.yaml", config["vehicle"], config["band_hz"]) for name in study_names()}
STUDY_OUT = "report/studies"


rule study_chunk:
    """One chunk of a study's cars: every car's ledger verdicts and headline improvements."""
    message:
        "study {wildcards.study}: chunk {wildcards.chunk}"
    input:
        code=sorted(set(COMPUTE_CODE + EVIDENCE_CODE + GLUE_CODE)),
        study="data/studies/{study}.yaml",
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
        bump=DATA["bump"],
        **EVIDENCE_FILES,
    output:
        verdicts=PLAN.derived("studies/{study}/chunk_{chunk}_verdicts.csv"),
        cars=PLAN.derived("studies/{study}/chunk_{chunk}_cars.csv"),
    wildcard_constraints:
        study="|".join(STUDIES) or "none",
        chunk=r"\d+",
    params:
        **CASE,
        **NOMINAL,
        **settings("speeds", "preview_times"),
        **BUMP,
        candidates=config["rho_r_candidates"],
    log:
        f"{LOGS}/study_{{study}}_chunk_{{chunk}}.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/study_chunk.py"


for _name, _study in STUDIES.items():

    rule:
        name:
            f"study_{_name}"
        message:
            f"study {_name}: robustness table, figure and report"
        input:
            code=sorted(set(REPORT_CODE + EVIDENCE_CODE + COMPUTE_CODE)),
            study=f"data/studies/{_name}.yaml",
            verdicts=[PLAN.derived(f"studies/{_name}/chunk_{i}_verdicts.csv") for i in range(_study["chunks"])],
            cars=[PLAN.derived(f"studies/{_name}/chunk_{i}_cars.csv") for i in range(_study["chunks"])],
            **DATA,
        output:
            robustness=report(f"{STUDY_OUT}/{_name}/claims_robustness.csv", caption="../report/study.rst", category="Studies"),
            cars=f"{STUDY_OUT}/{_name}/cars.csv",
            distributions=f"{STUDY_OUT}/{_name}/distributions.csv",
            convergence=f"{STUDY_OUT}/{_name}/convergence.csv",
            png=f"{STUDY_OUT}/{_name}/fractions.png",
            pdf=f"{STUDY_OUT}/{_name}/fractions.pdf",
            md=f"{STUDY_OUT}/{_name}/report.md",
            provenance=f"{STUDY_OUT}/{_name}/provenance.json",
        params:
            **CASE,
            **NOMINAL,
            name=_name,
            git=GIT,
            settings=SETTINGS,
            shown=PLAN.figure_systems["fig5"],
        log:
            f"{LOGS}/study_{_name}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/study_report.py"
