"""One chunk of a study: each member's ledger verdicts and headline improvements (a failed member is a row with its reason)."""
from halfcar.glue.job import job
from halfcar.glue.studies import evaluate_chunk


def main(sm, log):
    i, p = sm.input, sm.params
    files = {key: i[key] for key in ("vehicle", "road", "weights", "bump", "claims", "wording_rules", "ambiguities")}
    evaluate_chunk(i.study, files, p, p.chunk, sm.output.verdicts, sm.output.cars, log)


job(snakemake, main)  # noqa: F821
