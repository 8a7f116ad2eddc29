rule design:
    """LQR synthesis with preview of every controlled system at the nominal speed (eqs 73-82), with checks.

    One job for all systems: each design takes milliseconds, a job's start-up far longer.
    """
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
    output:
        expand(f"{DERIVED}/designs/{{system}}.json", system=CONTROLLED),
    params:
        systems=CONTROLLED,
        **settings("speed", "preview_time", "readings"),
    log:
        f"{LOGS}/design.log",
    script:
        "../scripts/design.py"
