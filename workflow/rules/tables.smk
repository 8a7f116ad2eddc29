rule rho_r_search:
    """Score candidate slow-active rho_R values against the paper's stated results (known issue 1)."""
    input:
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
        reference=DATA["reference"],
    output:
        "report/tables/rho_r_search.csv",
    params:
        **settings("speed", "rho_r_candidates", "band_hz", "readings"),
        n_freq=SEARCH_N_FREQ,
    log:
        f"{LOGS}/rho_r_search.log",
    script:
        "../scripts/rho_r_search.py"


rule ambiguities:
    """The ambiguity register with generated sensitivity numbers, and the HPA readings table."""
    input:
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
        bump=DATA["bump"],
        reference=DATA["reference"],
        entries="data/paper/ambiguities.yaml",
        rho_search="report/tables/rho_r_search.csv",
        shapes="report/tables/table4_mode_shapes.csv",
    output:
        register="report/tables/ambiguities.csv",
        md="report/tables/ambiguities.md",
        hpa="report/tables/hpa_readings.csv",
        sensitivity="report/tables/sensitivity.csv",
    params:
        **settings("speed", "preview_time", "bump_speed", "bump_preview_time", "band_hz", "n_freq", "readings"),
    log:
        f"{LOGS}/ambiguities.log",
    script:
        "../scripts/ambiguities.py"
