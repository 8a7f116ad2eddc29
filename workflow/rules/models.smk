rule models:
    """Plant matrices with named states and signals (eqs 2-31, section 2.4)."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
    output:
        expand(f"{DERIVED}/models/{{plant}}.json", plant=["passive", "slow_active", "fully_active"]),
    params:
        **settings("readings"),
    log:
        f"{LOGS}/models.log",
    script:
        "../scripts/models.py"


rule table4:
    """Passive modes named by mode shape (Table 4)."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        model=f"{DERIVED}/models/passive.json",
        reference=DATA["reference"],
    output:
        csv="report/tables/table4_passive_modes.csv",
        md="report/tables/table4_passive_modes.md",
        shapes="report/tables/table4_mode_shapes.csv",
        compare="report/tables/table4_compare.csv",
    log:
        f"{LOGS}/table4.log",
    script:
        "../scripts/table4.py"
