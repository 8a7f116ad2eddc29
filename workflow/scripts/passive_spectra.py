"""Table 5 (passive RMS), the passive PSDs and the Lyapunov cross-check."""
import pandas as pd
import yaml

from halfcar.evaluation import psd_frame
from halfcar.io import markdown_table, write_csv, write_text
from halfcar.pipeline import grid, job, readings, vehicle_road
from halfcar.frequency import frequency_grid, spectra
from halfcar.tables import compare_table5, passive_cross_check, table5

WIDE_BAND_HZ = (1e-4, 1e4)  # wide enough for the band integral to meet the Lyapunov variance


def main(sm, log):
    vehicle, road = vehicle_road(sm.input)
    omega, rd, speed = grid(sm.params), readings(sm.params), sm.params.speed
    table = table5(vehicle, road, speed, omega, rd)
    write_csv(sm.output.csv, table)
    write_text(sm.output.md, markdown_table(table) + "\n")
    reference = yaml.safe_load(open(sm.input.reference))["table5"]
    compare = compare_table5(table, reference)
    write_csv(sm.output.compare, compare)
    log.info("\n%s", compare.to_string())
    frames = [psd_frame(spectra(vehicle, road, speed, omega, mode, readings=rd), mode=mode) for mode in ("exact", "pade", "independent")]
    write_csv(sm.output.psd, pd.concat(frames, ignore_index=True))
    wide = frequency_grid(WIDE_BAND_HZ, 40000)
    write_csv(sm.output.cross_check, passive_cross_check(vehicle, road, speed, omega, wide, rd))


job(snakemake, main)  # noqa: F821
