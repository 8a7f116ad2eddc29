"""Sine-bump time histories, peak table and the RK4 check against an exact discretisation."""
import numpy as np
import pandas as pd

from halfcar.io import write_csv
from halfcar.params import load_bump
from halfcar.pipeline import job, readings, vehicle_road, weights
from halfcar.simulate import SIM_OUTPUTS, bump_response, peak_table
from halfcar.synthesis import design

REFINE = 8


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    bump, w, rd = load_bump(sm.input.bump), weights(sm.input), readings(sm.params)
    speed, tp, duration = sm.params.bump_speed, sm.params.bump_preview_time, sm.params.bump_duration
    responses, frames, checks = [], [], []
    for sid in sm.params.systems:
        d = None if sid == "passive" else design(sid, vehicle, road, w, speed, tp, rd)
        resp = bump_response(vehicle, road, bump, speed, duration, d)
        # Exact (first-order-hold) discretisation on a grid REFINE times finer as the reference.
        exact = bump_response(vehicle, road, bump, speed, duration, d, dt=resp.dt / REFINE, method="foh")
        for name in SIM_OUTPUTS:
            ref = exact.outputs[name][::REFINE][: resp.time.size]
            checks.append({"system": sid, "signal": name, "dt_s": resp.dt, "reference_dt_s": resp.dt / REFINE,
                           "max_abs_diff_rel": float(np.abs(resp.outputs[name] - ref).max() / np.abs(ref).max())})
        responses.append(resp)
        frames.append(pd.DataFrame({"system": sid, "t_s": resp.time, "road_front": resp.road_front, "road_rear": resp.road_rear,
                                    **resp.outputs}))
        log.info("%s: dt %.4g s, %d steps", sid, resp.dt, resp.time.size - 1)
    write_csv(sm.output.histories, pd.concat(frames, ignore_index=True))
    write_csv(sm.output.peaks, pd.DataFrame(peak_table(responses)))
    write_csv(sm.output.checks, pd.DataFrame(checks))


job(snakemake, main)  # noqa: F821
