"""Designs, RMS and PSDs of every system at the nominal speed (three modes), the exact-delay preview table,
and beyond the paper the Padé-order study and what the actuators cost."""
from halfcar.glue.io import write_tables
from halfcar.glue.job import case_of, job
from halfcar.analysis.replicate import nominal_tables
from halfcar.model.systems import load_systems


def main(sm, log):
    p = sm.params
    tables = nominal_tables(case_of(sm.input, p), load_systems(), p.speed, p.preview_time, p.pade_orders)
    write_tables(sm.output, tables, markdown={"rms_md": "rms"})
    log.info("design checks:\n%s", tables["design_checks"].to_string())


job(snakemake, main)  # noqa: F821
