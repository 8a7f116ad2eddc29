"""ISO 2631-1's Wk weighting at the nominal one-third-octave centres 0.5-80 Hz (frequency_hz, weight)."""
from halfcar.glue.io import write_csv
from halfcar.glue.job import job
from halfcar.model.iso2631 import weighting_table


def main(sm, log):
    table = weighting_table(sm.input.standard)
    write_csv(sm.output[0], table)
    log.info("%d bands, weight %.4f-%.4f", len(table), table.weight.min(), table.weight.max())


job(snakemake, main)  # noqa: F821
