"""Aggregate a weights study: the pareto table, the point designs, the grid check, the fronts figure and the report."""
from halfcar.glue.fronts import write_fronts_report
from halfcar.glue.job import job


def main(sm, log):
    write_fronts_report(sm.input, sm.params, sm.output, log)


job(snakemake, main)  # noqa: F821
