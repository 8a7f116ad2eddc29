"""Beyond the paper: the Padé-order study and what the actuators cost (covariance, with the cross-spectrum route)."""
import pandas as pd

from halfcar.case import frequency_grid
from halfcar.evaluation import designs_for
from halfcar.glue.io import write_csv
from halfcar.glue.job import case_of, job
from halfcar.moments import actuator_cost, spectral_actuator_cost
from halfcar.systems import load_systems
from halfcar.wheelbase import pade_order_table

WIDE = frequency_grid((1e-4, 1e4), 30000)  # the cross-spectra route integrates the full band on this grid


def main(sm, log):
    p = sm.params
    case = case_of(sm.input, p)
    systems = load_systems()
    table = pade_order_table(case, p.speed, systems, p.pade_orders)
    write_csv(sm.output.pade_order, table)
    log.info("\n%s", table.to_string())
    designs = designs_for(systems.values(), case, p.speed)
    wide = case.replace(omega=WIDE)
    rows = []
    for sid, d in designs.items():
        tp = p.preview_time if systems[sid].look_ahead else 0.0
        for cov, spec in zip(actuator_cost(case, p.speed, d, tp), spectral_actuator_cost(wide, p.speed, d, tp)):
            rows.append({"system": sid, **cov, **{f"{k}_spectral": spec[k] for k in ("power_mean_W", "power_rms_W", "force_rms_N")}})
    write_csv(sm.output.actuator_cost, pd.DataFrame(rows))


job(snakemake, main)  # noqa: F821
