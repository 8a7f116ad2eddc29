"""The figures of one figure job (workflow/figures.yaml), each a PNG and a PDF, from their input tables."""
from halfcar.glue.drawing import draw
from halfcar.glue.job import job


def main(sm, log):
    for figure in sm.params.figures:
        draw(figure, sm.input, sm.output, log)


job(snakemake, main)  # noqa: F821
