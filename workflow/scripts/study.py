"""Aggregate a study of any kind (cars, readings, weights): its tables, figures, report and provenance."""
from halfcar.glue.job import job
from halfcar.glue.study_reports import write_study


def main(sm, log):
    write_study(sm.input, sm.params, sm.output, log)


job(snakemake, main)  # noqa: F821
