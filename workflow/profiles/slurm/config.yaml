# The SLURM path. Install the executor plugin next to Snakemake first (it is kept
# out of the local environment, see README "On a cluster"):
#   pip install -r workflow/profiles/slurm/requirements.txt
#   snakemake --workflow-profile workflow/profiles/slurm study_table1_pm10
# `make test-slurm` runs this profile unchanged on a single-node cluster
# (.ci/slurm-cluster) and checks the outputs are byte-identical to a local run.
#
# On a real cluster, change:
#   slurm_partition  a partition you may submit to (`sinfo -s` lists them);
#   slurm_account    add it if your site charges an account (`sacctmgr show assoc user=$USER`);
#   runtime          minutes per job; the longest job here (a 50-car study chunk) takes
#                    about 30 s on one core, so 30 leaves a wide margin;
#   mem_mb           no job needs more than about 500 MB;
#   jobs             how many jobs may be queued at once (your site's per-user limit).
# The status options below suit a small, idle test cluster; on a busy one leave
# them out and let the plugin use its defaults (and sacct, if accounting is on).
executor: slurm
jobs: 50
latency-wait: 30
rerun-incomplete: true
# One job per system and sweep, so a sweep spreads over nodes.
config:
  - fanout=per_system
default-resources:
  slurm_partition: "debug"
  # slurm_account: "my_account"
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
# Without accounting (sacct) the plugin must ask squeue; start asking soon and
# often, since the jobs take seconds.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5
seconds-between-status-checks: 5
quiet: [rules, host, reason]
show-failed-logs: true
