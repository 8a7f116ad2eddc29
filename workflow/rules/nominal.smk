rule nominal:
    """Every system at the nominal speed, in the three evaluation modes: designs (eqs 73-82) with their checks,
    RMS and PSDs, and the exact-delay preview table."""
    input:
        code=COMPUTE_CODE,
        preflight=PREFLIGHT,
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        weights=DATA["weights"],
    output:
        rms=report(REPORT_TABLES["rms"], caption="../report/rms.rst", category="Tables"),
        md=PLAN.table(f"rms_v{V}.md"),
        psd=PLAN.data("psd_nominal")[0],
        eigs=PLAN.table("closed_loop_eigenvalues.csv"),
        checks=REPORT_TABLES["design_checks"],
        exact_preview=report(REPORT_TABLES["exact_preview"], caption="../report/exact_preview.rst", category="Beyond the paper"),
    params:
        **CASE,
        **NOMINAL,
    log:
        f"{LOGS}/nominal.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/nominal.py"
