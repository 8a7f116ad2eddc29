"""Synthesise each controlled system at the nominal speed and record the checks."""
from halfcar.io import write_json
from halfcar.pipeline import job, readings, vehicle_road, weights
from halfcar.synthesis import design, design_to_dict


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    w, rd = weights(sm.input), readings(sm.params)
    for system, path in zip(sm.params.systems, sm.output):
        d = design(system, vehicle, road, w, sm.params.speed, sm.params.preview_time, rd)
        log.info("%s: checks %s", d.system.id, d.checks)
        write_json(path, design_to_dict(d))


job(snakemake, main)  # noqa: F821
