# Speed sweeps (Fig 6) and preview-time sweeps (Fig 8), vectorised over frequency inside each job.
# fanout: per_system gives one job per system and sweep (a cluster); grouped one job per sweep.
SWEEP_INPUTS = dict(code=COMPUTE_CODE, preflight=PREFLIGHT, vehicle=DATA["vehicle"], road=DATA["road"], weights=DATA["weights"])

if config["fanout"] == "per_system":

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
            **CASE,
            **settings("speeds", "preview_time"),
            sweep="speed",
            systems=lambda wc: [wc.system],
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
            **CASE,
            **settings("speed", "preview_times"),
            sweep="preview",
            systems=lambda wc: [wc.system],
        log:
            f"{LOGS}/preview_sweep_{{system}}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/sweeps.py"

else:

    rule speed_sweeps:
        """RMS of every swept system against speed, three modes; one design per system and speed."""
        message:
            "speed sweeps"
        input:
            **SWEEP_INPUTS,
        output:
            PLAN.files("speed_sweeps"),
        params:
            **CASE,
            **settings("speeds", "preview_time"),
            sweep="speed",
            systems=PLAN.speed_systems,
        log:
            f"{LOGS}/speed_sweeps.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/sweeps.py"

    rule preview_sweeps:
        """RMS of every look-ahead system against preview time, three modes."""
        message:
            "preview-time sweeps"
        input:
            **SWEEP_INPUTS,
        output:
            PLAN.files("preview_sweeps"),
        params:
            **CASE,
            **settings("speed", "preview_times"),
            sweep="preview",
            systems=PLAN.preview_systems,
        log:
            f"{LOGS}/preview_sweeps.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/sweeps.py"
