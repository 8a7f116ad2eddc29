"""Score the candidate slow-active rho_R values (ambiguity A1)."""
import yaml

from halfcar.ambiguity import best_rho_r, rho_r_search
from halfcar.io import write_csv
from halfcar.pipeline import grid, job, readings, vehicle_road, weights


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    targets = yaml.safe_load(open(sm.input.reference))["rho_r_targets"]
    table = rho_r_search(vehicle, road, weights(sm.input), sm.params.rho_r_candidates, grid(sm.params), targets,
                         sm.params.speed, readings(sm.params))
    write_csv(sm.output[0], table)
    log.info("best rho_R %g\n%s", best_rho_r(table), table.to_string())


job(snakemake, main)  # noqa: F821
