rule road:
    """The road's displacement PSD at the nominal speed in both forms (the paper's first-order filter and
    ISO 8608's straight line of the same Gd(n0)) and what the road is (alpha, sigma2, Gd(n0), ISO class, origin)."""
    message:
        "road PSD: paper filter and ISO 8608 line"
    input:
        code=COMPUTE_CODE,
        preflight=PREFLIGHT,  # like every computing job: nothing is built for input the preflight refuses
        road=DATA["road"],
    output:
        psd=PLAN.data("road_psd")[0],
        table=PLAN.data("road")[0],
    params:
        **settings("speed", "band_hz"),
        n_freq=ROAD_PSD_POINTS,
    log:
        f"{LOGS}/road.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/road.py"
