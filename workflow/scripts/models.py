"""Write the three plants' matrices with named states and signals."""
from pathlib import Path

from halfcar.linear import to_dict
from halfcar.io import write_json
from halfcar.models import plant
from halfcar.params import load_vehicle
from halfcar.pipeline import job, readings


def main(sm, log):
    vehicle = load_vehicle(sm.input.vehicle)
    side = readings(sm.params).driver_side
    for path in sm.output:
        kind = Path(path).stem
        model = plant(kind, vehicle, side)
        log.info("%s: %d states, inputs %s", kind, model.n, model.inputs)
        write_json(path, to_dict(model))


job(snakemake, main)  # noqa: F821
