"""Render the report (Markdown and LaTeX) from the generated tables, figures and provenance."""
from halfcar.glue.job import job
from halfcar.glue.reporting import write_report


def main(sm, log):
    write_report(sm.input, sm.params, sm.output, log)


job(snakemake, main)  # noqa: F821
