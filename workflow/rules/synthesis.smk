rule design:
    """LQR synthesis with preview at the nominal speed (eqs 73-82), with checks."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
    output:
        f"{DERIVED}/designs/{{system}}.json",
    wildcard_constraints:
        system="|".join(CONTROLLED),
    params:
        **settings("speed", "preview_time", "readings"),
    log:
        f"{LOGS}/design_{{system}}.log",
    script:
        "../scripts/design.py"
