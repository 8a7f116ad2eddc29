"""The three plants' matrices with named states and signals, and Table 4 from the passive one."""
from pathlib import Path

import yaml

from halfcar.io import markdown_table, write_csv, write_json, write_text
from halfcar.linear import to_dict
from halfcar.models import plant
from halfcar.params import load_vehicle
from halfcar.pipeline import job, readings
from halfcar.tables import compare_table4, mode_shapes, table4


def main(sm, log):
    vehicle = load_vehicle(sm.input.vehicle)
    side = readings(sm.params).driver_side
    models = {}
    for path in sm.output.models:
        kind = Path(path).stem
        models[kind] = plant(kind, vehicle, side)
        log.info("%s: %d states, inputs %s", kind, models[kind].n, models[kind].inputs)
        write_json(path, to_dict(models[kind]))
    table = table4(models["passive"], vehicle)
    write_csv(sm.output.csv, table)
    write_text(sm.output.md, markdown_table(table) + "\n")
    write_csv(sm.output.shapes, mode_shapes(models["passive"], vehicle))
    compare = compare_table4(table, yaml.safe_load(open(sm.input.reference))["table4"])
    write_csv(sm.output.compare, compare)
    log.info("\n%s", compare.to_string())


job(snakemake, main)  # noqa: F821
