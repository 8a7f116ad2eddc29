# The paper's ambiguous or misprinted passages and the reading this
# replication takes. The "effect" of each entry names the function of
# halfcar/evidence/register.py (by kind) that computes its effect column of
# report/tables/ambiguities.csv, with that function's parameters; nothing in
# the effect column is typed here.
#
# "search" lists the alternatives the reading search (halfcar.evidence.diagnosis,
# the study data/studies/readings.yaml) tries on the whole ledger: only those a
# reader of the text could hold (plausible: true); the others are listed with the
# reason they are not tried. Every alternative was reviewed against the text on
# 2026-12-23: one the text contradicts is not plausible (A5, A6, A8). The
# alternatives of a calibration (A1's rho_R, A2's seat side: the calibrations of
# data/paper/claims.yaml) are tried to profile the calibration, never to explain
# a statement. A reading is {reading: <Readings field>, value: ...};
# a weight {weight: <family>.<key>, value: ...} or, for a grid from the run's
# settings, {weight: ..., values: <config key>}. "not_searched" says why an entry
# has nothing to try.
- id: A1
  paper_text: "Table 6 gives $\\rho_R = 1.30 \\times 10^{-4}$ once, for both families."
  reading: "Fully active: $\\rho_R = 1.3 \\times 10^{-4}$ N$^{-2}$ as printed. Slow-active: the input is a displacement demand in m, so $\\rho_R$ is fitted to the Fig 6 statements (the calibration subset of data/paper/claims.yaml); those ledger rows are 'calibrated' and not counted as reproduced, and conclusion 1's numbers at 7.5 m/s are predicted."
  alternatives: "$\\rho_R = 1.3 \\times 10^{-4}$ m$^{-2}$ for the slow-active car too; any other candidate; fitting on conclusion 1 instead (the held-out check)."
  effect: {kind: calibration, table6_value: 1.3e-4, systems: [sa_ic, sa_ic_cr]}
  search:
    - {weight: slow_active.rhoR, values: rho_r_candidates, plausible: true, why: "the paper gives no value for a displacement input: every candidate of the calibration's grid, 1.3e-4 (Table 6 read literally) included"}
- id: A2
  paper_text: "Eq 56: $c_x(i) = A_s(2,i) + d\\,A_s(4,i)$, i.e. pitch acceleration plus $d$ times heave acceleration."
  reading: "$a_d = \\ddot x - d\\,\\ddot\\theta$: the vertical acceleration of a seat $d$ = 0.32 m behind the CG (pitch positive nose up). This is a declared calibration (data/paper/claims.yaml, calibrations): the side was chosen knowing that behind brings the passive HPA nearest Table 5, so the Table 5 HPA row is 'calibrated'. The text alone points the other way: eq 56 with its rows read as heave plus $d$ times pitch keeps the + sign, a seat in front of the CG."
  alternatives: "Seat in front of the CG ($\\ddot x + d\\,\\ddot\\theta$), the text's own sign; eq 56 as printed ($\\ddot\\theta + d\\,\\ddot x$, mixing rad/s$^2$ and m/s$^2$)."
  effect: {kind: reading, reading: driver_side, alternatives: [front, eq56_literal], systems: [sa_ic, fa_ic]}
  search:
    - {reading: driver_side, value: front, plausible: true, why: "eq 56 with its rows read as heave + d pitch: the + sign puts the seat in front of the CG"}
    - {reading: driver_side, value: eq56_literal, plausible: false, why: "adds a pitch acceleration in rad/s^2 to a heave acceleration in m/s^2: not a physical acceleration"}
- id: A3
  paper_text: "Eq 73-74 weight $a_d^2$, while the text says human perception of vibration is considered in the design and the HPA filter states are part of the design model (eq 59-61)."
  reading: "$\\rho_1$ weights the human-perceived acceleration $a_p = h_q^T q$ (the filtered $a_d$), so the HPA filter states shape the gains."
  alternatives: "$\\rho_1$ weights the raw $a_d$ of eq 73; the HPA states then do not change the gains."
  effect: {kind: reading, reading: weighted_acceleration, alternatives: [a_d], systems: [sa_ic, sa_ic_cr, fa_ic]}
  search:
    - {reading: weighted_acceleration, value: a_d, plausible: true, why: "eq 73-74 as printed"}
