# The figure rules, from the figure table (workflow/figures.yaml): each draws figures/<file>.png and .pdf of its
# rows (workflow/scripts/figure.py); a figure's caption is workflow/report/<file>.rst (the report templates read it
# too). `snakemake -c2 figures/<file>.png` draws that figure and builds only what it needs. With fanout: grouped a
# rule draws every figure whose tables come from the same rules (figures_nominal, figures_sweeps, ...: a job start
# costs a second, a figure a few tenths); with fanout: per_system each figure is a rule of its own (figure_<id>).
# Included after every rule whose tables a figure reads.
FIGURE_SETTINGS = figure_settings(config)
PRODUCER = {str(f): r.name for r in workflow.rules for f in r.output}  # file -> the rule that writes it
FIGURE_JOBS = figure_jobs(PLAN.figures, lambda f: [p for files in PLAN.figure_inputs(f.file).values() for p in files],
                          PRODUCER.get, config["fanout"] == "grouped")

for _job in FIGURE_JOBS:

    rule:
        name:
            _job.name
        message:
            "figures " + ", ".join(f.file for f in _job.figures)
        input:
            code=code_of("figure"),
            **figure_job_inputs(_job),
        output:
            **figure_job_outputs(_job),
        params:
            figures=[figure_params(f, FIGURE_SETTINGS) for f in _job.figures],
        log:
            f"{LOGS}/{_job.name}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/figure.py"
