rule simulate:
    """RK4 response to the sine bump (section 4.2), checked against an exact discretisation."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        bump=DATA["bump"],
        weights=DATA["weights"],
    output:
        histories=f"{DERIVED}/sim/bump_histories.csv",
        peaks="report/tables/bump_peaks.csv",
        checks="report/tables/bump_integrator_check.csv",
    params:
        systems=BUMP_SYSTEMS,
        **settings("bump_speed", "bump_preview_time", "bump_duration", "readings"),
    log:
        f"{LOGS}/simulate.log",
    script:
        "../scripts/simulate.py"
