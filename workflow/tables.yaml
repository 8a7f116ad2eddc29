# The data dictionary of report/tables/: every table the pipeline writes there, what it holds, and each
# column's type, unit and meaning. halfcar.glue.datapackage turns it into report/tables/datapackage.json
# (a Frictionless Data Package); a test validates every table against it, and the report's appendix shows it.
#
# unit: the SI (or reporting) unit; "-" marks a dimensionless number or a word; "per row: <column>" says
# the row's <column> gives the unit. Columns used by several tables are described once under "columns";
# a table may describe a column again to say more. {c} in a column name stands for each of the paper's
# criteria FTD, RTD, FSD, RSD (m) and HPA (g); {v} in a file name for the run's nominal speed (rms_v20.csv).
# WK, a reported metric beyond the paper (not a criterion of the paper's claims), is described on its own.

columns:
  system: {type: string, unit: "-", description: "system id of the systems table (`src/halfcar/model/systems.yaml`)"}
  mode: {type: string, unit: "-", description: "evaluation mode: paper (each design on its own design road), pade (one Padé road) or exact (the exact-delay road)"}
  criterion: {type: string, unit: "-", description: "performance criterion: FTD, RTD, FSD, RSD or HPA"}
  signal: {type: string, unit: "-", description: "criterion the row describes"}
  unit: {type: string, unit: "-", description: "unit of the row's values"}
  preview_s: {type: number, unit: s, description: "look-ahead preview time t_p"}
  "{c}": {type: number, unit: "m (HPA: g)", description: "RMS of the criterion over the analysis band"}
  "{c}_impr_pct": {type: number, unit: "%", description: "improvement of the RMS over the passive car in the same mode (positive is better)"}
  WK: {type: number, unit: "m/s^2", description: "beyond the paper, a reported metric: RMS over the analysis band of the driver's seat acceleration a_d weighted by ISO 2631-1:1997's Wk (its response times |Wk(j omega)|)"}
  WK_impr_pct: {type: number, unit: "%", description: "improvement of WK over the passive car in the same mode (positive is better)"}
  id: {type: string, unit: "-", description: "ledger row: claim id of `data/paper/claims.yaml`, with @paper, @pade or @exact for the evaluation mode"}
  claim: {type: string, unit: "-", description: "the paper's statement, shortened where marked ..."}
  verdict: {type: string, unit: "-", description: "reproduced, partly or not reproduced, under the claim's wording rule"}
  basis: {type: string, unit: "-", description: "validated, or calibrated (a choice of the replication was fitted to the row; not counted)"}
  margin: {type: number, unit: "per row: margin_unit", description: "signed distance from our value to the nearest edge of the reproduced band (positive inside)"}
  margin_unit: {type: string, unit: "-", description: "unit of the margin: the wording rule's own"}
  rule: {type: string, unit: "-", description: "wording rule of `data/paper/wording_rules.yaml`"}
  rhoR: {type: number, unit: "m^-2", description: "slow-active input weight rho_R"}
  actuator: {type: string, unit: "-", description: "front or rear actuator"}
  ci_low: {type: number, unit: "per row: criterion (m, HPA g)", description: "lower end of the confidence interval"}
  ci_high: {type: number, unit: "per row: criterion (m, HPA g)", description: "upper end of the confidence interval"}
  real: {type: number, unit: 1/s, description: "real part of the eigenvalue"}
  imag: {type: number, unit: rad/s, description: "imaginary part of the eigenvalue"}
  wn_rad_s: {type: number, unit: rad/s, description: "natural frequency"}
  paper_value: {type: string, unit: "per row: unit", description: "the paper's value or words, as the rule reads them"}
  reproduced_value: {type: string, unit: "per row: unit", description: "our value (one per case the statement covers)"}
  tolerance: {type: string, unit: "per row: margin_unit", description: "the rule's reproduced band"}
  note: {type: string, unit: "-", description: "where the statement is, and the cases behind the value"}
  cases: {type: string, unit: "-", description: "k of n: cases of the statement that pass as stated"}
  verdict_previous: {type: string, unit: "-", description: "verdict under the wording rules' previous revision (the before of the latest revision's before and after)"}
  evidence: {type: string, unit: "-", description: "the case that decides the verdict, in words, with what the rule needs of it"}
  evidence_value: {type: number, unit: "per row: evidence_unit", description: "the deciding case's value"}
  evidence_unit: {type: string, unit: "-", description: "unit of evidence_value"}
  states: {type: integer, unit: "-", description: "states of the design model"}

