"""Draw one figure of the figure table (workflow/figures.yaml) from its input tables."""
from halfcar.glue.io import read_tables, save_figure
from halfcar.glue.job import job
from halfcar.presentation.figures import draw_figure


def main(sm, log):
    p = sm.params
    tables = {key: read_tables(sm.input[key]) for key in p.tables}
    save_figure(draw_figure(p.function, tables, p.systems, p.figure, p.settings), [sm.output.png, sm.output.pdf])
    log.info("wrote %s", list(sm.output))


job(snakemake, main)  # noqa: F821
