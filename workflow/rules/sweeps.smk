rule speed_sweep:
    """RMS against speed for one system (Fig 6); one design per speed, vectorised over frequency."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
    output:
        f"{DERIVED}/sweeps/speed_{{system}}.csv",
    wildcard_constraints:
        system="|".join(SPEED_SWEEP_SYSTEMS),
    params:
        **settings("speeds", "band_hz", "n_freq", "readings"),
    log:
        f"{LOGS}/speed_sweep_{{system}}.log",
    script:
        "../scripts/speed_sweep.py"


rule preview_sweep:
    """RMS against look-ahead preview time for one system (Fig 8)."""
    input:
        code=SCIENCE_CODE,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
    output:
        f"{DERIVED}/sweeps/preview_{{system}}.csv",
    wildcard_constraints:
        system="|".join(PREVIEW_SWEEP_SYSTEMS),
    params:
        **settings("speed", "preview_times", "band_hz", "n_freq", "readings"),
    log:
        f"{LOGS}/preview_sweep_{{system}}.log",
    script:
        "../scripts/preview_sweep.py"
