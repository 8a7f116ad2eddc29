"""The numerical preflight, Table 4, Table 5, the passive PSDs, the covariance cross-check and the Wk weighting."""
from halfcar.glue.io import write_json, write_tables
from halfcar.glue.job import case_of, job
from halfcar.model.params import read_yaml_document
from halfcar.control.preflight import preflight
from halfcar.analysis.tables import passive_tables
from halfcar.model.iso2631 import weighting_table


def main(sm, log):
    p, i = sm.params, sm.input
    case = case_of(i, p)
    write_json(sm.output.preflight, preflight(case, {"vehicle": i.vehicle, "weights": p.weights_file}, p.speed, p.design_speeds,
                                              p.rho_r_candidates))
    tables = {**passive_tables(case, p.speed, read_yaml_document(i.reference, "reference")),
              "iso2631_wk": weighting_table(i.wk_standard)}
    write_tables(sm.output, tables, markdown={"table4_md": "table4", "table5_md": "table5"})
    log.info("\n%s", tables["table5_compare"].to_string())


job(snakemake, main)  # noqa: F821
