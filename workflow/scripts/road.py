"""The road's PSD in both forms (paper filter, ISO 8608 line) and the road's table."""
from halfcar.glue.io import write_tables
from halfcar.glue.job import case_of, job
from halfcar.analysis.road_tables import road_tables


def main(sm, log):
    case = case_of(sm.input, sm.params)
    write_tables(sm.output, road_tables(case, sm.params.speed))
    log.info("%s", case.road.origin)


job(snakemake, main)  # noqa: F821
