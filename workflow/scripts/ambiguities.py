"""The ambiguity register (report/tables/ambiguities.csv) with generated effects."""
import pandas as pd
import yaml

from halfcar.ambiguity import hpa_readings
from halfcar.io import markdown_table, write_csv, write_text
from halfcar.params import load_bump
from halfcar.pipeline import grid, job, readings, vehicle_road, weights
from halfcar.register import build_register


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    p = sm.params
    omega = grid(p)
    paper_hpa = yaml.safe_load(open(sm.input.reference))["table5"]["rms"]["HPA"]["value"]
    hpa = hpa_readings(vehicle, road, p.speed, omega, paper_hpa)
    write_csv(sm.output.hpa, hpa)
    entries = yaml.safe_load(open(sm.input.entries))
    register, runs = build_register(entries, vehicle, road, weights(sm.input), load_bump(sm.input.bump), p.speed, p.preview_time,
                                    p.bump_speed, p.bump_preview_time, omega, readings(p), pd.read_csv(sm.input.rho_search),
                                    hpa, pd.read_csv(sm.input.shapes), paper_hpa, pd.read_csv(sm.input.rms))
    write_csv(sm.output.register, register)
    write_csv(sm.output.sensitivity, runs)
    write_text(sm.output.md, markdown_table(register[["id", "reading_chosen", "effect"]]) + "\n")
    log.info("\n%s", register[["id", "effect"]].to_string())


job(snakemake, main)  # noqa: F821
