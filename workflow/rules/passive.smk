PASSIVE_PARAMS = dict(
    **CASE,
    **settings("speed"),
    # every speed a design job designs at: the nominal and bump speeds and the ends of the sweep
    design_speeds=sorted({config["speed"], config["bump_speed"], min(config["speeds"]), max(config["speeds"])}),
    rho_r_candidates=config["rho_r_candidates"],
    **design_params(PREFLIGHT_SYSTEMS),  # the preflight's designs
)


rule passive:
    """The numerical preflight every design job waits for, Table 4 (modes by shape), Table 5 (passive RMS),
    the passive PSDs, the covariance cross-check and ISO 2631-1's Wk weighting at the one-third-octave centres:
    all cheap, all first (one job: a job start costs more than the Wk table)."""
    message:
        "passive car: preflight, Tables 4-5, PSDs, the Wk weighting"
    input:
        code=code_of("passive"),
        vehicle=DATA["vehicle"],
        road=DATA["road"],
        reference=DATA["reference"],
        wk_standard="data/standards/iso2631_wk.yaml",
    output:
        preflight=PREFLIGHT,
        table4=report(REPORT_TABLES["table4"], caption="../report/table4.rst", category="Tables"),
        table4_md=PLAN.path("table4_md"),
        shapes=REPORT_TABLES["shapes"],
        table4_compare=REPORT_TABLES["table4_compare"],
        table5=report(REPORT_TABLES["table5"], caption="../report/table5.rst", category="Tables"),
        table5_md=PLAN.path("table5_md"),
        table5_compare=REPORT_TABLES["table5_compare"],
        psd=PLAN.path("passive_psd"),
        cross_check=REPORT_TABLES["cross_check"],
        iso2631_wk=REPORT_TABLES["iso2631_wk"],
    params:
        **PASSIVE_PARAMS,
    log:
        f"{LOGS}/passive.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/passive.py"
