# Studies: populations of cars, or of readings (data/studies/<name>.yaml), fanned out in chunks of
# chunk_size members, aggregated into report/studies/<name>/. `snakemake -c2 study_<name>`.
from halfcar.glue.studies import READINGS, WEIGHTS, load_study, study_names

STUDIES = {name: load_study(f"data/studies/{name}.yaml", config) for name in study_names()}
# Populations of cars and the reading search here; the weights studies (trade-off fronts) in fair.smk.
CAR_STUDIES = {name: s for name, s in STUDIES.items() if s["population"]["kind"] != WEIGHTS}
STUDY_DATA = {key: DATA[key] for key in ("vehicle", "road", "weights", "bump", "claims", "wording_rules", "ambiguities")}


STUDY_CHUNK_PARAMS = dict(**CASE, **NOMINAL, **settings("speeds", "preview_times", "rho_r_candidates"), **BUMP)


rule study_chunk:
    """One chunk of a study's members: every member's ledger verdicts and headline improvements."""
    message:
        "study {wildcards.study}: chunk {wildcards.chunk}"
    input:
        code=code_of("study_chunk"),
        study="data/studies/{study}.yaml",
        **STUDY_DATA,
    output:
        verdicts=PLAN.path("study_verdicts"),
        cars=PLAN.path("study_cars"),
    wildcard_constraints:
        study="|".join(CAR_STUDIES) or "none",
        chunk=r"\d+",
    params:
        **STUDY_CHUNK_PARAMS,
        chunk=lambda wc: int(wc.chunk),
    log:
        f"{LOGS}/study_{{study}}_chunk_{{chunk}}.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/study_chunk.py"


for _name, _study in CAR_STUDIES.items():
    _folder = PLAN.path("study_folder", study=_name)
    if _study["population"]["kind"] == READINGS:
        _params = dict(**CASE, **settings("rho_r_candidates"), name=_name, data_keys=list(DATA), git=GIT, settings=SETTINGS)

        rule:
            name:
                f"study_{_name}"
            message:
                f"study {_name}: the diagnosis of every failing row, the rho_R profile, figure and report"
            input:
                code=code_of("study_diagnosis"),
                study=f"data/studies/{_name}.yaml",
                verdicts=study_chunks(_name, "verdicts"),
                cars=study_chunks(_name, "cars"),
                template="report/templates/diagnosis.j2",
                **DATA,
            output:
                diagnosis=f"{_folder}/diagnosis.csv",
                effects=f"{_folder}/diagnosis_readings.csv",
                profile=f"{_folder}/rho_r_profile.csv",
                joint=f"{_folder}/rho_r_joint.csv",
                variants=f"{_folder}/variants.csv",
                verdicts=f"{_folder}/verdicts.csv",
                png=f"{_folder}/rho_r_profile.png",
                pdf=f"{_folder}/rho_r_profile.pdf",
                md=f"{_folder}/report.md",
                provenance=f"{_folder}/provenance.json",
            params:
                **_params,
            log:
                f"{LOGS}/study_{_name}.log",
            conda:
                CONDA_ENV
            script:
                "../scripts/study_diagnosis.py"

    else:
        _params = dict(**CASE, **NOMINAL, **settings("rho_r_candidates"), name=_name, data_keys=list(DATA), git=GIT,
                       settings=SETTINGS)

        rule:
            name:
                f"study_{_name}"
            message:
                f"study {_name}: robustness table, figure and report"
            input:
                code=code_of("study_report"),
                study=f"data/studies/{_name}.yaml",
                verdicts=study_chunks(_name, "verdicts"),
                cars=study_chunks(_name, "cars"),
                template="report/templates/study.j2",
                **DATA,
            output:
                robustness=report(f"{_folder}/claims_robustness.csv", caption="../report/study.rst", category="Studies"),
                cars=f"{_folder}/cars.csv",
                distributions=f"{_folder}/distributions.csv",
                convergence=f"{_folder}/convergence.csv",
                png=f"{_folder}/fractions.png",
                pdf=f"{_folder}/fractions.pdf",
                dist_png=f"{_folder}/distributions.png",
                dist_pdf=f"{_folder}/distributions.pdf",
                md=f"{_folder}/report.md",
                provenance=f"{_folder}/provenance.json",
            params:
                **_params,
            log:
                f"{LOGS}/study_{_name}.log",
            conda:
                CONDA_ENV
            script:
                "../scripts/study_report.py"
