rule passive_spectra:
    """Passive PSDs and RMS (Table 5) with the Lyapunov cross-check."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        reference=DATA["reference"],
    output:
        csv="report/tables/table5_passive_rms.csv",
        md="report/tables/table5_passive_rms.md",
        compare="report/tables/table5_compare.csv",
        psd=f"{DERIVED}/spectra/passive_psd.csv",
        cross_check="report/tables/passive_cross_check.csv",
    params:
        **settings("speed", "band_hz", "n_freq", "readings"),
    log:
        f"{LOGS}/passive_spectra.log",
    script:
        "../scripts/passive_spectra.py"


rule evaluate:
    """RMS and PSDs of every system at the nominal speed, paper and exact modes."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
        designs=expand(f"{DERIVED}/designs/{{system}}.json", system=CONTROLLED),
    output:
        rms="report/tables/rms_v20.csv",
        md="report/tables/rms_v20.md",
        psd=f"{DERIVED}/spectra/psd_nominal.csv",
        eigs="report/tables/closed_loop_eigenvalues.csv",
        checks="report/tables/design_checks.csv",
    params:
        **settings("speed", "preview_time", "band_hz", "n_freq", "readings"),
    log:
        f"{LOGS}/evaluate.log",
    script:
        "../scripts/evaluate.py"
