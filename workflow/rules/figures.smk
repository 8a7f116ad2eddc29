# One rule per figure job of the figure table (workflow/figures.yaml, column `job`): a job draws its figures
# in one process (a job start costs 0.6-0.8 s of Python and imports; a figure 0.2-0.5 s).
# `snakemake -c2 figures/<file>.png` rebuilds that figure's job and what it needs. Each figure is a PNG and
# a PDF; its caption is workflow/report/<file>.rst (the report templates read it too). Inputs and outputs:
# figure_job_inputs, figure_job_outputs (common.smk).

# The sweeps' figures are drawn as soon as their tables are there (on 2 cores, drawn last they left one core idle
# at the end: a rebuild took 11.7 s against 10.9 s, paired medians); the other figure jobs when a core is free.
FIGURE_JOB_PRIORITY = {"sweeps": 5}

for _job, _figures in PLAN.figure_jobs().items():

    rule:
        name:
            f"figures_{_job}"
        priority: FIGURE_JOB_PRIORITY.get(_job, 0)
        message:
            "figures " + ", ".join(f.file for f in _figures)
        input:
            code=PLOT_CODE,
            **figure_job_inputs(_figures),
        output:
            **figure_job_outputs(_figures),
        params:
            figures=[{"id": f.id, "function": f.function, "tables": list(f.inputs), "systems": list(f.systems),
                      "params": dict(f.params)} for f in _figures],
            settings={**NOMINAL, **BUMP, "band_hz": config["band_hz"], "confidence": config["monte_carlo"]["confidence"]},
        log:
            f"{LOGS}/figures_{_job}.log",
        conda:
            CONDA_ENV
        script:
            "../scripts/figure.py"
