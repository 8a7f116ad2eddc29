"""Table 4: passive modes named by mode shape, beside the paper's values."""
import json

import yaml

from halfcar.io import markdown_table, write_csv, write_text
from halfcar.linear import from_dict
from halfcar.params import load_vehicle
from halfcar.pipeline import job
from halfcar.tables import compare_table4, mode_shapes, table4


def main(sm, log):
    vehicle = load_vehicle(sm.input.vehicle)
    with open(sm.input.model) as fh:
        model = from_dict(json.load(fh))
    table = table4(model, vehicle)
    reference = yaml.safe_load(open(sm.input.reference))["table4"]
    write_csv(sm.output.csv, table)
    write_text(sm.output.md, markdown_table(table))
    write_csv(sm.output.shapes, mode_shapes(model, vehicle))
    compare = compare_table4(table, reference)
    write_csv(sm.output.compare, compare)
    log.info("\n%s", compare.to_string())


job(snakemake, main)  # noqa: F821
