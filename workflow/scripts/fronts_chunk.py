"""One chunk of a weights study: each (system, weights) design or passive car on the exact-delay road."""
from halfcar.glue.fronts import evaluate_chunk
from halfcar.glue.job import job


def main(sm, log):
    files = {key: sm.input[key] for key in ("vehicle", "road", "weights")}
    evaluate_chunk(sm.input.study, files, sm.params, sm.params.chunk, sm.output[0], log)


job(snakemake, main)  # noqa: F821
