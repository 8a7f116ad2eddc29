# Local runs: `make` passes this profile (snakemake --workflow-profile workflow/profiles/default).
cores: 2
# The DAG is small: the greedy scheduler decides instantly, the ILP one spends
# tenths of a second per decision.
scheduler: greedy
rerun-incomplete: true
latency-wait: 5
# Short output: "N of M steps (P%) done" after each job, one line per job (each rule's
# `message:`, instead of its input and output lists), no host or reasons; a failing job's log.
quiet: [host, reason]
show-failed-logs: true
# The figure rules' `run:` blocks in Snakemake's own threads, not a new Snakemake process each (halfcar.glue.drawing),
# one figure at a time.
force-use-threads: true
resources:
  drawing: 1
# A changed setting reruns the rules that read it through their settings records (halfcar.glue.rerun), not
# through Snakemake's params trigger, which imports pandas in every run: a fifth of a no-op.
rerun-triggers: [mtime, input, code, software-env]
