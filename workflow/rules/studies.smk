# Studies (data/studies/<name>.yaml): populations of cars, the reading search, or (system, weights) designs,
# fanned out in chunks of chunk_size members and aggregated by one rule, study_<name>, into report/studies/<name>/.
# What a kind of study reads and writes is halfcar.glue.studies.STUDY_KINDS; its files, workflow/paths.yaml.
# `snakemake -c2 study_<name>`.
from halfcar.glue.studies import STUDY_FILE, STUDY_KINDS, kind_of, load_study, study_names

STUDIES = {name: load_study(STUDY_FILE.format(study=name), config) for name in study_names()}
STUDY_KIND = {name: kind_of(s) for name, s in STUDIES.items()}
# The studies whose chunks each chunk rule makes.
CHUNKED_BY = {rule: [n for n, kind in STUDY_KIND.items() if STUDY_KINDS[kind].chunk_rule == rule]
              for rule in ("study_chunk", "fronts_chunk")}
STUDY_DATA = {key: DATA[key] for key in ("vehicle", "road", "weights", "bump", "claims", "wording_rules", "ambiguities")}


STUDY_CHUNK_PARAMS = dict(**CASE, **NOMINAL, **settings("speeds", "preview_times", "rho_r_candidates"), **BUMP)


rule study_chunk:
    """One chunk of a study's members: every member's ledger verdicts and headline improvements."""
    message:
        "study {wildcards.study}: chunk {wildcards.chunk}"
    input:
        code=code_of("study_chunk"),
        study=STUDY_FILE,
        **STUDY_DATA,
    output:
        verdicts=PLAN.path("study_verdicts"),
        cars=PLAN.path("study_cars"),
    wildcard_constraints:
        study="|".join(CHUNKED_BY["study_chunk"]) or "none",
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


FRONTS_CHUNK_PARAMS = dict(**CASE, **NOMINAL)


rule fronts_chunk:
    """One chunk of a weights study's designs: each evaluated on the exact-delay road (metrics and actuator power)."""
    message:
        "study {wildcards.study}: designs, chunk {wildcards.chunk}"
    input:
        code=code_of("fronts_chunk"),
        study=STUDY_FILE,
        **{key: DATA[key] for key in STUDY_KINDS["weights"].data},
    output:
        PLAN.path("study_designs"),
    wildcard_constraints:
        study="|".join(CHUNKED_BY["fronts_chunk"]) or "none",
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


for _name, _kind in STUDY_KIND.items():
    _how = STUDY_KINDS[_kind]
    _params = dict(**CASE, **settings(*_how.settings), name=_name, kind=_kind, data_keys=list(_how.data), git=GIT,
                   settings=SETTINGS)

    rule:
        name:
            f"study_{_name}"
        message:
            f"study {_name}: {_how.message}"
        input:
            code=code_of("study"),
            study=STUDY_FILE.format(study=_name),
            **{key: study_chunks(_name, path_key) for key, path_key in _how.chunks.items()},
            template=f"report/templates/{_how.template}.j2",
            **{key: DATA[key] for key in _how.data},
        output:
            **study_outputs(_name, _how),
        params:
            **_params,
        log:
            f"{LOGS}/study_{_name}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/study.py"
