# Optional, for local runs: shorter output. It changes only what Snakemake prints: `snakemake -c2` (and `make`)
# builds the same files, with the same reruns, without it (tests/test_workflow.py builds both ways and compares).
#   snakemake --workflow-profile workflow/profiles/default figures/fig6_rsd_vs_speed.png
cores: 2
# "N of M steps (P%) done" after each job, one line per job (each rule's `message:`, instead of its input and
# output lists), no host or reasons; a failing job's log.
quiet: [host, reason]
show-failed-logs: true
