"""Speed and preview-time sweeps: one output file per (kind, system) of params.sweeps, in that order."""
from halfcar.analysis.evaluation import preview_sweep, speed_sweep
from halfcar.glue.io import write_csv
from halfcar.glue.job import case_of, job
from halfcar.model.systems import load_systems


def main(sm, log):
    p = sm.params
    case, systems = case_of(sm.input, p), load_systems()
    for (kind, sid), path in zip(p.sweeps, sm.output, strict=True):
        if kind == "speed":
            table = speed_sweep(systems[sid], case, p.speeds, p.preview_time)
        else:
            table = preview_sweep(systems[sid], case.at(p.speed), p.preview_times)
        write_csv(path, table)
        log.info("%s sweep of %s: %d rows", kind, sid, len(table))


job(snakemake, main)  # noqa: F821
