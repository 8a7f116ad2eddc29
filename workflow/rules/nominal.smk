NOMINAL_PARAMS = dict(**CASE, **NOMINAL, pade_orders=config["pade_orders"], **design_params(PLAN.systems))


rule nominal:
    """Every system at the nominal speed, in the three evaluation modes: designs (eqs 73-82) with their checks,
    RMS and PSDs, the exact-delay preview table and, beyond the paper, the Padé-order study and what the
    actuators cost (covariance)."""
    # The head of the longest chain (nominal, Monte Carlo, its figures, the report): started first.
    priority: 10
    message:
        f"every system at {config['speed']:g} m/s: designs, RMS, PSDs"
    input:
        code=code_of("nominal"),
        preflight=PREFLIGHT,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
    output:
        rms=report(REPORT_TABLES["rms"], caption="../report/rms.rst", category="Tables"),
        rms_md=PLAN.path("rms_md"),
        psd=PLAN.path("psd_nominal"),
        eigenvalues=PLAN.path("eigenvalues"),
        design_checks=REPORT_TABLES["design_checks"],
        exact_preview=report(REPORT_TABLES["exact_preview"], caption="../report/exact_preview.rst", category="Beyond the paper"),
        pade_order=REPORT_TABLES["pade_order"],
        actuator_cost=report(REPORT_TABLES["actuator_cost"], caption="../report/actuator_cost.rst", category="Beyond the paper"),
    params:
        **NOMINAL_PARAMS,
    log:
        f"{LOGS}/nominal.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/nominal.py"
