# Example for a SLURM cluster: pip install snakemake-executor-plugin-slurm, then
#   snakemake --workflow-profile workflow/profiles/slurm
# Jobs use only standard resources (no rule assumes one machine); the sweeps are
# one job per system, so a larger design study fans out per system.
executor: slurm
jobs: 50
latency-wait: 30
rerun-incomplete: true
default-resources:
  slurm_partition: "normal"
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
