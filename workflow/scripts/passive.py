"""The numerical preflight, Table 4, Table 5, the passive PSDs and the covariance cross-check."""
import pandas as pd

from halfcar.case import frequency_grid
from halfcar.evaluation import psd_frame
from halfcar.glue.io import write_csv, write_json, write_text
from halfcar.glue.job import case_of, job
from halfcar.glue.settings import preflight
from halfcar.models import passive
from halfcar.params import read_yaml_document
from halfcar.presentation.tables import markdown_table
from halfcar.psd import spectra
from halfcar.tables import compare_table4, compare_table5, mode_shapes, passive_cross_check, table4, table5

WIDE_BAND_HZ = (1e-4, 1e4)  # wide enough for the PSD integral to meet the full-band covariance


def main(sm, log):
    p = sm.params
    checked = preflight({**p.preflight, "vehicle": sm.input.vehicle, "road": sm.input.road, "weights": sm.input.weights})
    write_json(sm.output.preflight, checked)
    case = case_of(sm.input, p)
    reference = read_yaml_document(sm.input.reference, "reference")
    model = passive(case.vehicle, case.readings.driver_side)
    t4 = table4(model, case.vehicle)
    write_csv(sm.output.table4, t4)
    write_text(sm.output.table4_md, markdown_table(t4) + "\n")
    write_csv(sm.output.shapes, mode_shapes(model, case.vehicle))
    write_csv(sm.output.table4_compare, compare_table4(t4, reference["table4"]))
    t5 = table5(case, p.speed)
    write_csv(sm.output.table5, t5)
    write_text(sm.output.table5_md, markdown_table(t5) + "\n")
    compare = compare_table5(t5, reference["table5"])
    write_csv(sm.output.table5_compare, compare)
    log.info("\n%s", compare.to_string())
    roads = spectra(case, p.speed, ("exact", "pade", "independent"))
    write_csv(sm.output.psd, pd.concat([psd_frame(s, mode=road) for road, s in roads.items()], ignore_index=True))
    write_csv(sm.output.cross_check, passive_cross_check(case, p.speed, frequency_grid(WIDE_BAND_HZ, 40000)))


job(snakemake, main)  # noqa: F821
