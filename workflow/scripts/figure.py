"""One figure of the figure table (workflow/figures.yaml), PNG and PDF, from its input tables."""
from halfcar.glue.drawing import draw
from halfcar.glue.job import job


def main(sm, log):
    draw(sm.input, sm.params, sm.output, log)


job(snakemake, main)  # noqa: F821
