"""Sine-bump time histories, the peak table and the RK4 check against an exact discretisation."""
import numpy as np
import pandas as pd

from halfcar.criteria import CRITERIA
from halfcar.evaluation import designs_for
from halfcar.glue.io import write_csv
from halfcar.glue.job import case_of, job
from halfcar.params import load_bump
from halfcar.simulate import bump_response, peak_table
from halfcar.systems import load_systems

REFINE = 8
CHECK_SECONDS = 3.0  # the integrator check covers the bump and its aftermath


def main(sm, log):
    p = sm.params
    case, bump = case_of(sm.input, p), load_bump(sm.input.bump)
    systems = [load_systems()[s] for s in p.systems]
    designs = designs_for(systems, case, p.bump_speed)
    responses, frames, checks = [], [], []
    for s in systems:
        d = designs.get(s.id)
        resp = bump_response(case, bump, p.bump_speed, p.bump_duration, d, p.bump_preview_time)
        short = bump_response(case, bump, p.bump_speed, CHECK_SECONDS, d, p.bump_preview_time)
        exact = bump_response(case, bump, p.bump_speed, CHECK_SECONDS, d, p.bump_preview_time, dt=short.dt / REFINE, method="foh",
                              preview_spacing=short.dt / 2)
        for name in CRITERIA:
            ref = exact.outputs[name][::REFINE][: short.time.size]
            checks.append({"system": s.id, "signal": name, "dt_s": short.dt, "reference_dt_s": short.dt / REFINE,
                           "max_abs_diff_rel": float(np.abs(short.outputs[name] - ref).max() / np.abs(ref).max())})
        responses.append(resp)
        frames.append(pd.DataFrame({"system": s.id, "t_s": resp.time, "road_front": resp.road_front, "road_rear": resp.road_rear,
                                    **resp.outputs}))
        log.info("%s: dt %.4g s, %d steps", s.id, resp.dt, resp.time.size - 1)
    write_csv(sm.output.histories, pd.concat(frames, ignore_index=True))
    write_csv(sm.output.peaks, pd.DataFrame(peak_table(responses, case.readings.settling_fraction)))
    write_csv(sm.output.checks, pd.DataFrame(checks))


job(snakemake, main)  # noqa: F821
