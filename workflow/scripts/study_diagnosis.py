"""Aggregate the reading search: every failing row's diagnosis, each reading's effect, the rho_R profile, a figure and a report."""
from halfcar.glue.job import job
from halfcar.glue.reporting import write_diagnosis_report


def main(sm, log):
    write_diagnosis_report(sm.input, sm.params, sm.output, log)


job(snakemake, main)  # noqa: F821
