# Run settings of the pipeline. Data files hold the paper's numbers; this file
# says which files to use, where and how densely to evaluate, and how to run.
#
# Your own car, weights or speed: give the run a name, and it builds into
# report/runs/<name>/ without touching the paper replication:
#   snakemake -c2 --config vehicle=my_car.yaml run=my_car

run: paper                  # the paper's data build into figures/ and report/; any other name into report/runs/<run>/

vehicle: data/paper/vehicle.yaml
road: data/paper/road.yaml
bump: data/paper/bump.yaml
weights: data/paper/weights.yaml
reference: data/paper/reference.yaml
claims: data/paper/claims.yaml
wording_rules: data/paper/wording_rules.yaml
ambiguities: data/paper/ambiguities.yaml

speed: 20.0                 # m/s, nominal speed of section 4.1
speeds: [5.0, 6.0, 7.0, 7.5, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 22.0, 24.0, 26.0, 28.0, 30.0]
preview_time: 0.2           # s, look-ahead preview of Fig 7
preview_times: [0.0, 0.025, 0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25, 0.275, 0.3, 0.325, 0.35, 0.375, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.8]
band_hz: [0.1, 30.0]        # Hz, RMS integration band (section 4.1)
n_freq: 4000                # log-spaced points over band_hz

bump_speed: 10.0            # m/s, Fig 9
bump_preview_time: 0.3      # s, Fig 9
bump_duration: 10.0         # s, simulated time: long enough for every system to settle (Fig 9 shows the first 3 s)

# Candidate slow-active rho_R values (m^-2) for the calibration of ambiguity A1,
# scored on a coarser grid (its RMS agree with the full grid to about 1e-4).
rho_r_candidates: [1.0e-4, 1.3e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2, 3.0e-2, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0]
search_n_freq: 600

# Beyond the paper: the Padé-order study and the time-domain Monte Carlo.
pade_orders: [1, 2, 3, 4, 5, 6]
monte_carlo:                # halfcar.analysis.montecarlo: two simulation routes per system (main and EOM), replicates of each
  seed: 20261214            # root of numpy.random.SeedSequence: system i (table order), route k, replicate r use spawn key (i, k, r)
  replicates: 8             # independent replicates at least, per system and route (the coverage table counts them)
  max_replicates: 400       # replicates are added until every pooled interval meets target_halfwidth, up to this many
  paths: 4                  # independent paths per replicate, each one batch
  record_s: 20.0            # s recorded per path after its warm-up
  warmup_s: 0.5             # s discarded at least at the start of each path (it starts at rest) ...
  warmup_bias: 1.0e-4       # ... and long enough that the start biases a mean square by less than this (relative)
  dt: 0.007                 # s, largest step; the step is tau / ceil(tau / dt), so the rear noise is whole steps behind
  eom_dt: 0.005             # s, largest RK4 step of the second route (tau / 26 = 4.93 ms: halving it moves no band RMS by 0.05 %)
  confidence: 0.95          # of every interval, pooled and per replicate
  target_halfwidth: 0.02    # every pooled interval within +-2 % of its RMS (the longer variant: lower this)

# How the sweeps fan out: one job per system (a cluster), or the systems of a
# sweep together in one job (2 cores: fewer job start-ups). The outputs are the same files.
fanout: grouped

# Overrides of the readings of the paper's ambiguities (halfcar.model.readings.Readings);
# empty means the documented defaults.
readings: {}
