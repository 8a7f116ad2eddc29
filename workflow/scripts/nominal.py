"""Designs, RMS and PSDs of every system at the nominal speed (three modes), the exact-delay preview table,
and beyond the paper the Padé-order study and what the actuators cost."""
import pandas as pd

from halfcar.case import frequency_grid
from halfcar.criteria import METRICS
from halfcar.evaluation import designs_for, evaluate, nominal_results, rms_row
from halfcar.glue.io import write_csv, write_text
from halfcar.glue.job import case_of, job
from halfcar.moments import actuator_cost, spectral_actuator_cost
from halfcar.presentation.tables import markdown_table
from halfcar.systems import load_systems
from halfcar.wheelbase import pade_order_table

EXACT_PREVIEW_MODES = ("exact", "pade")
WIDE = frequency_grid((1e-4, 1e4), 30000)  # the cross-spectra route integrates the full band on this grid


def exact_preview_table(systems, designs, case, speed, preview_time, rms):
    """Wheelbase preview by the Padé model and by the exact delay, at t_p = 0 and the nominal t_p."""
    passive = rms[rms.system == "passive"].set_index("mode")
    rows = []
    for s in systems.values():
        if s.wheelbase not in ("pade", "exact"):
            continue
        times = (0.0, preview_time) if s.look_ahead else (0.0,)
        for tp in times:
            res = evaluate(s, case, speed, tp, EXACT_PREVIEW_MODES, designs[s.id])
            for mode in EXACT_PREVIEW_MODES:
                rows.append(rms_row(s, mode, tp, res[mode].rms, {c: passive.loc[mode, c] for c in METRICS}))
    return pd.DataFrame(rows)


def main(sm, log):
    p = sm.params
    case = case_of(sm.input, p)
    systems = load_systems()
    designs = designs_for(systems.values(), case, p.speed)
    table, psd = nominal_results(systems.values(), case, p.speed, p.preview_time, designs)
    write_csv(sm.output.rms, table)
    write_text(sm.output.md, markdown_table(table) + "\n")
    write_csv(sm.output.psd, psd)
    eig_rows, check_rows = [], []
    for sid, d in designs.items():
        for k, lam in enumerate(sorted(d.closed_loop_eigenvalues, key=lambda z: (z.real, z.imag))):
            eig_rows.append({"system": sid, "index": k, "real": lam.real, "imag": lam.imag})
        check_rows.append({"system": sid, "states": d.model.n, **{k: float(v) for k, v in d.checks.items()}})
        log.info("%s: %s", sid, d.checks)
    write_csv(sm.output.eigs, pd.DataFrame(eig_rows))
    write_csv(sm.output.checks, pd.DataFrame(check_rows))
    write_csv(sm.output.exact_preview, exact_preview_table(systems, designs, case, p.speed, p.preview_time, table))
    write_csv(sm.output.pade_order, pade_order_table(case, p.speed, systems, p.pade_orders))
    wide = case.replace(omega=WIDE)
    rows = []
    for sid, d in designs.items():
        tp = p.preview_time if systems[sid].look_ahead else 0.0
        for cov, spec in zip(actuator_cost(case, p.speed, d, tp), spectral_actuator_cost(wide, p.speed, d, tp)):
            rows.append({"system": sid, **cov, **{f"{k}_spectral": spec[k] for k in ("power_mean_W", "power_rms_W", "force_rms_N")}})
    write_csv(sm.output.actuator_cost, pd.DataFrame(rows))


job(snakemake, main)  # noqa: F821
