"""Draw the figures of one figure job (workflow/figures.yaml) from their input tables."""
from halfcar.glue.io import read_tables, save_figure
from halfcar.glue.job import job
from halfcar.presentation.figures import draw_figure


def main(sm, log):
    for f in sm.params.figures:
        tables = {key: read_tables(sm.input[f"{f['id']}__{key}"]) for key in f["tables"]}
        paths = [sm.output[f"{f['id']}__png"], sm.output[f"{f['id']}__pdf"]]
        save_figure(draw_figure(f["function"], tables, f["systems"], f["params"], sm.params.settings), paths)
        log.info("wrote %s", paths)


job(snakemake, main)  # noqa: F821
