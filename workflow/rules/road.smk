ROAD_PARAMS = dict(**settings("speed", "band_hz", "readings"), n_freq=ROAD_PSD_POINTS)


rule road:
    """The road's displacement PSD at the nominal speed in both forms (the paper's first-order filter and
    ISO 8608's straight line of the same Gd(n0)) and what the road is (alpha, sigma2, Gd(n0), ISO class, origin)."""
    message:
        "road PSD: paper filter and ISO 8608 line"
    input:
        code=code_of("road"),
        preflight=PREFLIGHT,  # like every computing job: nothing is built for input the preflight refuses
        vehicle=DATA["vehicle"],
        road=DATA["road"],
    output:
        psd=PLAN.path("road_psd"),
        table=PLAN.path("road"),
    params:
        **ROAD_PARAMS,
    log:
        f"{LOGS}/road.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/road.py"


# A named run compares its car with the paper's: the paper's data files at this run's settings.
PAPER_FILES = {key: PAPER_CONFIG[key] for key in ("vehicle", "road", "weights")}
if config["run"] != PAPER_RUN:
    REPORT_TABLES.update(paper_table4=PLAN.path("paper_table4"), paper_table5=PLAN.path("paper_table5"),
                         paper_rms=PLAN.path("paper_rms"))

    PAPER_CAR_PARAMS = dict(**CASE, **NOMINAL)

    rule paper_car:
        """The paper's car at this run's settings (Tables 4-5 and the RMS table), for the named run's report."""
        message:
            "the paper's car at this run's settings, for comparison"
        input:
            code=code_of("paper_car"),
            preflight=PREFLIGHT,
            **PAPER_FILES,
        output:
            table4=REPORT_TABLES["paper_table4"],
            table5=REPORT_TABLES["paper_table5"],
            rms=REPORT_TABLES["paper_rms"],
        params:
            **PAPER_CAR_PARAMS,
        log:
            f"{LOGS}/paper_car.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/paper_car.py"
