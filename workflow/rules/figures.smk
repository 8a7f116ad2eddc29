# One rule over the figure table (workflow/figures.yaml): `snakemake -c2 figures/<file>.png`
# rebuilds only that figure and what it needs. Each job writes the PNG and the PDF;
# the caption is workflow/report/<file>.rst (the report templates read it too).
from pathlib import Path

FIGURE_FILES = [f.file for f in PLAN.figures]


rule figure:
    message:
        "figure {wildcards.name}"
    input:
        unpack(lambda wc: {"code": PLOT_CODE, **PLAN.figure_inputs(wc.name)}),
    output:
        png=report(PLAN.path("figure_png"), caption="../report/figure.rst", category="Figures"),
        pdf=PLAN.path("figure_pdf"),
    wildcard_constraints:
        name="|".join(FIGURE_FILES),
    params:
        caption=lambda wc: Path(f"workflow/report/{wc.name}.rst").read_text(),  # shown by `snakemake --report`
        function=lambda wc: PLAN.figure_by_file(wc.name).function,
        tables=lambda wc: list(PLAN.figure_by_file(wc.name).inputs),
        systems=lambda wc: list(PLAN.figure_by_file(wc.name).systems),
        figure=lambda wc: dict(PLAN.figure_by_file(wc.name).params),
        settings={**NOMINAL, **BUMP, "band_hz": config["band_hz"], "confidence": config["monte_carlo"]["confidence"]},
    log:
        f"{LOGS}/figure_{{name}}.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/figure.py"
