# One rule per figure so that `snakemake -c2 figures/<name>.png` rebuilds only
# what that figure needs. Each writes the PNG and the PDF.


def figure_outputs(name):
    """PNG (flagged for `snakemake --report`, with its caption) and PDF."""
    png = report(f"figures/{name}.png", caption=f"../report/{name}.rst", category="Figures")
    return [png, f"figures/{name}.pdf"]


rule fig_passive_psd:
    input:
        code=PLOT_CODE,
        psd=f"{DERIVED}/spectra/passive_psd.csv",
    output:
        figure_outputs("fig_passive_psd"),
    params:
        **settings("speed"),
    log:
        f"{LOGS}/fig_passive_psd.log",
    script:
        "../scripts/figures.py"


rule fig4_psd_passive_active:
    input:
        code=PLOT_CODE,
        psd=f"{DERIVED}/spectra/psd_nominal.csv",
    output:
        figure_outputs("fig4_psd_passive_active"),
    params:
        **settings("speed"),
    log:
        f"{LOGS}/fig4_psd_passive_active.log",
    script:
        "../scripts/figures.py"


rule fig5_rms_improvements:
    input:
        code=PLOT_CODE,
        rms="report/tables/rms_v20.csv",
    output:
        figure_outputs("fig5_rms_improvements"),
    log:
        f"{LOGS}/fig5_rms_improvements.log",
    script:
        "../scripts/figures.py"


rule fig6_rsd_vs_speed:
    input:
        code=PLOT_CODE,
        sweeps=expand(f"{DERIVED}/sweeps/speed_{{system}}.csv", system=SPEED_SWEEP_SYSTEMS),
    output:
        figure_outputs("fig6_rsd_vs_speed"),
    log:
        f"{LOGS}/fig6_rsd_vs_speed.log",
    script:
        "../scripts/figures.py"


rule fig7_psd_preview:
    input:
        code=PLOT_CODE,
        psd=f"{DERIVED}/spectra/psd_nominal.csv",
    output:
        figure_outputs("fig7_psd_preview"),
    params:
        **settings("speed", "preview_time"),
    log:
        f"{LOGS}/fig7_psd_preview.log",
    script:
        "../scripts/figures.py"


rule fig8_improvement_vs_preview_time:
    input:
        code=PLOT_CODE,
        sweep=f"{DERIVED}/sweeps/preview_sa_ic_cr_la.csv",
        rms="report/tables/rms_v20.csv",
    output:
        figure_outputs("fig8_improvement_vs_preview_time"),
    log:
        f"{LOGS}/fig8_improvement_vs_preview_time.log",
    script:
        "../scripts/figures.py"


rule fig9_bump_response:
    input:
        code=PLOT_CODE,
        histories=f"{DERIVED}/sim/bump_histories.csv",
    output:
        figure_outputs("fig9_bump_response"),
    params:
        **settings("bump_speed", "bump_preview_time"),
    log:
        f"{LOGS}/fig9_bump_response.log",
    script:
        "../scripts/figures.py"
