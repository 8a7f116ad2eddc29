# The run settings (workflow/config.yaml, --config), checked by snakemake.utils.validate at every start; what a schema
# cannot say is checked after it (halfcar.glue.settings.check_run_settings). A message quotes the description.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: Pipeline run settings (workflow/config.yaml)
type: object
additionalProperties: false
required: [run, vehicle, road, bump, weights, reference, claims, wording_rules, ambiguities, speed, speeds,
           preview_time, preview_times, band_hz, n_freq, bump_speed, bump_preview_time, bump_duration,
           rho_r_candidates, search_n_freq, pade_orders, monte_carlo, fanout, readings]
properties:
  run: {type: string, description: "run name: letters, digits, - and _"}
  vehicle: {type: string, description: "vehicle parameter file (Table 1 keys)"}
  road: {type: string, description: "road file (Table 2 keys)"}
  bump: {type: string, description: "bump file (Table 3 keys)"}
  weights: {type: string, description: "weights file (Table 6 keys)"}
  reference: {type: string, description: "paper reference values"}
  claims: {type: string, description: "claims ledger definition"}
  wording_rules: {type: string, description: "wording rules of the ledger"}
  ambiguities: {type: string, description: "ambiguity register entries"}
  speed: {type: number, exclusiveMinimum: 0, description: "nominal speed, m/s"}
  speeds: {type: array, minItems: 2, description: "sweep speeds, m/s", items: {type: number, exclusiveMinimum: 0, description: "sweep speed, m/s"}}
  preview_time: {type: number, minimum: 0, description: "nominal look-ahead preview time, s"}
  preview_times: {type: array, minItems: 2, description: "sweep preview times, s", items: {type: number, minimum: 0, description: "sweep preview time, s"}}
  band_hz: {type: array, minItems: 2, maxItems: 2, description: "[low, high] edges of the RMS band, Hz", items: {type: number, exclusiveMinimum: 0, description: "band edge, Hz"}}
  n_freq: {type: integer, minimum: 16, description: "number of log-spaced frequency points over band_hz"}
  bump_speed: {type: number, exclusiveMinimum: 0, description: "speed over the bump, m/s"}
  bump_preview_time: {type: number, minimum: 0, description: "preview time over the bump, s"}
  bump_duration: {type: number, exclusiveMinimum: 0, description: "simulated time, s"}
  rho_r_candidates: {type: array, minItems: 1, description: "slow-active rho_R candidates, m^-2", items: {type: number, exclusiveMinimum: 0, description: "slow-active rho_R candidate, m^-2"}}
  search_n_freq: {type: integer, minimum: 16, description: "frequency points of the rho_R search grid"}
  pade_orders: {type: array, minItems: 1, description: "Padé orders of the order study", items: {type: integer, minimum: 1, maximum: 6, description: "Padé order (1 to 6)"}}
  monte_carlo:
    type: object
    additionalProperties: false
    description: "time-domain Monte Carlo settings (halfcar.analysis.montecarlo.MonteCarloSettings)"
    required: [seed, replicates, max_replicates, paths, record_s, warmup_s, warmup_bias, dt, eom_dt, confidence, target_halfwidth]
    properties:
      seed: {type: integer, minimum: 0, description: "root seed of numpy.random.SeedSequence, a whole number"}
      replicates: {type: integer, minimum: 8, description: "independent replicates at least per system and route, a count"}
      max_replicates: {type: integer, minimum: 8, description: "replicates at most per system and route, a count"}
      paths: {type: integer, minimum: 2, description: "independent paths per replicate, a count"}
      record_s: {type: number, exclusiveMinimum: 0, description: "length recorded per path after its warm-up, s"}
      warmup_s: {type: number, minimum: 0, description: "warm-up discarded at least at the start of each path, s"}
      warmup_bias: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "largest relative bias of a mean square left by the start at rest, a fraction"}
      dt: {type: number, exclusiveMinimum: 0, description: "largest time step, s"}
      eom_dt: {type: number, exclusiveMinimum: 0, description: "largest RK4 step of the second route (halfcar.analysis.eom), s"}
      confidence: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "confidence level of every interval, a fraction"}
      target_halfwidth: {type: number, exclusiveMinimum: 0, description: "largest pooled half-width relative to its RMS, a fraction"}
  fanout: {enum: [grouped, per_system], description: "how the sweeps and the figures fan out into jobs: grouped (few jobs), or one per system and figure (a cluster)"}
  readings: {type: object, description: "reading name: value overrides of halfcar.model.readings.Readings ({} for the defaults)"}
