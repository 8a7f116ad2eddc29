"""Speed or preview-time sweeps of the systems named by the output files (speed_<id>.csv, preview_<id>.csv)."""
from pathlib import Path

from halfcar.evaluation import preview_sweep, speed_sweep
from halfcar.glue.io import write_csv
from halfcar.glue.job import case_of, job
from halfcar.systems import load_systems


def main(sm, log):
    p = sm.params
    case = case_of(sm.input, p)
    systems = load_systems()
    for path in sm.output:
        kind, sid = Path(path).stem.split("_", 1)
        if kind == "speed":
            table = speed_sweep(systems[sid], case, p.speeds, p.preview_time)
        else:
            table = preview_sweep(systems[sid], case, p.speed, p.preview_times)
        write_csv(path, table)
        log.info("%s %s: %d rows", kind, sid, len(table))


job(snakemake, main)  # noqa: F821
