"""provenance.json: the data files with their SHA-256, the effective settings, the git commit and the versions."""
from halfcar.glue.io import write_json
from halfcar.glue.job import job
from halfcar.glue.provenance import provenance


def main(sm, log):
    record = provenance(sm.params.run, dict(sm.input), sm.params.settings, sm.params.git)
    write_json(sm.output[0], record)
    log.info("%s", record["git"])


job(snakemake, main)  # noqa: F821
