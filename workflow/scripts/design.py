"""Synthesise one system's controller at the nominal speed and record the checks."""
from halfcar.io import write_json
from halfcar.pipeline import job, readings, vehicle_road, weights
from halfcar.synthesis import design, design_to_dict


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    d = design(sm.wildcards.system, vehicle, road, weights(sm.input), sm.params.speed, sm.params.preview_time, readings(sm.params))
    log.info("%s: checks %s", d.system.id, d.checks)
    write_json(sm.output[0], design_to_dict(d))


job(snakemake, main)  # noqa: F821
