rule models:
    """Plant matrices with named states and signals (eqs 2-31, section 2.4), and the
    passive modes named by mode shape (Table 4), in one job: both take milliseconds."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        reference=DATA["reference"],
    output:
        models=expand(f"{DERIVED}/models/{{plant}}.json", plant=["passive", "slow_active", "fully_active"]),
        csv="report/tables/table4_passive_modes.csv",
        md="report/tables/table4_passive_modes.md",
        shapes="report/tables/table4_mode_shapes.csv",
        compare="report/tables/table4_compare.csv",
    params:
        **settings("readings"),
    log:
        f"{LOGS}/models.log",
    script:
        "../scripts/models.py"
