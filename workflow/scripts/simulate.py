"""Sine-bump time histories, the peak table and the RK4 check against an exact discretisation."""
from halfcar.glue.io import write_tables
from halfcar.glue.job import case_of, job
from halfcar.model.params import load_bump
from halfcar.analysis.replicate import bump_tables
from halfcar.model.systems import load_systems


def main(sm, log):
    p = sm.params
    systems = [load_systems()[s] for s in p.systems]
    tables = bump_tables(case_of(sm.input, p), load_bump(sm.input.bump), systems, p.bump_speed, p.bump_duration,
                         p.bump_preview_time)
    write_tables(sm.output, tables)
    log.info("integrator check:\n%s", tables["integrator"].to_string())


job(snakemake, main)  # noqa: F821
