"""The claims ledger and the ambiguity register (with the HPA readings and the sensitivity runs), then the report
(Markdown and LaTeX) from the generated tables and provenance."""
from halfcar.evidence.build import evidence_tables
from halfcar.evidence.claims import verdict_counts
from halfcar.glue.io import write_tables
from halfcar.glue.job import case_of, job
from halfcar.glue.reporting import write_report


def main(sm, log):
    p = sm.params
    tables = evidence_tables(sm.input, case_of(sm.input, p), p.speed, p.preview_time, p.bump_speed, p.bump_preview_time)
    write_tables(sm.output, tables, allow_missing=("diagnosis", "rho_r_profile", "rho_r_joint", "diagnosis_readings", "statements"),
                 markdown={"claims_md": ("claims", ["id", "paper_value", "reproduced_value", "unit", "verdict", "basis", "margin"]),
                           "register_md": ("register", ["id", "reading_chosen", "effect"])})
    log.info("validated %s, calibrated %s", verdict_counts(tables["claims"]), verdict_counts(tables["claims"], "calibrated"))
    write_report(sm.input, p, sm.output, log)


job(snakemake, main)  # noqa: F821
