"""RMS of one system against speed, both evaluation modes."""
from halfcar.evaluation import speed_sweep
from halfcar.io import write_csv
from halfcar.pipeline import grid, job, readings, vehicle_road, weights


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    table = speed_sweep(sm.wildcards.system, vehicle, road, weights(sm.input), sm.params.speeds, grid(sm.params), readings=readings(sm.params))
    write_csv(sm.output[0], table)
    log.info("%d rows", len(table))


job(snakemake, main)  # noqa: F821
