"""RMS table, PSDs, closed-loop eigenvalues and design checks at the nominal speed."""
import pandas as pd

from halfcar.evaluation import nominal_results
from halfcar.io import markdown_table, write_csv, write_text
from halfcar.pipeline import grid, job, load_design, readings, vehicle_road
from halfcar.frequency import CRITERIA


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    designs = {d.system.id: d for d in map(load_design, sm.input.designs)}
    table, psd = nominal_results(["passive", *designs], vehicle, road, None, sm.params.speed, sm.params.preview_time,
                                 grid(sm.params), readings(sm.params), designs)
    write_csv(sm.output.rms, table)
    write_text(sm.output.md, markdown_table(table[["system", "mode", "preview_s", *CRITERIA, *[f"{k}_impr_pct" for k in CRITERIA]]]) + "\n")
    write_csv(sm.output.psd, psd)
    eig_rows, check_rows = [], []
    for sid, d in designs.items():
        for k, lam in enumerate(sorted(d.closed_loop_eigenvalues, key=lambda z: (z.real, z.imag))):
            eig_rows.append({"system": sid, "index": k, "real": lam.real, "imag": lam.imag})
        check_rows.append({"system": sid, "states": d.model.n, **{k: float(v) for k, v in d.checks.items()}})
    write_csv(sm.output.eigs, pd.DataFrame(eig_rows))
    write_csv(sm.output.checks, pd.DataFrame(check_rows))
    log.info("\n%s", table.to_string())


job(snakemake, main)  # noqa: F821
