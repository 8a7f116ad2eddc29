"""The ambiguity register (ambiguities.csv) with generated effects, the HPA readings and the sensitivity runs."""
import pandas as pd
import yaml

from halfcar.evidence.register import Context, build_register
from halfcar.evidence.sensitivity import hpa_readings
from halfcar.glue.io import write_csv, write_text
from halfcar.glue.job import case_of, job
from halfcar.params import load_bump
from halfcar.presentation.tables import markdown_table
from halfcar.systems import load_systems


def main(sm, log):
    p, i = sm.params, sm.input
    case = case_of(i, p)
    paper_hpa = yaml.safe_load(open(i.reference))["table5"]["rms"]["HPA"]["value"]
    hpa = hpa_readings(case, p.speed, paper_hpa)
    write_csv(sm.output.hpa, hpa)
    tables = {key: pd.read_csv(i[key]) for key in ("rho_search", "calibration_check", "shapes", "rms", "bump_peaks", "actuator_cost")}
    tables["hpa_readings"] = hpa
    ctx = Context(case, load_bump(i.bump), load_systems(), p.speed, p.preview_time, p.bump_speed, p.bump_preview_time, tables)
    register, runs = build_register(yaml.safe_load(open(i.entries)), ctx)
    write_csv(sm.output.register, register)
    write_csv(sm.output.sensitivity, runs)
    write_text(sm.output.md, markdown_table(register[["id", "reading_chosen", "effect"]]) + "\n")
    log.info("\n%s", register[["id", "effect"]].to_string())


job(snakemake, main)  # noqa: F821
