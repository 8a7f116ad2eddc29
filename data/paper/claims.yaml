# The claims ledger: every quantitative or checkable statement of the paper,
# as data. halfcar.claims computes our value for each from the pipeline's
# outputs and gives the verdict; nothing here is a result.
#
# kinds (see halfcar/claims.py for the exact rules):
#   table_value     a number from a generated table against the paper's value
#   rms_compare     improvement over passive of system A against system B (rms_v20.csv)
#   psd_band        PSD of a system against a reference over a band (fraction of the band that holds)
#   speed_metric    wheelbase-preview metrics of the slow-active speed sweeps (Fig 6, conclusion 1)
#   preview_gain    improvement over SA+IC at a preview time (Fig 8, conclusion 2)
#   preview_saturation  improvement no longer grows beyond a preview time (Fig 8)
#   rms_best        one system's RMS no larger than the others' (Fig 7)
#   bump            peak / settling comparisons of the sine-bump table (section 4.2)
#   search_best     the slow-active rho_R in use is the search's best (ambiguity A1)
# Verdicts: reproduced, partly, not reproduced. "tolerance" is absolute in the
# claim's unit unless "relative: true".

claims:
  # ---- Table 4: passive modes (matched by mode shape, DESIGN.md issue 7)
  - {id: T4-heave-wn, where: Table 4, claim: "Body heave natural frequency", kind: table_value, table: table4, select: {mode: body_heave}, column: wn_rad_s, paper_value: 8.093, unit: rad/s, tolerance: 0.02, relative: true}
  - {id: T4-heave-zeta, where: Table 4, claim: "Body heave damping ratio", kind: table_value, table: table4, select: {mode: body_heave}, column: zeta, paper_value: 0.079, unit: "-", tolerance: 0.02, relative: true}
  - {id: T4-pitch-wn, where: Table 4, claim: "Body pitch natural frequency", kind: table_value, table: table4, select: {mode: body_pitch}, column: wn_rad_s, paper_value: 10.5, unit: rad/s, tolerance: 0.02, relative: true}
  - {id: T4-pitch-zeta, where: Table 4, claim: "Body pitch damping ratio", kind: table_value, table: table4, select: {mode: body_pitch}, column: zeta, paper_value: 0.116, unit: "-", tolerance: 0.02, relative: true}
  - {id: T4-hop57-wn, where: Table 4, claim: "Wheel-hop mode printed 'front', 57.173 rad/s (by shape the rear wheel)", kind: table_value, table: table4, select: {mode: rear_wheel_hop}, column: wn_rad_s, paper_value: 57.173, unit: rad/s, tolerance: 0.02, relative: true}
  - {id: T4-hop57-zeta, where: Table 4, claim: "Wheel-hop mode printed 'front', damping ratio 0.1", kind: table_value, table: table4, select: {mode: rear_wheel_hop}, column: zeta, paper_value: 0.1, unit: "-", tolerance: 0.02, relative: true}
  - {id: T4-hop78-wn, where: Table 4, claim: "Wheel-hop mode printed 'rear', 78.338 rad/s (by shape the front wheel)", kind: table_value, table: table4, select: {mode: front_wheel_hop}, column: wn_rad_s, paper_value: 78.338, unit: rad/s, tolerance: 0.02, relative: true}
  - {id: T4-hop78-zeta, where: Table 4, claim: "Wheel-hop mode printed 'rear', damping ratio 0.1", kind: table_value, table: table4, select: {mode: front_wheel_hop}, column: zeta, paper_value: 0.1, unit: "-", tolerance: 0.02, relative: true}
  # ---- Table 5: passive RMS at 20 m/s
  - {id: T5-FTD, where: Table 5, claim: "Passive front tyre deflection RMS", kind: table_value, table: table5, select: {criterion: FTD}, column: rms, paper_value: 0.00125, unit: m, tolerance: 0.02, relative: true}
  - {id: T5-RTD, where: Table 5, claim: "Passive rear tyre deflection RMS", kind: table_value, table: table5, select: {criterion: RTD}, column: rms, paper_value: 0.00143, unit: m, tolerance: 0.02, relative: true}
  - {id: T5-FSD, where: Table 5, claim: "Passive front suspension deflection RMS", kind: table_value, table: table5, select: {criterion: FSD}, column: rms, paper_value: 0.00402, unit: m, tolerance: 0.02, relative: true}
  - {id: T5-RSD, where: Table 5, claim: "Passive rear suspension deflection RMS", kind: table_value, table: table5, select: {criterion: RSD}, column: rms, paper_value: 0.00351, unit: m, tolerance: 0.02, relative: true}
  - {id: T5-HPA, where: Table 5, claim: "Passive human perceived acceleration RMS", kind: table_value, table: table5, select: {criterion: HPA}, column: rms, paper_value: 0.02362, unit: g, tolerance: 0.02, relative: true}
  # ---- Section 4.1, Fig 4
  - {id: F4a-SA-attenuates, where: "Section 4.1, Fig 4(a)", claim: "The slow-active system attenuates the front tyre deflection spectrum in 0.6-2 Hz", kind: psd_band, system: sa_ic, reference: passive, criterion: FTD, band_hz: [0.6, 2.0], relation: below}
  - {id: F4a-SA-follows, where: "Section 4.1, Fig 4(a)", claim: "The slow-active front tyre deflection spectrum follows the passive one above 6 Hz (within a factor 2 here)", kind: psd_band, system: sa_ic, reference: passive, criterion: FTD, band_hz: [6.0, 30.0], relation: within, factor: 2.0}
  - {id: F4a-FA-amplifies, where: "Section 4.1, Fig 4(a)", claim: "The fully active system amplifies the front tyre deflection response above 3 Hz", kind: psd_band, system: fa_ic, reference: passive, criterion: FTD, band_hz: [3.0, 30.0], relation: above}
  - {id: F4b-low-travel, where: "Section 4.1, Fig 4(b)", claim: "Active systems show increased suspension travel at low frequencies (below 0.5 Hz here)", kind: psd_band, system: [sa_ic, fa_ic], reference: passive, criterion: FSD, band_hz: [0.1, 0.5], relation: above}
  - {id: F4b-body-resonance, where: "Section 4.1, Fig 4(b)", claim: "... accompanied by decreased amplification around the body resonance frequencies (1-2 Hz here)", kind: psd_band, system: [sa_ic, fa_ic], reference: passive, criterion: FSD, band_hz: [1.0, 2.0], relation: below}
  - {id: F4b-SA-as-FA, where: "Section 4.1, Fig 4(b)", claim: "The slow-active system is as effective in damping body resonances as the fully active system (FSD spectra within a factor 1.5 over 1-2 Hz here)", kind: psd_band, system: sa_ic, reference: fa_ic, criterion: FSD, band_hz: [1.0, 2.0], relation: within, factor: 1.5}
  - {id: F4c-peaks-suppressed, where: "Section 4.1, Fig 4(c)", claim: "The passive HPA spectrum's body-resonance peaks are suppressed significantly by the controlled suspensions (1-2 Hz)", kind: psd_band, system: [sa_ic, fa_ic], reference: passive, criterion: HPA, band_hz: [1.0, 2.0], relation: below}
  - {id: F4c-wheel-hop, where: "Section 4.1, Fig 4(c)", claim: "... with negligible compromise of isolation at the wheel-hop frequency (HPA at most twice the passive over 8-14 Hz here)", kind: psd_band, system: [sa_ic, fa_ic], reference: passive, criterion: HPA, band_hz: [8.0, 14.0], relation: not_above, factor: 2.0}
  # ---- Section 4.1, Fig 5
  - {id: F5-ride, where: "Section 4.1, Fig 5", claim: "The fully active suspension has better ride-quality (HPA) improvement than the slow-active systems", kind: rms_compare, better: [fa_ic], worse: [sa_ic, sa_ic_cr], criteria: [HPA]}
  - {id: F5-handling, where: "Section 4.1, Fig 5", claim: "The slow-active systems have more improvement in handling (tyre deflections)", kind: rms_compare, better: [sa_ic], worse: [fa_ic], criteria: [FTD, RTD]}
  - {id: F5-packaging, where: "Section 4.1, Fig 5", claim: "The slow-active systems have more improvement in packaging (suspension deflections)", kind: rms_compare, better: [sa_ic], worse: [fa_ic], criteria: [FSD, RSD]}
  - {id: F5-marginal, where: "Section 4.1 and conclusion 1", claim: "Fully active systems have only marginally greater performance potential than the slow-active one (HPA improvements within 15 percentage points here)", kind: rms_compare, better: [fa_ic], worse: [sa_ic], criteria: [HPA], margin_pct: 15.0}
  # ---- Section 4.1, Fig 6 and conclusion 1
  - {id: F6-peak-49, where: "Section 4.1, Fig 6", claim: "Optimum RSD improvement of SA+IC+Cr over passive, up to 49 %, at 7-10 m/s", kind: speed_metric, metric: rsd_peak_7_10_pct, paper_value: 49.0, unit: "%", tolerance: 3.0}
  - {id: F6-peak-speed, where: "Section 4.1, Fig 6", claim: "The optimum RSD improvement is achieved at speeds from 7 to 10 m/s", kind: speed_metric, metric: rsd_peak_speed_m_s, paper_range: [7.0, 10.0], unit: m/s, tolerance: 1.0}
  - {id: F6-limit-17, where: "Section 4.1, Fig 6", claim: "The slow-active wheelbase-preview improvement is limited to speeds up to 17 m/s (gain over SA+IC below 2 % beyond)", kind: speed_metric, metric: limit_speed_m_s, paper_value: 17.0, unit: m/s, tolerance: 2.0}
  - {id: C1-rsd-11, where: "Conclusion 1", claim: "At 7.5 m/s wheelbase preview improves the slow-active RSD by about 11 % over the uncorrelated case", kind: speed_metric, metric: cr_rsd_gain_7p5_pct, paper_value: 11.0, unit: "%", tolerance: 3.0}
  - {id: C1-ride-3.5, where: "Conclusion 1", claim: "... with a degradation in ride quality of about 3.5 %", kind: speed_metric, metric: cr_ride_loss_7p5_pct, paper_value: 3.5, unit: "%", tolerance: 2.0}
  - {id: C1-handling-0, where: "Conclusion 1", claim: "... and no effect on handling (tyre deflections change by less than 1 % here)", kind: speed_metric, metric: cr_handling_change_7p5_pct, paper_value: 0.0, unit: "%", tolerance: 1.0}
  - {id: F6-rear-gain, where: "Section 4.1", claim: "Wheelbase preview significantly improves the rear wheel station RMS at low speed (SA+IC+Cr RSD below SA+IC at 7.5 m/s by more than 5 %)", kind: speed_metric, metric: cr_rsd_gain_7p5_pct, threshold: 5.0, unit: "%"}
  # ---- Section 4.1, Fig 7
  - {id: F7a-LA-RTD, where: "Section 4.1, Fig 7(a)", claim: "Look-ahead preview (t_p = 0.2 s) improves rear tyre deflection in 0.7-3.1 Hz relative to no preview", kind: psd_band, system: sa_ic_la, reference: sa_ic, criterion: RTD, band_hz: [0.7, 3.1], relation: below}
  - {id: F7b-LA-RSD, where: "Section 4.1, Fig 7(b)", claim: "Look-ahead preview gives remarkable rear suspension deflection improvements in 0.1-2 Hz", kind: psd_band, system: sa_ic_la, reference: sa_ic, criterion: RSD, band_hz: [0.1, 2.0], relation: below}
  - {id: F7c-LA-HPA, where: "Section 4.1, Fig 7(c)", claim: "Look-ahead preview gives significant HPA improvements in 0.9-4 Hz", kind: psd_band, system: sa_ic_la, reference: sa_ic, criterion: HPA, band_hz: [0.9, 4.0], relation: below}
  - {id: F7-combined-best, where: "Section 4.1, Fig 7", claim: "The combination of wheelbase and look-ahead preview gives the best rear wheel station and HPA performance of all slow-active systems", kind: rms_best, system: sa_ic_cr_la, others: [sa_ic, sa_ic_cr, sa_ic_la], criteria: [RTD, RSD, HPA]}
  - {id: F7-front-no-gain, where: "Section 4.1, Fig 7", claim: "The combined preview gives no further front wheel station improvement over the individual previews (within 2 %)", kind: rms_best, system: sa_ic_cr_la, others: [sa_ic_cr, sa_ic_la], criteria: [FTD, FSD], no_further_pct: 2.0}
  # ---- Section 4.1, Fig 8 and conclusion 2
  - {id: F8a-RTD-7, where: "Section 4.1, Fig 8(a)", claim: "Combined preview reduces the rear tyre deflection RMS by more than 7 % at t_p = 0.3 s", kind: preview_gain, criteria: [RTD], preview_s: 0.3, threshold: 7.0}
  - {id: F8b-SD-10, where: "Section 4.1, Fig 8(b)", claim: "Combined preview reduces the suspension deflection RMS by more than 10 % at t_p = 0.3 s", kind: preview_gain, criteria: [FSD, RSD], preview_s: 0.3, threshold: 10.0}
  - {id: F8c-HPA-7, where: "Section 4.1, Fig 8(c)", claim: "Combined preview reduces HPA by more than 7 % at t_p = 0.4 s", kind: preview_gain, criteria: [HPA], preview_s: 0.4, threshold: 7.0}
  - {id: F8-all-reduced, where: "Section 4.1, Fig 8", claim: "Combined preview significantly reduces the RMS of all vehicle characteristics (every criterion improved at t_p = 0.4 s)", kind: preview_gain, criteria: [FTD, RTD, FSD, RSD, HPA], preview_s: 0.4, threshold: 0.0}
  - {id: F8-optimum, where: "Section 4.1, Fig 8", claim: "There is an optimum preview time beyond which there is no further improvement (less than 1 percentage point gained from 0.4 to 0.8 s)", kind: preview_saturation, criteria: [FTD, RTD, FSD, RSD, HPA], from_s: 0.4, to_s: 0.8, tolerance: 1.0}
  - {id: C2-ride-7, where: "Conclusion 2", claim: "About 7 % ride comfort improvement with combined preview over no preview at 20 m/s and t_p = 0.4 s", kind: preview_gain, criteria: [HPA], preview_s: 0.4, paper_value: 7.0, tolerance: 3.0}
  # ---- Section 4.2, Fig 9
  - {id: B-active-smaller, where: "Section 4.2, Fig 9", claim: "Active suspensions (SA and FA with combined preview) exhibit smaller responses than passive (peak of each signal)", kind: bump, systems: [sa_ic_cr_la, fa_ic_cr_la], reference: passive, measure: peak, relation: below}
  - {id: B-active-damped, where: "Section 4.2, Fig 9", claim: "... and better damped responses (earlier settling, 5 % of peak)", kind: bump, systems: [sa_ic_cr_la, fa_ic_cr_la], reference: passive, measure: settle_time_s, relation: below}
  - {id: B-FA-peaks, where: "Section 4.2, Fig 9", claim: "The fully active suspension has the best results in reduction of peak amplitudes", kind: bump, systems: [fa_ic_cr_la], reference: sa_ic_cr_la, measure: peak, relation: below}
  - {id: B-FA-settle, where: "Section 4.2, Fig 9", claim: "... and in quickly damping out oscillations", kind: bump, systems: [fa_ic_cr_la], reference: sa_ic_cr_la, measure: settle_time_s, relation: below}
  - {id: B-preview-SD, where: "Section 4.2, Fig 9", claim: "Using preview reduces the suspension deflection (slow-active, peaks)", kind: bump, systems: [sa_ic_cr_la], reference: sa_ic, measure: peak, relation: below, signals: [FSD, RSD]}
  - {id: B-preview-TD-settle, where: "Section 4.2, Fig 9", claim: "Using preview damps out the tyre deflection oscillations quickly (slow-active)", kind: bump, systems: [sa_ic_cr_la], reference: sa_ic, measure: settle_time_s, relation: below, signals: [FTD, RTD]}
  - {id: B-preview-HPA-peak, where: "Section 4.2, Fig 9", claim: "... but with a penalty in increasing the HPA peak for a slow-active system", kind: bump, systems: [sa_ic_cr_la], reference: sa_ic, measure: peak, relation: above, signals: [HPA]}
  - {id: B-preview-rear-peak, where: "Section 4.2, Fig 9", claim: "... and the rear wheel station peaks for a slow-active system", kind: bump, systems: [sa_ic_cr_la], reference: sa_ic, measure: peak, relation: above, signals: [RTD, RSD]}
  # ---- consistency of the chosen reading
  - {id: A1-rhoR, where: "Table 6 (ambiguity A1)", claim: "The slow-active rho_R in use is the best-scoring candidate of the search", kind: search_best}
