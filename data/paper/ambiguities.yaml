# The paper's ambiguous or misprinted passages (DESIGN.md "Known issues") and
# the reading this replication takes. The "effect" column of
# report/tables/ambiguities.csv is computed by the pipeline
# (halfcar.register), never typed here.
- id: A1
  known_issue: 1
  paper_text: "Table 6 gives rho_R = 1.30e-4 once, for both families."
  reading: "Fully active: rho_R = 1.3e-4 N^-2 as printed. Slow-active: the input is a displacement demand in m, so rho_R is the candidate whose designs best reproduce the paper's stated slow-active results (Fig 5 ranking, 49 % at 7-10 m/s, the 17 m/s limit, 11 % / 3.5 % at 7.5 m/s)."
  alternatives: "rho_R = 1.3e-4 m^-2 for the slow-active car too; any other candidate of the search."
- id: A2
  known_issue: 2
  paper_text: "Eq 56: c_x(i) = A_s(2,i) + d A_s(4,i), i.e. pitch acceleration + d times heave acceleration."
  reading: "a_d = x'' - d theta'': the vertical acceleration of a seat d = 0.32 m behind the CG (pitch positive nose up). A seat behind the CG is where a driver sits in a car whose CG is 1.1 m behind the front axle, and it is the side that brings the passive HPA nearest Table 5."
  alternatives: "Seat in front of the CG (x'' + d theta''); eq 56 as printed (theta'' + d x'', mixing rad/s^2 and m/s^2)."
- id: A3
  known_issue: 3
  paper_text: "Eq 73-74 weight a_d^2, while the text says human perception of vibration is considered in the design and the HPA filter states are part of the design model (eq 59-61)."
  reading: "rho_1 weights the human-perceived acceleration a_p = h_q' q (the filtered a_d), so the HPA filter states shape the gains."
  alternatives: "rho_1 weights the raw a_d of eq 73; the HPA states then do not change the gains."
- id: A4
  known_issue: 4
  paper_text: "Eq 84-85 write the closed loop with A_sc and +B R^-1 B' r, and eq 85 and 88 use e^{A_c sigma}; eq 83 has e^{A_c' sigma}."
  reading: "The closed loop is x' = A_c x - B R^-1 B' r + D xi with A_c = A_sc - B K1, and the kernel is e^{A_c' sigma} of eq 83 (the optimal preview law)."
  alternatives: "The kernel e^{A_c sigma} as printed in eq 85 and 88."
- id: A5
  known_issue: 5
  paper_text: "Eq 62 prints e^{-tau s} = (a0 - a1 s) / (a0 + a1 s), a first-order form; eq 65 realises a second-order system with a0 = 12 / tau^2, a1 = 6 / tau."
  reading: "The second-order Padé approximant (s^2 - a1 s + a0) / (s^2 + a1 s + a0), which is exactly what eq 63-65 realise (the text says 'second-order Padé')."
  alternatives: "The first-order form of eq 62, (2 - tau s) / (2 + tau s)."
- id: A6
  known_issue: 6
  paper_text: "Eq 32-33: p' = S x_s, 'the integral of the suspension working space', with S missing from the text."
  reading: "S selects the suspension deflections, p' = [x_a - x1, x_b - x2] (eq 76's Delta_s), so the integral action levels the body on its suspension."
  alternatives: "S selects the actuator strokes x_a - x3, x_b - x4 (slow-active only)."
- id: A7
  known_issue: 7
  paper_text: "Table 4 labels the 57.17 rad/s mode 'front wheel hop' and the 78.34 rad/s mode 'rear wheel hop'."
  reading: "Modes are named by their shape (kinetic-energy share of each degree of freedom): the 57 rad/s mode is the heavier rear wheel (m2 = 54.43 kg), the 78 rad/s mode the lighter front wheel."
  alternatives: "The paper's labels (sorted by frequency)."
- id: A8
  known_issue: 8
  paper_text: "Table 6's layout is garbled; the fully active rho_1 is '—' ('not applicable')."
  reading: "Columns read in order (FA / SA): rho_1 — / 7.5e-3, rho_2 7e4 / 4.15e3, rho_3 6e4 / 75, rho_4 1e6 / 1e3; the fully active rho_1 is 0."
  alternatives: "The fully active rho_1 equal to the slow-active 7.5e-3."
- id: A9
  known_issue: null
  paper_text: "Table 5: passive HPA RMS 0.02362 g; the text does not say which road, filter or seat produced it."
  reading: "Exact-delay road, eq 58 filter, seat behind the CG (A2). The remaining gap is reported, not tuned away."
  alternatives: "Every combination of seat side, filtered or raw a_d, and road (exact, Padé 2, Padé 1, independent) in report/tables/hpa_readings.csv."
- id: A10
  known_issue: null
  paper_text: "Section 3.3 evaluates each design through its own design model: designs without wheelbase preview assume independent front and rear inputs."
  reading: "Both evaluation modes are produced: 'paper' (own design model) and 'exact' (one road with the exact wheelbase delay for every design); the ledger says which mode each verdict uses."
  alternatives: "Only one of the two modes."
- id: A11
  known_issue: null
  paper_text: "Table 3 gives L_b1 = 1-10 m; eq 50 says t_b1 is 'also the preview time'; Fig 9 uses v = 10 m/s and t_p = 0.3 s."
  reading: "L_b1 = v t_p = 3 m, so the sensor sees the bump start at t = 0."
  alternatives: "Any L_b1 in 1-10 m (it only shifts the response in time once L_b1 >= v t_p)."
