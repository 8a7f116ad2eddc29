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


# A named run compares its car with the paper's on the same road: the paper's vehicle and weights on this run's road, at
# this run's settings (its whole ledger, so that the report can list the conclusions whose verdict differs), and the
# road's own effect: the paper's car on the paper's road against this run's.
PAPER_CAR_FILES = dict(vehicle=PAPER_CONFIG["vehicle"], weights=PAPER_CONFIG["weights"], road=DATA["road"],
                       paper_road=PAPER_CONFIG["road"], **{key: DATA[key] for key in ("bump", "claims", "wording_rules")})
if config["run"] != PAPER_RUN:
    REPORT_TABLES.update({key: PLAN.path(key) for key in ("paper_table4", "paper_table5", "paper_rms", "paper_claims", "road_effect")})

    PAPER_CAR_PARAMS = dict(**CASE, **NOMINAL, **settings("speeds", "preview_times"), **BUMP)

    rule paper_car:
        """The paper's car on this run's road at this run's settings (Tables 4-5, the RMS table, the whole claims
        ledger) and the road's own effect, for the named run's report."""
        message:
            "the paper's car on this run's road, for comparison"
        input:
            code=code_of("paper_car"),
            preflight=PREFLIGHT,
            **PAPER_CAR_FILES,
        output:
            table4=REPORT_TABLES["paper_table4"],
            table5=REPORT_TABLES["paper_table5"],
            rms=REPORT_TABLES["paper_rms"],
            claims=REPORT_TABLES["paper_claims"],
            road_effect=REPORT_TABLES["road_effect"],
        params:
            **PAPER_CAR_PARAMS,
        log:
            f"{LOGS}/paper_car.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/paper_car.py"
