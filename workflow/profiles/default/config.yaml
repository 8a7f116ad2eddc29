# Local runs: `make` passes this profile (snakemake --workflow-profile workflow/profiles/default).
cores: 2
# The DAG is small: the greedy scheduler decides instantly, the ILP one spends
# tenths of a second per decision.
scheduler: greedy
rerun-incomplete: true
latency-wait: 5
# Short output: progress by job count, and a failing job's log.
quiet: [rules, host, reason]
show-failed-logs: true
