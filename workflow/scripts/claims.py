"""The claims ledger from the generated tables."""
import yaml

from halfcar.evidence.claims import Tables, check_claims, verdict_counts
from halfcar.evidence.wording import load_rules
from halfcar.glue.io import write_csv, write_text
from halfcar.glue.job import job
from halfcar.presentation.tables import markdown_table
from halfcar.systems import load_systems


def main(sm, log):
    i = sm.input
    tables = Tables.from_files(load_systems(), i.table4, i.table5, i.rms, i.psd, list(i.speed), list(i.preview), i.bump)
    ledger = check_claims(yaml.safe_load(open(i.claims)), tables, load_rules(i.wording_rules))
    write_csv(sm.output.csv, ledger)
    write_text(sm.output.md, markdown_table(ledger[["id", "paper_value", "reproduced_value", "unit", "verdict", "basis", "margin"]]) + "\n")
    log.info("validated %s, calibrated %s", verdict_counts(ledger), verdict_counts(ledger, "calibrated"))


job(snakemake, main)  # noqa: F821
