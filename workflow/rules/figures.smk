# One rule over the figure table (workflow/figures.yaml): `snakemake -c2 figures/<file>.png`
# rebuilds only that figure and what it needs. Each job writes the PNG and the PDF;
# the caption is workflow/report/<file>.rst (the report templates read it too).
from pathlib import Path

FIGURE_FILES = [f.file for f in PLAN.figures]


rule figure:
    message:
        "figure {wildcards.name}"
    input:
        code=PLOT_CODE,
        data=lambda wc: [p for key in PLAN.figure_by_file(wc.name).inputs for p in PLAN.data(key, PLAN.figure_by_file(wc.name))],
    output:
        png=report(f"{LAYOUT.figures}/{{name}}.png", caption="../report/figure.rst", category="Figures"),
        pdf=f"{LAYOUT.figures}/{{name}}.pdf",
    wildcard_constraints:
        name="|".join(FIGURE_FILES),
    params:
        caption=lambda wc: Path(f"workflow/report/{wc.name}.rst").read_text(),  # shown by `snakemake --report`
        settings={**NOMINAL, **BUMP, "band_hz": config["band_hz"], "confidence": config["monte_carlo"]["confidence"]},
    log:
        f"{LOGS}/figure_{{name}}.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/figure.py"
