"""RMS table, PSDs, closed-loop eigenvalues and design checks at the nominal speed."""
import pandas as pd

from halfcar.evaluation import EVALUATION_MODES, improvement_pct, road_mode
from halfcar.io import markdown_table, write_csv, write_text
from halfcar.pipeline import grid, job, load_design, readings, vehicle_road
from halfcar.spectra import CRITERIA, spectra
from halfcar.systems import get


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    omega, speed, tp = grid(sm.params), sm.params.speed, sm.params.preview_time
    designs = {d.system.id: d for d in map(load_design, sm.input.designs)}
    rd = readings(sm.params)
    rows, frames = [], []
    for evaluation in EVALUATION_MODES:
        passive = spectra(vehicle, road, speed, omega, road_mode(get("passive"), evaluation), readings=rd)
        results = {"passive": passive}
        for sid, d in designs.items():
            results[sid] = spectra(vehicle, road, speed, omega, road_mode(d.system, evaluation), d, CRITERIA, tp if d.system.la else None)
        for sid, s in results.items():
            impr = improvement_pct(s.rms, passive.rms)
            rows.append({"system": sid, "mode": evaluation, "preview_s": tp if get(sid).la else 0.0,
                         **s.rms, **{f"{k}_impr_pct": impr[k] for k in CRITERIA}})
            df = pd.DataFrame(s.psd, columns=list(s.outputs))
            df.insert(0, "f_hz", s.frequency_hz())
            df.insert(0, "mode", evaluation)
            df.insert(0, "system", sid)
            frames.append(df)
    table = pd.DataFrame(rows)
    write_csv(sm.output.rms, table)
    write_text(sm.output.md, markdown_table(table[["system", "mode", "preview_s", *CRITERIA, *[f"{k}_impr_pct" for k in CRITERIA]]]))
    write_csv(sm.output.psd, pd.concat(frames, ignore_index=True))
    eig_rows, check_rows = [], []
    for sid, d in designs.items():
        for k, lam in enumerate(sorted(d.closed_loop_eigenvalues, key=lambda z: (z.real, z.imag))):
            eig_rows.append({"system": sid, "index": k, "real": lam.real, "imag": lam.imag})
        check_rows.append({"system": sid, "states": d.model.n, **{k: float(v) for k, v in d.checks.items()}})
    write_csv(sm.output.eigs, pd.DataFrame(eig_rows))
    write_csv(sm.output.checks, pd.DataFrame(check_rows))
    log.info("\n%s", table.to_string())


job(snakemake, main)  # noqa: F821
