"""One chunk of a study: each car's ledger verdicts and headline improvements (a failed car is a row with its reason)."""
import pandas as pd

from halfcar.case import Case, frequency_grid
from halfcar.evidence.robustness import evaluate_cars
from halfcar.evidence.wording import load_rules
from halfcar.glue.dag import CLAIM_PREVIEW_SYSTEMS, CLAIM_SPEED_SYSTEMS, Plan
from halfcar.glue.io import write_csv
from halfcar.glue.job import job, progress
from halfcar.glue.studies import chunk, load_study
from halfcar.params import InputError, load_bump, load_road, load_weights, read_yaml_document
from halfcar.population import vehicle_of
from halfcar.readings import Readings
from halfcar.replicate import RunSettings
from halfcar.systems import load_systems


def main(sm, log):
    p, i = sm.params, sm.input
    study = load_study(i.study, i.vehicle, p.band_hz)
    road, weights, readings = load_road(i.road), load_weights(i.weights), Readings.from_mapping(p.readings, "config")
    omega = frequency_grid(p.band_hz, study["n_freq"])
    settings = RunSettings.from_config(p)
    systems = load_systems()
    bump_systems = Plan(sm.config).bump_systems
    cars, invalid = [], []
    for name, values in chunk(study, int(sm.wildcards.chunk)):
        try:
            cars.append((name, Case(vehicle_of(values), road, weights, readings, omega)))
        except InputError as exc:
            invalid.append({"car": name, "status": "failed", "reason": f"InputError: {exc}", **values})
    live = progress(log)
    verdicts, rows = evaluate_cars(cars, load_bump(i.bump), settings, systems, read_yaml_document(i.claims, "claims"),
                                   load_rules(i.wording_rules), CLAIM_SPEED_SYSTEMS, CLAIM_PREVIEW_SYSTEMS, bump_systems,
                                   rho_r=study["rho_r"], candidates=p.candidates,
                                   progress=lambda done, total, car, status: live.info("car %d of %d (%s) %s", done, total, car, status))
    values = pd.DataFrame([{"car": name, **vals} for name, vals in chunk(study, int(sm.wildcards.chunk))])
    table = values.merge(pd.concat([rows, pd.DataFrame(invalid)], ignore_index=True)[
        [c for c in rows.columns if c not in values.columns or c == "car"]], on="car", how="left")
    write_csv(sm.output.verdicts, verdicts)
    write_csv(sm.output.cars, table, allow_missing=True)
    log.info("%d cars, %d failed", len(table), int((table.status != "ok").sum()))


job(snakemake, main)  # noqa: F821
