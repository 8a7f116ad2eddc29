"""Aggregate a study of cars: the robustness of each validated claim, the distributions, the figures and the report."""
from halfcar.glue.job import job
from halfcar.glue.reporting import write_study_report


def main(sm, log):
    write_study_report(sm.input, sm.params, sm.output, log)


job(snakemake, main)  # noqa: F821
