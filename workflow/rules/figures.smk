# The figure rules, from the figure table (workflow/figures.yaml): each draws figures/<file>.png and .pdf of its rows
# (captions: workflow/report/<file>.rst); figures_<rules> draws the figures whose tables those rules write (fanout:
# grouped), figure_<id> one figure (per_system); halfcar.glue.drawing. Included after the rules whose tables they read.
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
