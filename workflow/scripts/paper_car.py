"""The paper's car on this run's road at this run's settings: Tables 4-5, the RMS table and the claims ledger, and the
road's own effect, for a named run's comparison."""
from halfcar.evidence.compare import paper_car_tables
from halfcar.glue.io import write_tables
from halfcar.glue.job import case_of, job
from halfcar.model.case import RunSettings


def main(sm, log):
    tables = paper_car_tables(sm.input, case_of(sm.input, sm.params), RunSettings.from_config(sm.params))
    write_tables(sm.output, tables)
    log.info("the paper's car on this road: %d ledger rows", len(tables["claims"]))


job(snakemake, main)  # noqa: F821
