MONTE_CARLO_PARAMS = dict(**CASE, **NOMINAL, monte_carlo=config["monte_carlo"], **design_params(PLAN.systems))


rule monte_carlo:
    """Time-domain Monte Carlo of every system on a random exact-delay road by two routes (the PSD chain's closed
    loop and the equations of motion written out), replicates from seeds of one root: pooled RMS with confidence
    intervals, every replicate's interval and their coverage, and the actuators' power from the simulated signals."""
    priority: 10  # on the longest chain (see rule nominal)
    message:
        "time-domain Monte Carlo (two routes)"
    input:
        code=code_of("monte_carlo"),
        preflight=PREFLIGHT,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        rms=REPORT_TABLES["rms"],
    output:
        table=report(REPORT_TABLES["monte_carlo"], caption="../report/monte_carlo.rst", category="Beyond the paper"),
        replicates=REPORT_TABLES["monte_carlo_replicates"],
        coverage=REPORT_TABLES["monte_carlo_coverage"],
        actuators=REPORT_TABLES["actuator_mc"],
    params:
        **MONTE_CARLO_PARAMS,
    log:
        f"{LOGS}/monte_carlo.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/monte_carlo.py"
