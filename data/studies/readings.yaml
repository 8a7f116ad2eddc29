# The reading search (halfcar.evidence.diagnosis): the paper's car under every
# alternative reading the ambiguity register lists as plausible, one at a time
# and in pairs of two entries, each judged on the whole ledger; the slow-active
# rho_R over the run's candidate grid. Its output is the diagnosis of every
# validated row the ledger does not reproduce.
#   make diagnosis    (refuses a dirty tree; keeps report/snapshots/study_readings/)
description: "every plausible alternative reading of the ambiguity register, alone and in pairs"
population:
  kind: readings
  pairs: true
rho_r: fixed
chunk_size: 10
n_freq: 4000            # the pipeline's grid: the base variant is the ledger itself
