rule rho_r_search:
    """Score candidate slow-active rho_R values against the paper's stated results (known issue 1)."""
    input:
        code=SCIENCE_CODE,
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
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
        bump=DATA["bump"],
        reference=DATA["reference"],
        entries="data/paper/ambiguities.yaml",
        rho_search="report/tables/rho_r_search.csv",
        shapes="report/tables/table4_mode_shapes.csv",
        rms="report/tables/rms_v20.csv",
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


rule claims:
    """The claims ledger: our value and a computed verdict for every claim of the paper."""
    input:
        code=SCIENCE_CODE,
        claims=DATA["claims"],
        weights=DATA["weights"],
        table4="report/tables/table4_passive_modes.csv",
        table5="report/tables/table5_passive_rms.csv",
        rms="report/tables/rms_v20.csv",
        psd=f"{DERIVED}/spectra/psd_nominal.csv",
        speed=expand(f"{DERIVED}/sweeps/speed_{{system}}.csv", system=SPEED_SWEEP_SYSTEMS),
        preview=f"{DERIVED}/sweeps/preview_sa_ic_cr_la.csv",
        bump="report/tables/bump_peaks.csv",
        rho_search="report/tables/rho_r_search.csv",
    output:
        csv="report/tables/claims.csv",
        md="report/tables/claims.md",
    log:
        f"{LOGS}/claims.log",
    script:
        "../scripts/claims.py"
