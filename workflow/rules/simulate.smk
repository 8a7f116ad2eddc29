SIMULATE_PARAMS = dict(**CASE, **BUMP, systems=PLAN.bump_systems, **design_params(PLAN.bump_systems))


rule simulate:
    """RK4 response to the sine bump (section 4.2), checked against an exact discretisation on a finer grid."""
    priority: 10  # the report waits for it: before the figure jobs
    message:
        f"sine bump at {config['bump_speed']:g} m/s (RK4)"
    input:
        code=code_of("simulate"),
        preflight=PREFLIGHT,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        bump=DATA["bump"],
    output:
        histories=PLAN.path("bump_histories"),
        peaks=REPORT_TABLES["bump_peaks"],
        integrator=REPORT_TABLES["bump_integrator"],
    params:
        **SIMULATE_PARAMS,
    log:
        f"{LOGS}/simulate.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/simulate.py"