- id: A4
  paper_text: "Eq 84-85 write the closed loop with $A_{sc}$ and $+B R^{-1} B^T r$, and eqs 85 and 88 use $e^{A_c \\sigma}$; eq 83 has $e^{A_c^T \\sigma}$."
  reading: "The closed loop is $\\dot x = A_c x - B R^{-1} B^T r + D \\xi$ with $A_c = A_{sc} - B K_1$, and the kernel is $e^{A_c^T \\sigma}$ of eq 83 (the optimal preview law)."
  alternatives: "The kernel $e^{A_c \\sigma}$ as printed in eqs 85 and 88."
  effect: {kind: reading, reading: preview_kernel, alternatives: [as_printed], systems: [sa_ic_cr_la, fa_ic_cr_la]}
  search:
    - {reading: preview_kernel, value: as_printed, plausible: true, why: "eqs 85 and 88 as printed"}
- id: A5
  paper_text: "Eq 62 prints $e^{-\\tau s} = (a_0 - a_1 s)/(a_0 + a_1 s)$, a first-order form; eq 65 realises a second-order system with $a_0 = 12/\\tau^2$, $a_1 = 6/\\tau$."
  reading: "The second-order Padé approximant $(s^2 - a_1 s + a_0)/(s^2 + a_1 s + a_0)$, which is exactly what eq 63-65 realise (the text says 'second-order Padé'). Beyond the paper, the Padé-order study designs orders 1 to 6 and the exact-delay designs need no delay model."
  alternatives: "The first-order form of eq 62, $(2 - \\tau s)/(2 + \\tau s)$."
  effect: {kind: reading, reading: pade_order, alternatives: [1], systems: [sa_ic_cr, fa_ic_cr]}
  search:
    - {reading: pade_order, value: 1, plausible: false, why: "contradicted by the text: section 2.5 calls it 'the second-order Padé approximation' and gives its constants for N = 2, a0 = 12/tau^2 and a1 = 6/tau (Athans and Falb); eq 62's first-order form is a misprint of the order-2 one (reviewed 2026-12-23)"}
- id: A6
  paper_text: "Eq 32-33: $\\dot p = S x_s$, 'the integral of the suspension working space', with $S$ missing from the text."
  reading: "$S$ selects the suspension deflections, $\\dot p = (x_a - x_1, x_b - x_2)$ (eq 76's $\\Delta_s$), so the integral action levels the body on its suspension."
  alternatives: "$S$ selects the actuator strokes $x_a - x_3$, $x_b - x_4$ (slow-active only)."
  effect: {kind: reading, reading: integral_signal, alternatives: [actuator_stroke], systems: [sa_ic, sa_ic_cr]}
  search:
    - {reading: integral_signal, value: actuator_stroke, plausible: false, why: "contradicted by the text: after eq 74, 'p_j are the suspension deflection integrals'; 'suspension working space' (eq 32) names the same suspension deflection (reviewed 2026-12-23)"}
- id: A7
  paper_text: "Table 4 labels the 57.17 rad/s mode 'front wheel hop' and the 78.34 rad/s mode 'rear wheel hop'."
  reading: "Modes are named by their shape (kinetic-energy share of each degree of freedom): the 57 rad/s mode is the heavier rear wheel ($m_2$ = 54.43 kg), the 78 rad/s mode the lighter front wheel."
  alternatives: "The paper's labels (sorted by frequency)."
  effect: {kind: mode_shapes}
  not_searched: "a name, not a computation: the Table 4 rows compare modes matched by shape; the paper's labels would compare the 57 rad/s rear-wheel mode with the front wheel's"
- id: A8
  paper_text: "Table 6's layout is garbled; the fully active $\\rho_1$ is '—' ('not applicable')."
  reading: "Columns read in order (FA / SA): $\\rho_1$ — / $7.5 \\times 10^{-3}$, $\\rho_2$ $7 \\times 10^4$ / $4.15 \\times 10^3$, $\\rho_3$ $6 \\times 10^4$ / 75, $\\rho_4$ $10^6$ / $10^3$; the fully active $\\rho_1$ is 0."
  alternatives: "The fully active $\\rho_1$ equal to the slow-active $7.5 \\times 10^{-3}$."
  effect: {kind: weights, family: fully_active, key: rho1, value_from: slow_active.rho1, systems: [fa_ic, fa_ic_cr]}
  search:
    - {weight: fully_active.rho1, value: 7.5e-3, plausible: false, why: "contradicted by the text: section 4 says 'the weighting factor, rho_1, is not applicable for fully active systems' (reviewed 2026-12-23)"}
