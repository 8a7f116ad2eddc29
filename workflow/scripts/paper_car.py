"""The paper's car at this run's settings: Tables 4-5 and the RMS table, for a named run's comparison."""
from halfcar.glue.io import write_csv
from halfcar.glue.job import case_of, job
from halfcar.analysis.tables import paper_car_tables


def main(sm, log):
    p = sm.params
    tables = paper_car_tables(case_of(sm.input, p), p.speed, p.preview_time)
    for key in ("table4", "table5", "rms"):
        write_csv(sm.output[key], tables[key])


job(snakemake, main)  # noqa: F821
