# The fair comparison (beyond the paper): today's comfort standard, ISO 2631-1's Wk weighting.


rule iso2631_wk:
    """ISO 2631-1:1997's Wk weighting (data/standards/iso2631_wk.yaml) at the nominal one-third-octave centres."""
    message:
        "ISO 2631-1 Wk weighting at the one-third-octave centres"
    input:
        code=COMPUTE_CODE,
        standard="data/standards/iso2631_wk.yaml",
    output:
        REPORT_TABLES["iso2631_wk"],
    log:
        f"{LOGS}/iso2631_wk.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/iso2631_wk.py"
