"""Fit the slow-active rho_R to the calibration claims, and the held-out check (ambiguity A1)."""

from halfcar.evidence.calibration import FIT, HELD_OUT, best, held_out_check, search
from halfcar.evidence.wording import load_rules
from halfcar.glue.io import write_csv
from halfcar.glue.job import case_of, job
from halfcar.model.params import read_yaml_document
from halfcar.model.systems import load_systems


def main(sm, log):
    p = sm.params
    case = case_of(sm.input, p, "search_n_freq")
    document = read_yaml_document(sm.input.claims, "claims")
    table, rows = search(case, p.candidates, p.speeds, document, load_rules(sm.input.wording_rules), load_systems())
    write_csv(sm.output.search, table)
    write_csv(sm.output.rows, rows)
    write_csv(sm.output.check, held_out_check(table, rows))
    log.info("best rho_R: %g (fit), %g (held out)\n%s", best(table, FIT), best(table, HELD_OUT), table.to_string())


job(snakemake, main)  # noqa: F821