- id: A9
  paper_text: "Table 5: passive HPA RMS 0.02362 g; the text does not say which road, filter, seat or integration produced it."
  reading: "Exact-delay road, eq 58 filter, seat behind the CG (A2), Simpson's rule on a 4000-point log grid. The remaining gap is reported, not tuned away."
  alternatives: "Every combination of seat side, filtered or raw $a_d$ and road; the pitch inertia that gives Table 4's pitch frequency; a 2.0 m wheelbase in the delay; coarse linear integration grids; the $h_q$ entries swapped; the filter read in Hz; the seat distance that would match (report/tables/hpa_readings.csv)."
  effect: {kind: hpa_gap, paper_value: 0.02362}
  not_searched: "its alternatives redefine the passive HPA only (road: A10, seat: A2, the filter's coefficients, the grid); hpa_readings.csv gives each one's value"
- id: A10
  paper_text: "Section 3.3 evaluates each design through its own design model: designs without wheelbase preview assume independent front and rear inputs, designs with it the Padé-correlated road."
  reading: "Three evaluation modes: 'paper' (each design on its own design road, as the paper does), 'pade' (every design and the passive car on one Padé-correlated road) and 'exact' (one road with the exact wheelbase delay). paper vs pade isolates the mixed-road effect, pade vs exact the Padé-phase effect; the ledger gives each verdict in each mode."
  alternatives: "Only one of the modes."
  effect: {kind: evaluation_roads, systems: [sa_ic, sa_ic_cr, fa_ic, fa_ic_cr]}
  not_searched: "every verdict is already given in each of the three modes"
- id: A11
  paper_text: "Table 3 gives $L_{b1}$ = 1-10 m; eq 50 says $t_{b1}$ is 'also the preview time'; Fig 9 uses $v$ = 10 m/s and $t_p$ = 0.3 s."
  reading: "$L_{b1} = v\\,t_p$ = 3 m, so the sensor sees the bump start at $t = 0$."
  alternatives: "Any $L_{b1}$ in 1-10 m (it only shifts the response in time once $L_{b1} \\ge v\\,t_p$)."
  effect: {kind: bump_start}
  not_searched: "once L_b1 >= v t_p a later start only shifts every response in time"
- id: A12
  paper_text: "Section 4.2: 'better damped responses', 'quickly damping out oscillations' (Fig 9), with no measure given."
  reading: "The settling time of a signal is the last instant at which it exceeds 5 % of its own peak, in a 10 s run that lets every system settle; a settling time in the last 10 % of the run is marked censored (the run was too short to see it) and cannot support 'quicker'. Differences within the negligible 2 % are ties. The residual RMS after the bump has left the rear wheel is shown beside it."
  alternatives: "Other thresholds (2 %, 10 %), the residual RMS, or the 3 s window of Fig 9."
  effect: {kind: settling}
  search:
    - {reading: settling_fraction, value: 0.02, plausible: true, why: "a stricter settling band"}
    - {reading: settling_fraction, value: 0.10, plausible: true, why: "a looser settling band"}
- id: A13
  paper_text: "The introduction motivates the slow-active system by its 'reduced power consumption'; the paper computes no force, stroke or power."
  reading: "Beyond the paper: each actuator's force is the force with which it pushes its two ends apart, its stroke its extension, its power force times extension rate (W, delivered to the car). Fully active: the force generator between body and wheel (its force $u$ is a tension, like $F_a$ of eq 6, so the push is $-u$; the stroke is the suspension deflection). Slow-active: the actuator between the body tip and the spring top (eq 18), carrying the spring force $k\\,(x_{wheel} - x_{top})$, stroke $x_a - x_3$."
  alternatives: "Counting only the delivered power (an actuator that cannot regenerate: the mean of $|P|$, also reported)."
  effect: {kind: actuators, systems: [sa_ic, fa_ic]}
  not_searched: "beyond the paper: no claim reads the actuators"
- id: A14
  paper_text: "Section 3.2: human perception is 'a shape filter' defined 'in the vertical and longitudinal directions (ISO 2631-1, 1997)'; eq 58 realises the vertical one with the matrices of Muller et al. (1979)."
  reading: "HPA, the criterion the claims read, is eq 58's filter (Muller et al., 1979) on $a_d$, in g, as the paper computes it. Beyond the paper, WK is reported beside it: $a_d$ weighted by ISO 2631-1:1997's Wk (its Annex A, `data/standards/iso2631_wk.yaml`), in m/s$^2$, a reported metric that no claim reads."
  alternatives: "ISO 2631-1:1997's Wk, the standard the text cites, in place of eq 58's filter."
  effect: {kind: weighting, systems: [sa_ic, fa_ic, sa_ic_cr_la, fa_ic_cr_la]}
  not_searched: "WK is a reported metric, not a reading the claims depend on: the claims read the paper's HPA (eq 58) and no other criterion"
