# One rule per figure of the figure table (workflow/figures.yaml): rule figure_<id> draws figures/<file>.png and
# .pdf from its tables (workflow/scripts/figure.py); its caption is workflow/report/<file>.rst (the report
# templates read it too). `snakemake -c2 figures/<file>.png` draws that figure and builds what it needs.
FIGURE_SETTINGS = figure_settings(config)

for _figure in PLAN.figures:

    rule:
        name:
            f"figure_{_figure.id}"
        message:
            f"figure {_figure.file}"
        input:
            code=PLOT_CODE,
            **PLAN.figure_inputs(_figure.file),
        output:
            **figure_outputs(_figure),
        params:
            figure=figure_params(_figure, FIGURE_SETTINGS),
        log:
            f"{LOGS}/figure_{_figure.id}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/figure.py"
