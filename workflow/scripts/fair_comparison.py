"""The weights study's snapshot in the paper run: its tables copied, and the fair comparison's answers."""
from halfcar.glue.fair import write_fair_comparison
from halfcar.glue.job import job


def main(sm, log):
    write_fair_comparison(sm.input, sm.output, log)


job(snakemake, main)  # noqa: F821
