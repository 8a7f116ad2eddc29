# Speed sweeps (Fig 6) and preview-time sweeps (Fig 8), vectorised over frequency inside each job.
# fanout: per_system gives one job per system and sweep (a cluster, the SLURM profile); grouped one job for
# all (each sweep job took about a second, and every reader of one, Fig 6's and Fig 8's figure jobs and the ledger,
# reads both). params.sweeps lists (kind, system) in the order of the outputs.
SWEEP_INPUTS = dict(code=code_of("sweeps"), preflight=PREFLIGHT, vehicle=DATA["vehicle"], road=DATA["road"])

if config["fanout"] == "per_system":
    ONE_SYSTEM = dict(weights=lambda wc: weights_of([wc.system]), weights_file=DATA["weights"])  # the job's system
    SPEED_SWEEP_PARAMS = dict(**CASE, **settings("speeds", "preview_time"), **ONE_SYSTEM)
    PREVIEW_SWEEP_PARAMS = dict(**CASE, **settings("speed", "preview_times"), **ONE_SYSTEM)

    rule speed_sweep:
        """RMS of one system against speed, three modes; one design per speed."""
        message:
            "speed sweep of {wildcards.system}"
        input:
            **SWEEP_INPUTS,
        output:
            PLAN.path("speed_sweeps"),
        wildcard_constraints:
            system="|".join(PLAN.speed_systems),
        params:
            **SPEED_SWEEP_PARAMS,
            sweeps=lambda wc: [("speed", wc.system)],
        log:
            f"{LOGS}/speed_sweep_{{system}}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/sweeps.py"

    rule preview_sweep:
        """RMS of one look-ahead system against preview time, three modes; the gains do not depend on t_p."""
        message:
            "preview-time sweep of {wildcards.system}"
        input:
            **SWEEP_INPUTS,
        output:
            PLAN.path("preview_sweeps"),
        wildcard_constraints:
            system="|".join(PLAN.preview_systems),
        params:
            **PREVIEW_SWEEP_PARAMS,
            sweeps=lambda wc: [("preview", wc.system)],
        log:
            f"{LOGS}/preview_sweep_{{system}}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/sweeps.py"

else:
    SWEEPS_PARAMS = dict(**CASE, **settings("speed", "speeds", "preview_time", "preview_times"),
                         sweeps=[("speed", s) for s in PLAN.speed_systems] + [("preview", s) for s in PLAN.preview_systems],
                         **design_params(dict.fromkeys(PLAN.speed_systems + PLAN.preview_systems)))

    rule sweeps:
        """RMS of every swept system against speed and of every look-ahead system against preview time, three
        modes; one design per system and speed, the look-ahead gains independent of t_p."""
        message:
            "speed and preview-time sweeps"
        priority: 10  # started with rule nominal: the head of the other long chain (the sweeps' figures, the report)
        input:
            **SWEEP_INPUTS,
        output:
            PLAN.files("speed_sweeps") + PLAN.files("preview_sweeps"),
        params:
            **SWEEPS_PARAMS,
        log:
            f"{LOGS}/sweeps.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/sweeps.py"
