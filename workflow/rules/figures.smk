# One rule per figure of the figure table (workflow/figures.yaml): rule figure_<id> draws figures/<file>.png and
# .pdf from its tables; its caption is workflow/report/<file>.rst (the report templates read it too).
# `snakemake -c2 figures/<file>.png` draws that figure and builds what it needs.
# The figures are drawn in the Snakemake process (a `run:` block, halfcar.glue.drawing): no job start, matplotlib
# imported once. That needs the local profile's force-use-threads; the `drawing` resource (1 in that profile)
# keeps a figure waiting for the drawing lock from holding a core. A `run:` block takes no `conda:` environment:
# with --software-deployment-method conda the figures are drawn by the Python that runs Snakemake.
FIGURE_SETTINGS = figure_settings(config)

for _figure in PLAN.figures:
    _params = {"figure": figure_params(_figure, FIGURE_SETTINGS)}

    rule:
        name:
            f"figure_{_figure.id}"
        message:
            f"figure {_figure.file}"
        input:
            settings_record=rule_settings(_params),
            code=PLOT_CODE,
            **PLAN.figure_inputs(_figure.file),
        output:
            **figure_outputs(_figure),
        params:
            **_params,
        log:
            f"{LOGS}/figure_{_figure.id}.log",
        resources:
            drawing=1,
        run:
            draw_in_process(rule, input, output, params, log, wildcards)