tables:
  table4_passive_modes.csv:
    description: "Table 4: the passive car's modes, named by mode shape"
    columns:
      mode: {type: string, unit: "-", description: "body_heave, body_pitch, front_wheel_hop or rear_wheel_hop, by the kinetic energy of each degree of freedom"}
      zeta: {type: number, unit: "-", description: "damping ratio"}
  table4_compare.csv:
    description: "Table 4 beside the paper's values"
    columns:
      paper_label: {type: string, unit: "-", description: "the paper's row label"}
      mode_by_shape: {type: string, unit: "-", description: "the mode the row is matched to by shape"}
      wn_paper: {type: number, unit: rad/s, description: "the paper's natural frequency"}
      wn_ours: {type: number, unit: rad/s, description: "our natural frequency"}
      wn_err_pct: {type: number, unit: "%", description: "relative error of the natural frequency"}
      zeta_paper: {type: number, unit: "-", description: "the paper's damping ratio"}
      zeta_ours: {type: number, unit: "-", description: "our damping ratio"}
      zeta_err_pct: {type: number, unit: "%", description: "relative error of the damping ratio"}
  table4_mode_shapes.csv:
    description: "kinetic-energy share of each degree of freedom in each passive mode (the evidence for the names)"
    columns:
      mode: {type: string, unit: "-", description: "the mode's name"}
      share_body_heave: {type: number, unit: "-", description: "share of the kinetic energy in body heave"}
      share_body_pitch: {type: number, unit: "-", description: "share in body pitch"}
      share_front_wheel_hop: {type: number, unit: "-", description: "share in the front wheel"}
      share_rear_wheel_hop: {type: number, unit: "-", description: "share in the rear wheel"}
  table5_passive_rms.csv:
    description: "Table 5: the passive car's RMS at the nominal speed on the exact-delay road"
    columns:
      rms: {type: number, unit: "per row: unit", description: "RMS over the analysis band"}
  table5_compare.csv:
    description: "Table 5 beside the paper's values"
    columns:
      paper: {type: number, unit: "per row: unit", description: "the paper's RMS"}
      ours: {type: number, unit: "per row: unit", description: "our RMS"}
      err_pct: {type: number, unit: "%", description: "relative error"}
  passive_cross_check.csv:
    description: "the passive car's band RMS, wide-band PSD integral and exact covariance RMS on three roads"
    columns:
      road: {type: string, unit: "-", description: "exact, pade or independent front and rear inputs"}
      band_rms: {type: number, unit: "per row: unit", description: "RMS over the analysis band"}
      wide_band_rms: {type: number, unit: "per row: unit", description: "RMS over a wide band (1e-4 to 1e4 Hz)"}
      covariance_rms: {type: number, unit: "per row: unit", description: "full-band RMS from the stationary covariance"}
      wide_vs_covariance_rel: {type: number, unit: "-", description: "wide-band RMS / covariance RMS - 1"}
  rms_v{v}.csv:
    description: "every system at the nominal speed in the three evaluation modes: RMS and improvement over passive"
  exact_preview_v{v}.csv:
    description: "wheelbase preview by the Padé model and by the exact delay, without and with look-ahead"
  pareto_v{v}.csv:
    description: "the fair comparison (beyond the paper): every design of the weights study (`make fronts`, copied from `report/snapshots/study_fronts/`): each controlled system on a log grid of its LQR weights and the passive car over its springs and dampers, on the exact-delay road at the nominal speed"
    columns:
      rho1: {type: number, unit: "(m/s^2)^-2", description: "weight on the human-perceived acceleration (0 for the fully active car: not applicable; empty for the passive car)"}
      rho2: {type: number, unit: "m^-2", description: "weight on the tyre deflections (empty for the passive car)"}
      rho3: {type: number, unit: "m^-2", description: "weight on the suspension deflections (empty for the passive car)"}
      rho4: {type: number, unit: "(m s)^-2", description: "weight on their integrals, Table 6's value (empty for the passive car)"}
      rhoR: {type: number, unit: "m^-2 (slow-active) or N^-2 (fully active)", description: "weight on the inputs (empty for the passive car)"}
      power_abs_mean_W: {type: number, unit: W, description: "mean absolute power of both actuators together, full band, from the exact covariance (0 for the passive car)"}
      on_front: {type: boolean, unit: "-", description: "no other design of the same system is at least as good on HPA, RTD and RSD and better on one"}
  pareto_points_v{v}.csv:
    description: "the paper's point designs evaluated as the weights study's designs: every system at Table 6's weights, the passive car of Table 1"
    columns:
      rho1: {type: number, unit: "(m/s^2)^-2", description: "weight on the human-perceived acceleration (empty for the passive car)"}
      rho2: {type: number, unit: "m^-2", description: "weight on the tyre deflections (empty for the passive car)"}
      rho3: {type: number, unit: "m^-2", description: "weight on the suspension deflections (empty for the passive car)"}
      rho4: {type: number, unit: "(m s)^-2", description: "weight on their integrals (empty for the passive car)"}
      rhoR: {type: number, unit: "m^-2 (slow-active) or N^-2 (fully active)", description: "weight on the inputs (empty for the passive car)"}
      status: {type: string, unit: "-", description: "ok, or failed"}
      reason: {type: string, unit: "-", description: "why the evaluation failed (empty when ok)"}
      n_freq: {type: integer, unit: "-", description: "frequency points of the grid its band RMS were taken on"}
      power_abs_mean_W: {type: number, unit: W, description: "mean absolute power of both actuators together (0 for the passive car)"}
  pareto_convergence_v{v}.csv:
    description: "the weights study's coarser frequency grid against the pipeline's on a few designs (each system's point design and the ends of its front in HPA)"
    columns:
      design: {type: string, unit: "-", description: "which design: the point design, or the front's design of least or most HPA"}
      metric: {type: string, unit: "-", description: "the reported metric (FTD ... HPA, WK)"}
      rms_fine: {type: number, unit: "per row: metric (m, HPA g, WK m/s^2)", description: "band RMS on the pipeline's grid"}
      rms_coarse: {type: number, unit: "per row: metric (m, HPA g, WK m/s^2)", description: "band RMS on the study's grid"}
      rel_diff: {type: number, unit: "-", description: "rms_coarse / rms_fine - 1"}
      note: {type: string, unit: "-", description: "why a design could not be compared (empty otherwise)"}
  fair_comparison_v{v}.csv:
    description: "the fair comparison's answers: for each question a candidate system's front against a reference's, the candidate's gain along their common range, at the reference's point design and between the Table 6 point designs, and where the wording rule's test holds"
    columns:
      question: {type: string, unit: "-", description: "fa_buys_ride (fully active against slow-active, same preview), preview_buys (a preview against none, same plant), comparable (conclusion 1), rear_station (wheelbase preview and the rear wheel station), power (fully active against slow-active: HPA at equal mean absolute actuator power, RTD at most the slow-active point design's, RSD at most the passive car's)"}
      candidate: {type: string, unit: "-", description: "system id of the candidate"}
      reference: {type: string, unit: "-", description: "system id of the reference"}
      criterion: {type: string, unit: "-", description: "the criterion compared (HPA, WK, RSD or RTD)"}
      axis: {type: string, unit: "-", description: "the criterion held equal along the fronts (power_abs_mean_W: the actuators' mean absolute power, W)"}
      bound: {type: string, unit: "-", description: "the third criterion, bounded by the passive car's value (power: by the reference's point design's)"}
      bound_value: {type: number, unit: m, description: "the bound's value"}
      test: {type: string, unit: "-", description: "the wording rule's test of the gain: better (beyond the tie), significant or comparable"}
      threshold_pct: {type: number, unit: "%", description: "the test's threshold, from `data/paper/wording_rules.yaml`"}
      point_axis: {type: number, unit: "per row: axis (m, HPA g, power W)", description: "the reference's point design's value of the axis"}
      gain_at_point_pct: {type: number, unit: "%", description: "the candidate front's gain over the reference front at point_axis, 100 (1 - candidate / reference)"}
      gain_points_pct: {type: number, unit: "%", description: "the candidate's Table 6 point design's gain over the reference's"}
      gain_min_pct: {type: number, unit: "%", description: "the least gain along the common range of the fronts"}
      gain_median_pct: {type: number, unit: "%", description: "the median gain along the common range (in log of the axis)"}
      gain_max_pct: {type: number, unit: "%", description: "the largest gain along the common range"}
      range_lo: {type: number, unit: "per row: axis (m, HPA g, power W)", description: "start of the common range of the axis: where both fronts have begun"}
      range_hi: {type: number, unit: "per row: axis (m, HPA g, power W)", description: "end of the common range: where the later front ends"}
      holds_share: {type: number, unit: "-", description: "share of the common range (in log of the axis) on which the test holds"}
      holds_at_weights: {type: boolean, unit: "-", description: "whether the test holds between the Table 6 point designs"}
      at_most_share: {type: number, unit: "-", description: "share of the common range (in log of the axis) on which the candidate's front lies on or below the reference's (gain >= 0)"}
  pareto_fronts_v{v}.csv:
    description: "the fronts the fair comparison's figure draws: for each system and panel the designs no other beats on both the axis and HPA, with the bounded criterion at most the passive car's"
    columns:
      axis: {type: string, unit: "-", description: "the criterion on the horizontal axis: RTD or RSD"}
      bound: {type: string, unit: "-", description: "the criterion held at most at the passive car's value: RSD or RTD"}
      bound_value: {type: number, unit: m, description: "the passive car's value of the bounded criterion"}
      axis_value: {type: number, unit: m, description: "the design's value of the axis criterion, rising along the front"}
      HPA: {type: number, unit: g, description: "the design's human-perceived acceleration RMS, falling along the front"}
  pareto_resolution_v{v}.csv:
    description: "how far a finer search moves the fully active and slow-active fronts where the fair comparison reads them: the least HPA at the slow-active point design's RTD, RSD at most the passive car's"
    columns:
      pair: {type: string, unit: "-", description: "the slow-active system of the pair (the same preview)"}
      role: {type: string, unit: "-", description: "candidate (fully active) or reference (slow-active)"}
      axis: {type: string, unit: "-", description: "the criterion held at most at: RTD"}
      at: {type: number, unit: m, description: "the slow-active point design's RTD"}
      bound: {type: string, unit: "-", description: "the criterion bounded: RSD"}
      bound_value: {type: number, unit: m, description: "the passive car's RSD"}
      grid: {type: number, unit: g, description: "the front's HPA there on the study's grid"}
      neighbours: {type: number, unit: g, description: "the same with every design half a grid step from the deciding one added"}
      search: {type: number, unit: g, description: "the same by a Nelder-Mead search over the family's swept weights (the least of it and neighbours)"}
      apart: {type: number, unit: g, description: "the same with the rear tyre and suspension weighted apart from the front ones (the least of both searches)"}
      apart_FTD: {type: number, unit: m, description: "the front tyre deflection of that design"}
      apart_FSD: {type: number, unit: m, description: "the front suspension deflection of that design"}
      apart_weights: {type: string, unit: "-", description: "its weights (rho2_front ... rho3_rear: the tyres and suspensions apart)"}
      resolution_pct: {type: number, unit: "%", description: "the grid's measured resolution there: how much the half-step neighbours lower the front, 100 (1 - neighbours / grid)"}
      evaluations: {type: integer, unit: "-", description: "designs evaluated for the row"}
  iso2631_wk.csv:
    description: "ISO 2631-1:1997's frequency weighting Wk (vertical, seated; its Annex A: `data/standards/iso2631_wk.yaml`) at the nominal one-third-octave centres of its Table 3, 0.5-80 Hz"
    columns:
      frequency_hz: {type: number, unit: Hz, description: "nominal one-third-octave centre frequency (IEC 61260 preferred number, as Table 3 lists it)"}
      weight: {type: number, unit: "-", description: "|Wk(j 2 pi f)|, the weighting factor of Table 3"}
  design_checks.csv:
    description: "checks of every design at the nominal speed"
    columns:
      riccati_residual: {type: number, unit: "-", description: "relative residual of the Riccati equation"}
      max_real_closed_loop: {type: number, unit: 1/s, description: "largest real part of the closed-loop eigenvalues"}
      joint_weight_min_eig_ratio: {type: number, unit: "-", description: "smallest over largest eigenvalue of [Q N; N' R]"}
      stabilisable: {type: boolean, unit: "-", description: "whether (A, B) is stabilisable"}
      P_min_eig: {type: number, unit: "-", description: "smallest eigenvalue of the Riccati solution P (units of the cost per state squared)"}
  closed_loop_eigenvalues.csv:
    description: "closed-loop eigenvalues of every design at the nominal speed"
    columns:
      index: {type: integer, unit: "-", description: "eigenvalue number, by real part"}
  pade_order_v{v}.csv:
    description: "Padé designs of each order and the exact-delay design on the exact-delay road"
    columns:
      plant: {type: string, unit: "-", description: "slow_active or fully_active"}
      kind: {type: string, unit: "-", description: "pade or exact"}
      pade_order: {type: integer, unit: "-", description: "order of the delay model (0: the exact-delay design)"}
      design: {type: string, unit: "-", description: "the design's id"}
      lq_cost: {type: number, unit: "-", description: "the performance index of eq 74 on the exact road (the weights' units)"}
  actuator_cost_v{v}.csv:
    description: "what each actuator costs on the exact-delay road (stationary covariance, and the cross-spectrum route)"
    columns:
      force_rms_N: {type: number, unit: N, description: "RMS force pushing the actuator's ends apart"}
      stroke_rms_m: {type: number, unit: m, description: "RMS extension"}
      stroke_rate_rms_m_s: {type: number, unit: m/s, description: "RMS extension rate"}
      power_mean_W: {type: number, unit: W, description: "mean delivered power (negative: the actuator absorbs)"}
      power_rms_W: {type: number, unit: W, description: "RMS delivered power"}
      power_abs_mean_W: {type: number, unit: W, description: "mean absolute power (an actuator that cannot regenerate)"}
  bump_peaks.csv:
    description: "the sine bump: peak, settling and residual of every signal of the bump systems"
    columns:
      peak: {type: number, unit: "per row: signal (m, HPA g)", description: "largest absolute value"}
      t_peak_s: {type: number, unit: s, description: "time of the peak"}
      peak_to_peak: {type: number, unit: "per row: signal (m, HPA g)", description: "largest minus smallest value"}
      settle_time_s: {type: number, unit: s, description: "last time the signal exceeds the settling fraction of its peak"}
      censored: {type: boolean, unit: "-", description: "the settling time falls in the last tenth of the run (the run ended first)"}
      end_s: {type: number, unit: s, description: "length of the run"}
      residual_rms: {type: number, unit: "per row: signal (m, HPA g)", description: "RMS after the bump has left the rear wheel"}
      final_abs: {type: number, unit: "per row: signal (m, HPA g)", description: "absolute value at the end of the run"}
  bump_integrator_check.csv:
    description: "RK4 against an exact first-order-hold discretisation on a finer grid"
    columns:
      dt_s: {type: number, unit: s, description: "RK4 step"}
      reference_dt_s: {type: number, unit: s, description: "step of the exact discretisation"}
      max_abs_diff_rel: {type: number, unit: "-", description: "largest difference relative to the signal's largest value"}
  rho_r_search.csv:
    description: "the calibration of the slow-active rho_R: every candidate's score on the fit and held-out claims"
    columns:
      subset: {type: string, unit: "-", description: "fit or held_out claims"}
      score: {type: number, unit: "-", description: "sum over the rows of -margin / half-width of the band (lower is better)"}
      reproduced: {type: integer, unit: "-", description: "rows reproduced"}
      rows: {type: integer, unit: "-", description: "rows scored"}
  calibration_rows.csv:
    description: "the calibration claims' ledger rows at every rho_R candidate"
  calibration_check.csv:
    description: "the held-out check: rho_R fitted on one subset, the other predicted"
    columns:
      fitted_on: {type: string, unit: "-", description: "the subset rho_R was fitted on"}
      role: {type: string, unit: "-", description: "fitted or predicted"}
  claims.csv:
    description: "the claims ledger: the cases behind each statement of the paper, one row per claim and evaluation road, our value and its verdict"
  statements.csv:
    description: "the judgement: one row per statement of the paper, its verdict on the paper's own method (paper mode), the other roads as robustness, its class and the evidence that decides it"
    columns:
      id: {type: string, unit: "-", description: "claim id of `data/paper/claims.yaml` (no road suffix)"}
      name: {type: string, unit: "-", description: "the statement's short readable name"}
      section: {type: string, unit: "-", description: "where the paper says it (section, figure, table, conclusion)"}
      sentence: {type: string, unit: "-", description: "the paper's sentence, shortened where marked ..."}
      verdict: {type: string, unit: "-", description: "reproduced, partly or not reproduced in paper mode (each design on its own design road, eqs 84-88), or of the statement's only row where the road does not matter"}
      verdict_pade: {type: string, unit: "-", description: "the verdict on one Padé-correlated road (empty where the road does not matter)"}
      verdict_exact: {type: string, unit: "-", description: "the verdict on the exact-delay road (empty where the road does not matter)"}
      class: {type: string, unit: "-", description: "reproduced; ambiguous (a plausible reading the text does not contradict reproduces it without making the ledger worse); contradicts the paper's model (no such reading does; the evidence says by how much); calibrated (not counted); or not diagnosed (the reading search's snapshot predates the verdict)"}
      verdict_previous: {type: string, unit: "-", description: "the verdict (paper mode) under the wording rules' previous revision"}
      fragile_under: {type: string, unit: "-", description: "a reproduced statement: the plausible readings (entry=reading, separated by |) that turn its verdict; empty: robust"}
      explained_by: {type: string, unit: "-", description: "an ambiguous statement: the reading that reproduces it"}
  ambiguities.csv:
    description: "the ambiguity register: each unclear passage, the reading taken and the computed effect"
    columns:
      id: {type: string, unit: "-", description: "register entry A1, A2, ..."}
      paper_text: {type: string, unit: "-", description: "what the paper says"}
      reading_chosen: {type: string, unit: "-", description: "the reading this replication takes"}
      alternatives: {type: string, unit: "-", description: "the other readings"}
      effect: {type: string, unit: "-", description: "their effect, computed by the pipeline"}
  hpa_readings.csv:
    description: "the passive HPA under every reading tried for the Table 5 gap"
    columns:
      reading: {type: string, unit: "-", description: "what is varied"}
      value: {type: string, unit: "-", description: "the reading"}
      hpa_g: {type: number, unit: g, description: "passive HPA RMS"}
      err_pct: {type: number, unit: "%", description: "relative to Table 5"}
      other_criteria_change_pct: {type: number, unit: "%", description: "largest change of FTD-RSD"}
  sensitivity.csv:
    description: "the register's sensitivity runs: RMS under the chosen and the alternative reading, exact-delay road"
    columns:
      alternative: {type: string, unit: "-", description: "the alternative reading"}
      "{c}_chosen": {type: number, unit: "m (HPA: g)", description: "RMS under the chosen reading"}
      "{c}_alt": {type: number, unit: "m (HPA: g)", description: "RMS under the alternative"}
      "{c}_change_pct": {type: number, unit: "%", description: "relative change"}
  monte_carlo_v{v}.csv:
    description: "the time-domain Monte Carlo by two routes against the frequency-domain RMS (exact-delay road), pooled over the replicates"
    columns:
      rms_frequency: {type: number, unit: "per row: criterion (m, HPA g)", description: "RMS from the frequency-domain PSD"}
      rms_time: {type: number, unit: "per row: criterion (m, HPA g)", description: "RMS from the simulation through the PSD chain's closed loop"}
      ci_low: {type: number, unit: "per row: criterion (m, HPA g)", description: "lower end of its pooled confidence interval"}
      ci_high: {type: number, unit: "per row: criterion (m, HPA g)", description: "upper end of its pooled confidence interval"}
      seed: {type: string, unit: "-", description: "root seed / the system's spawn index (numpy SeedSequence)"}
      replicates: {type: integer, unit: "-", description: "independent replicates of the first route"}
      paths: {type: integer, unit: "-", description: "independent paths simulated in all"}
      duration_s: {type: number, unit: s, description: "time simulated, warm-up included"}
      recorded_s: {type: number, unit: s, description: "time recorded after the warm-ups"}
      dt_s: {type: number, unit: s, description: "time step"}
      halfwidth_pct: {type: number, unit: "%", description: "half-width of the pooled interval relative to the RMS"}
      rms_eom: {type: number, unit: "per row: criterion (m, HPA g)", description: "RMS from the second route: the equations of motion typed from the parameters, the rear wheel reading the front road tau later, RK4; only the gains from the design"}
      eom_ci_low: {type: number, unit: "per row: criterion (m, HPA g)", description: "lower end of its pooled interval"}
      eom_ci_high: {type: number, unit: "per row: criterion (m, HPA g)", description: "upper end of its pooled interval"}
      eom_replicates: {type: integer, unit: "-", description: "replicates of the second route"}
      eom_paths: {type: integer, unit: "-", description: "independent paths the second route simulated in all"}
      eom_duration_s: {type: number, unit: s, description: "time simulated by the second route, warm-up included"}
      eom_dt_s: {type: number, unit: s, description: "the second route's RK4 step"}
      eom_halfwidth_pct: {type: number, unit: "%", description: "half-width of its pooled interval relative to the RMS"}
      rms_design_road: {type: number, unit: "per row: criterion (m, HPA g)", description: "frequency-domain RMS on the design's own road (mode paper of the RMS table: the Padé road for a Padé design, independent inputs for a design without wheelbase preview)"}
      design_road_gap: {type: number, unit: "per row: criterion (m, HPA g)", description: "rms_frequency minus rms_design_road: what the exact delay changes against the design's own road (for a Padé design, the Padé error)"}
      design_road_gap_eom: {type: number, unit: "per row: criterion (m, HPA g)", description: "rms_eom minus rms_design_road: the same difference as the second route measures it on the true delay"}
      design_road_gap_eom_low: {type: number, unit: "per row: criterion (m, HPA g)", description: "lower end of its pooled interval"}
      design_road_gap_eom_high: {type: number, unit: "per row: criterion (m, HPA g)", description: "upper end of its pooled interval"}
  monte_carlo_replicates_v{v}.csv:
    description: "every replicate's RMS and confidence interval, by route"
    columns:
      route: {type: string, unit: "-", description: "main (the PSD chain's closed loop) or eom (the equations of motion typed from the parameters)"}
      replicate: {type: integer, unit: "-", description: "replicate number"}
      seed: {type: string, unit: "-", description: "root seed / spawn key of the replicate"}
      rms: {type: number, unit: "per row: criterion (m, HPA g)", description: "the replicate's RMS"}
      inside: {type: boolean, unit: "-", description: "whether its interval holds the frequency-domain RMS"}
  monte_carlo_coverage_v{v}.csv:
    description: "how often the replicates' intervals hold the frequency-domain RMS, with a Wilson interval"
    columns:
      route: {type: string, unit: "-", description: "main or eom"}
      intervals: {type: integer, unit: "-", description: "replicate intervals"}
      inside: {type: integer, unit: "-", description: "intervals holding the frequency-domain value"}
      coverage: {type: number, unit: "-", description: "inside / intervals"}
      wilson_low: {type: number, unit: "-", description: "lower end of the coverage's Wilson interval"}
      wilson_high: {type: number, unit: "-", description: "upper end"}
      confidence: {type: number, unit: "-", description: "nominal confidence of each interval (and of the Wilson interval)"}
  actuator_monte_carlo_v{v}.csv:
    description: "the actuators' power from the simulated signals"
    columns:
      power_mean_W_mc: {type: number, unit: W, description: "mean delivered power from the simulation"}
      power_rms_W_mc: {type: number, unit: W, description: "RMS delivered power from the simulation"}
      ci_low: {type: number, unit: W, description: "lower end of the mean power's confidence interval"}
      ci_high: {type: number, unit: W, description: "upper end of the mean power's confidence interval"}
      rms_ci_low: {type: number, unit: W, description: "lower end of the RMS power's confidence interval"}
      rms_ci_high: {type: number, unit: W, description: "upper end of the RMS power's confidence interval"}
  diagnosis.csv:
    description: "the reading search's diagnosis of every validated row (from the snapshot `report/snapshots/study_readings`)"
    columns:
      class: {type: string, unit: "-", description: "reproduced, explained by a reading (an eligible variant reproduces it and its net effect on the ledger is at least zero), unexplained (or not diagnosed: the snapshot predates the verdict)"}
      explained_by: {type: string, unit: "-", description: "entry=reading list of the best explaining variant"}
      flips_under: {type: string, unit: "-", description: "a reproduced row: the eligible variants that turn it (separated by |); empty: robust"}
      passes_under: {type: string, unit: "-", description: "a failing row: the eligible variants that reproduce it, whatever their net effect (separated by |)"}
      verdict_under_best: {type: string, unit: "-", description: "the row's verdict under the best variant tried"}
      margin_under_best: {type: number, unit: "per ledger row: margin_unit", description: "its margin there"}
      best_net_rows: {type: integer, unit: "-", description: "rows (calibrated ones included) the explaining variant turns reproduced minus those it turns away from reproduced"}
      readings_tried: {type: integer, unit: "-", description: "eligible variants the row's diagnosis looked at: plausible readings the text does not contradict, no calibration, alone and in pairs"}
      movers: {type: integer, unit: "-", description: "single readings that move the row's margin"}
      depends_on: {type: string, unit: "-", description: "calibrations whose other values change the row's verdict"}
      best_reading: {type: string, unit: "-", description: "the best variant tried"}
  diagnosis_readings.csv:
    description: "each variant of the reading search: its effect on the whole ledger"
    columns:
      variant: {type: string, unit: "-", description: "entry=reading list (base: the readings in use)"}
      entries: {type: string, unit: "-", description: "register entries changed"}
      size: {type: integer, unit: "-", description: "number of readings changed"}
      eligible: {type: boolean, unit: "-", description: "whether the variant may explain a statement: plausible readings only, no calibration"}
      reproduced: {type: integer, unit: "-", description: "validated rows reproduced"}
      statements_reproduced: {type: integer, unit: "-", description: "validated statements reproduced (paper mode, or the statement's only row)"}
      statements_partly: {type: integer, unit: "-", description: "validated statements partly"}
      statements_not_reproduced: {type: integer, unit: "-", description: "validated statements not reproduced"}
      partly: {type: integer, unit: "-", description: "validated rows partly"}
      not_reproduced: {type: integer, unit: "-", description: "validated rows not reproduced"}
      fixes_n: {type: integer, unit: "-", description: "rows it turns reproduced, over every row, the calibrated ones included"}
      breaks_n: {type: integer, unit: "-", description: "reproduced rows it turns away from reproduced, the calibrated ones included"}
      net: {type: integer, unit: "-", description: "fixes minus breaks"}
      fixes: {type: string, unit: "-", description: "the rows it turns reproduced"}
      breaks: {type: string, unit: "-", description: "the rows it breaks"}
  rho_r_profile.csv:
    description: "every slow-active row's verdict and margin at each rho_R candidate"
    columns:
      claim: {type: string, unit: "-", description: "claim id"}
  rho_r_joint.csv:
    description: "the rho_R candidates at which every row of the Fig 6 and conclusion 1 claims is reproduced"
    columns:
      group: {type: string, unit: "-", description: "fit (Fig 6), held out (conclusion 1), or both"}
      rows: {type: integer, unit: "-", description: "ledger rows of the group"}
      rhoR_all_reproduced: {type: string, unit: "m^-2", description: "the candidates, space-separated"}
  road.csv:
    description: "what the road of a named run is: alpha, sigma2, the ISO 8608 Gd(n0) and class, the filter's corner"
    columns:
      quantity: {type: string, unit: "-", description: "alpha, sigma2, Gd_n0, iso8608_class, corner_rad_s, corner_hz or origin"}
      value: {type: string, unit: "per row: unit", description: "its value"}
  paper_car_table4.csv:
    description: "Table 4 of the paper's car (named runs)"
    columns:
      mode: {type: string, unit: "-", description: "the mode's name, by shape"}
      zeta: {type: number, unit: "-", description: "damping ratio"}
  paper_car_table5.csv:
    description: "Table 5 of the paper's car on this run's road at this run's speed (named runs)"
    columns:
      rms: {type: number, unit: "per row: unit", description: "RMS over the analysis band"}
  paper_car_rms_v{v}.csv:
    description: "the RMS table of the paper's car on this run's road at this run's settings (named runs)"
  paper_car_claims.csv:
    description: "the claims ledger of the paper's car on this run's road at this run's settings (named runs): the run's car is judged against it"
  road_effect.csv:
    description: "the road's own effect (named runs): the paper's passive car on the paper's road and on this run's, at this run's speed, exact-delay road"
    columns:
      reference_road: {type: number, unit: "per row: unit", description: "RMS over the analysis band on the paper's road"}
      this_road: {type: number, unit: "per row: unit", description: "RMS over the analysis band on this run's road"}
      ratio: {type: number, unit: "-", description: "this road's RMS over the paper road's"}
      improvement_pct: {type: number, unit: "%", description: "100 (1 - ratio): positive when this road gives the lower RMS"}
