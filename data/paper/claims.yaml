# The claims ledger: the paper's checkable statements, as data. Nothing here
# is a result: halfcar.evidence.claims computes our value for each from the
# pipeline's tables and judges it by the wording rule the claim names
# (data/paper/wording_rules.yaml). No claim carries a tolerance of its own.
#
# Each claim: id, where (section/figure), claim (the paper's words, shortened
# where marked ...), kind (which quantity: see halfcar/evidence/claims.py),
# rule (a key of wording_rules.yaml), and the kind's parameters. Claims whose
# kind depends on the evaluation road give one row per mode (@paper, @pade, @exact).
#
# Systems are named by id (src/halfcar/model/systems.yaml), explicitly: a new row of
# the systems table never joins a claim of the paper. Two lists of systems are
# matched by position unless "pairs: all". The speeds, bands and preview times a
# claim reads are written in the claim; the evidence code has none of its own.
# A peak_count claim's band is the window revision 2 of the rules counted peaks in
# (kept to state the previous verdicts); revision 3 counts over the analysis band,
# only inside peaks_in where the sentence places the peaks, and with dominant: true
# where it says the spectra are dominated by the peak.

# Calibrations: choices the paper leaves open that were made knowing some of its
# values. The claims a choice was fitted to ("fit") are "calibrated": shown, never
# counted as reproduced. "held_out" claims are predicted by the fit; the held-out
# check of the register swaps the two subsets (rho_R only: it is searched).
calibrations:
  - entry: A1
    parameter: slow_active.rhoR
    how: "searched over the config's rho_r_candidates (report/tables/rho_r_search.csv); the best score on the fit claims is used"
    fit: [F6-peak-49, F6-peak-speed, F6-limit-17]
    held_out: [C1-rsd-11, C1-ride-3.5, C1-handling-0]
  - entry: A2
    parameter: readings.driver_side
    how: "chosen by hand between a seat in front of and behind the CG, knowing that behind brings the passive HPA nearest Table 5 (report/tables/hpa_readings.csv); the text alone (eq 56, with its rows read as heave + d pitch) points to the seat in front"
    fit: [T5-HPA]

claims:
  # ---- Table 4: passive modes (matched by mode shape, ambiguity A7)
  - {id: T4-heave-wn, where: Table 4, claim: "Body heave natural frequency 8.093 rad/s", kind: table_value, rule: printed_value, table: table4, select: {mode: body_heave}, column: wn_rad_s, paper_value: 8.093, unit: rad/s}
  - {id: T4-heave-zeta, where: Table 4, claim: "Body heave damping ratio 0.079", kind: table_value, rule: printed_value, table: table4, select: {mode: body_heave}, column: zeta, paper_value: 0.079, unit: "-"}
  - {id: T4-pitch-wn, where: Table 4, claim: "Body pitch natural frequency 10.5 rad/s", kind: table_value, rule: printed_value, table: table4, select: {mode: body_pitch}, column: wn_rad_s, paper_value: 10.5, unit: rad/s}
  - {id: T4-pitch-zeta, where: Table 4, claim: "Body pitch damping ratio 0.116", kind: table_value, rule: printed_value, table: table4, select: {mode: body_pitch}, column: zeta, paper_value: 0.116, unit: "-"}
  - {id: T4-hop57-wn, where: Table 4, claim: "Wheel hop printed 'front', 57.173 rad/s (by shape the rear wheel)", kind: table_value, rule: printed_value, table: table4, select: {mode: rear_wheel_hop}, column: wn_rad_s, paper_value: 57.173, unit: rad/s}
  - {id: T4-hop57-zeta, where: Table 4, claim: "Wheel hop printed 'front', damping ratio 0.1", kind: table_value, rule: printed_value, table: table4, select: {mode: rear_wheel_hop}, column: zeta, paper_value: 0.1, unit: "-"}
  - {id: T4-hop78-wn, where: Table 4, claim: "Wheel hop printed 'rear', 78.338 rad/s (by shape the front wheel)", kind: table_value, rule: printed_value, table: table4, select: {mode: front_wheel_hop}, column: wn_rad_s, paper_value: 78.338, unit: rad/s}
  - {id: T4-hop78-zeta, where: Table 4, claim: "Wheel hop printed 'rear', damping ratio 0.1", kind: table_value, rule: printed_value, table: table4, select: {mode: front_wheel_hop}, column: zeta, paper_value: 0.1, unit: "-"}
  # ---- Table 5: passive RMS at 20 m/s (exact-delay road)
  - {id: T5-FTD, where: Table 5, claim: "Passive front tyre deflection RMS 0.00125 m", kind: table_value, rule: printed_value, table: table5, select: {criterion: FTD}, column: rms, paper_value: 0.00125, unit: m}
  - {id: T5-RTD, where: Table 5, claim: "Passive rear tyre deflection RMS 0.00143 m", kind: table_value, rule: printed_value, table: table5, select: {criterion: RTD}, column: rms, paper_value: 0.00143, unit: m}
  - {id: T5-FSD, where: Table 5, claim: "Passive front suspension deflection RMS 0.00402 m", kind: table_value, rule: printed_value, table: table5, select: {criterion: FSD}, column: rms, paper_value: 0.00402, unit: m}
  - {id: T5-RSD, where: Table 5, claim: "Passive rear suspension deflection RMS 0.00351 m", kind: table_value, rule: printed_value, table: table5, select: {criterion: RSD}, column: rms, paper_value: 0.00351, unit: m}
  - {id: T5-HPA, where: Table 5, claim: "Passive human perceived acceleration RMS 0.02362 g", kind: table_value, rule: printed_value, table: table5, select: {criterion: HPA}, column: rms, paper_value: 0.02362, unit: g}

  # ---- Section 4.1, Fig 4 (20 m/s)
  - {id: F4a-SA-attenuates, where: "Section 4.1, Fig 4(a)", claim: "The slow-active system shows attenuation of the amplitude spectra [of the front tyre deflection] in the frequency range of 0.6 to 2 Hz", kind: psd_band, rule: frequency_range, systems: [sa_ic], reference: passive, criterion: FTD, band_hz: [0.6, 2.0], relation: below}
  - {id: F4a-SA-follows, where: "Section 4.1, Fig 4(a)", claim: "The amplitude spectrum of the slow-active system would follow its passive system counterpart above 6 Hz", kind: psd_band, rule: frequency_range, systems: [sa_ic], reference: passive, criterion: FTD, band_hz: [6.0, 30.0], relation: comparable}
  - {id: F4a-FA-amplifies, where: "Section 4.1, Fig 4(a)", claim: "The fully active suspension amplifies the response [front tyre deflection] above 3 Hz", kind: psd_band, rule: frequency_range, systems: [fa_ic], reference: passive, criterion: FTD, band_hz: [3.0, 30.0], relation: above}
  - {id: F4b-low-travel, where: "Section 4.1, Fig 4(b)", claim: "Increased suspension travel at low frequencies is noticed [for the active systems]", kind: psd_band, rule: frequency_range, systems: [sa_ic, fa_ic], reference: passive, criterion: FSD, band: low_frequencies, relation: above}
  - {id: F4b-body-resonance, where: "Section 4.1, Fig 4(b)", claim: "... accompanied by decreased amplification around body resonance frequencies for the actively controlled vehicle", kind: psd_band, rule: frequency_range, systems: [sa_ic, fa_ic], reference: passive, criterion: FSD, band: body_resonance, relation: below}
  - {id: F4b-SA-as-FA, where: "Section 4.1, Fig 4(b)", claim: "The slow-active system is as effective in damping body resonances as the fully active system", kind: psd_band, rule: frequency_range, systems: [sa_ic], reference: fa_ic, criterion: FSD, band: body_resonance, relation: comparable}
  - {id: F4c-two-peaks, where: "Section 4.1, Fig 4(c)", claim: "The passive system shows two sharp peaks [in the HPA spectrum] corresponding to the car body's natural frequencies", kind: peak_count, rule: peak_count, systems: [passive], criterion: HPA, band: below_wheel_hop, peaks_in: body_resonance, count: 2}
  - {id: F4c-suppressed, where: "Section 4.1, Fig 4(c)", claim: "These peaks are suppressed significantly ... for the cases of using controlled suspensions", kind: band_rms, rule: significant, systems: [sa_ic, fa_ic], reference: passive, criterion: HPA, band: body_resonance}
  - {id: F4c-one-peak, where: "Section 4.1, Fig 4(c)", claim: "... and the response spectra are dominated by a wide band peak for the cases of using controlled suspensions", kind: peak_count, rule: peak_count, systems: [sa_ic, fa_ic], criterion: HPA, band: below_wheel_hop, dominant: true, count: 1}
  - {id: F4c-wheel-hop, where: "Section 4.1, Fig 4(c)", claim: "This is accomplished with negligible compromise of isolation at the wheel-hop frequency, compared with passive suspensions", kind: band_rms, rule: negligible, systems: [sa_ic, fa_ic], reference: passive, criterion: HPA, band: wheel_hop, one_sided: worse}
  - {id: F4-marginal, where: "Section 4.1, after Fig 4", claim: "The fully active systems have only marginally greater performance potential than the slow-active one", kind: rms_pairs, rule: marginally_greater, better: [fa_ic], than: [sa_ic], criteria: [FTD, RTD, FSD, RSD, HPA]}

  # ---- Section 4.1, Fig 5 (20 m/s; look-ahead at the nominal preview time)
  - {id: F5-ride, where: "Section 4.1, Fig 5", claim: "The fully active suspension system has better improvements than all other systems in terms of ride quality", kind: rms_pairs, rule: better_than_all, better: [fa_ic, fa_ic_cr, fa_ic_cr_la], than: [sa_ic, sa_ic_cr, sa_ic_cr_la], pairs: all, criteria: [HPA]}
  - {id: F5-handling, where: "Section 4.1, Fig 5", claim: "... while the slow-active systems have more improvements in terms of handling [tyre deflections]", kind: rms_pairs, rule: better_than, better: [sa_ic, sa_ic_cr, sa_ic_cr_la], than: [fa_ic, fa_ic_cr, fa_ic_cr_la], criteria: [FTD, RTD]}
  - {id: F5-packaging, where: "Section 4.1, Fig 5", claim: "... and packaging [suspension deflections]", kind: rms_pairs, rule: better_than, better: [sa_ic, sa_ic_cr, sa_ic_cr_la], than: [fa_ic, fa_ic_cr, fa_ic_cr_la], criteria: [FSD, RSD]}
  - {id: F5-rear-station, where: "Section 4.1, Fig 5", claim: "The wheelbase preview control gives significant improvement for RMS values of performance for the rear wheel station", kind: rms_pairs, rule: significant, better: [sa_ic_cr, fa_ic_cr], than: [sa_ic, fa_ic], criteria: [RTD, RSD]}

  # ---- Section 4.1, Fig 6 and conclusion 1 (slow-active wheelbase preview against speed)
  - {id: F6-limit-17, where: "Section 4.1, Fig 6", claim: "The individual performance improvement of this type of preview, in the case of slow-active suspensions, is limited to low speeds, up to 17 m/s", kind: speed_metric, rule: limited_to, metric: limit_speed, criterion: RSD, preview: sa_ic_cr, baseline: sa_ic, reference: passive, paper_value: 17.0, unit: m/s}
  - {id: F6-mainly-RSD, where: "Section 4.1, Fig 6", claim: "This performance improvement is mainly in the rear suspension deflection (at 7.5 m/s here, the speed of conclusion 1)", kind: speed_metric, rule: mainly, metric: lead_at_speed, criterion: RSD, at_speed: 7.5, preview: sa_ic_cr, baseline: sa_ic, reference: passive, unit: "%"}
  - {id: F6-peak-49, where: "Section 4.1, Fig 6", claim: "The optimum improvement in the RMS value of the rear suspension deflection, up to 49 %, is achieved at speeds from 7 to 10 m/s", kind: speed_metric, rule: up_to, metric: peak_improvement, criterion: RSD, over_speeds: [7.0, 10.0], preview: sa_ic_cr, baseline: sa_ic, reference: passive, paper_value: 49.0, unit: "%"}
  - {id: F6-peak-speed, where: "Section 4.1, Fig 6", claim: "... achieved at speeds from 7 to 10 m/s", kind: speed_metric, rule: in_range, metric: peak_speed, criterion: RSD, preview: sa_ic_cr, baseline: sa_ic, reference: passive, range: [7.0, 10.0], unit: m/s}
  - {id: C1-rsd-11, where: "Conclusion 1", claim: "For a slow-active system, at a speed of 7.5 m/s, an improvement, over the uncorrelated case, of about 11 % in rear suspension deflection is achieved", kind: speed_metric, rule: about, metric: gain_at_speed, criterion: RSD, at_speed: 7.5, preview: sa_ic_cr, baseline: sa_ic, reference: passive, paper_value: 11.0, unit: "%"}
  - {id: C1-ride-3.5, where: "Conclusion 1", claim: "... along with a degradation in ride quality of about 3.5 %", kind: speed_metric, rule: about, metric: loss_at_speed, criterion: HPA, at_speed: 7.5, preview: sa_ic_cr, baseline: sa_ic, reference: passive, paper_value: 3.5, unit: "%"}
  - {id: C1-handling-0, where: "Conclusion 1", claim: "... and no effect on handling", kind: speed_metric, rule: negligible, metric: change_at_speed, criteria: [FTD, RTD], at_speed: 7.5, preview: sa_ic_cr, baseline: sa_ic, reference: passive, unit: "%"}
  - {id: C1-comparable, where: "Conclusion 1", claim: "A slow-active suspension system appears to have good performance comparable to that of a fully active system", kind: rms_pairs, rule: comparable, better: [sa_ic], than: [fa_ic], criteria: [FTD, RTD, FSD, RSD, HPA]}
  - {id: C1-damps, where: "Conclusion 1", claim: "It [the slow-active system] damps, very effectively, the body resonances", kind: band_rms, rule: significant, systems: [sa_ic], reference: passive, criterion: HPA, band: body_resonance}

  # ---- Section 4.1, Fig 7 (slow-active, 20 m/s, t_p = 0.2 s)
  - {id: F7-LA-all, where: "Section 4.1, Fig 7", claim: "The look-ahead preview provides improvements in all vehicle performance criteria", kind: rms_pairs, rule: better_than, better: [sa_ic_la], than: [sa_ic], criteria: [FTD, RTD, FSD, RSD, HPA]}
  - {id: F7a-LA-RTD, where: "Section 4.1, Fig 7(a)", claim: "Look-ahead preview control provides improvements in rear tire deflection, with respect to the non-preview case, in the frequency range of 0.7 to 3.1 Hz", kind: psd_band, rule: frequency_range, systems: [sa_ic_la], reference: sa_ic, criterion: RTD, band_hz: [0.7, 3.1], relation: below}
  - {id: F7b-LA-RSD, where: "Section 4.1, Fig 7(b)", claim: "In the case of rear suspension deflections, the look-ahead preview case gives remarkable improvements in the frequency range of 0.1 to 2 Hz", kind: psd_band, rule: frequency_range, systems: [sa_ic_la], reference: sa_ic, criterion: RSD, band_hz: [0.1, 2.0], relation: below, strength: significant}
  - {id: F7c-LA-HPA, where: "Section 4.1, Fig 7(c)", claim: "Regarding acceleration, the look-ahead preview case provides significant improvements in the frequency range of 0.9 to 4 Hz", kind: psd_band, rule: frequency_range, systems: [sa_ic_la], reference: sa_ic, criterion: HPA, band_hz: [0.9, 4.0], relation: below, strength: significant}
  - {id: F7-combined-best, where: "Section 4.1, Fig 7", claim: "The combination of both wheelbase and look-ahead preview gives the best performance over all other systems ... additional improvements in rear wheel station performance criteria and HPA", kind: rms_pairs, rule: better_than_all, better: [sa_ic_cr_la], than: [sa_ic, sa_ic_cr, sa_ic_la], pairs: all, criteria: [RTD, RSD, HPA]}
  - {id: F7-front-no-gain, where: "Section 4.1, Fig 7", claim: "Nevertheless, the application of this combined preview control scheme gives no further improvement in the front wheel station relative to individual wheelbase and look-ahead preview cases", kind: rms_best_other, rule: negligible, system: sa_ic_cr_la, others: [sa_ic_cr, sa_ic_la], criteria: [FTD, FSD], one_sided: better}

  # ---- Section 4.1, Fig 8 and conclusion 2 (SA+IC+Cr+LA against preview time, 20 m/s)
  - {id: F8-all-significant, where: "Section 4.1, Fig 8", claim: "The presence of combined preview actions in the vehicle slow-active suspension significantly reduces the RMS of all vehicle characteristics, compared to a slow-active system without these preview actions (at $t_p$ = 0.4 s here)", kind: preview_gain, system: sa_ic_cr_la, baseline: sa_ic, rule: significant, criteria: [FTD, RTD, FSD, RSD, HPA], preview_s: 0.4}
  - {id: F8-optimum, where: "Section 4.1, Fig 8", claim: "There is an optimum preview time beyond which there is no further improvement (from 0.4 s to the end of the sweep here)", kind: preview_saturation, system: sa_ic_cr_la, rule: negligible, criteria: [FTD, RTD, FSD, RSD, HPA], from_s: 0.4, one_sided: better}
  - {id: F8a-RTD-7, where: "Section 4.1, Fig 8(a)", claim: "A reduction of more than 7 % in the RMS of rear tire deflection, with respect to the non-preview case, is achieved with a preview time of 0.3 s", kind: preview_gain, system: sa_ic_cr_la, baseline: sa_ic, rule: more_than, criteria: [RTD], preview_s: 0.3, paper_value: 7.0}
  - {id: F8b-SD-10, where: "Section 4.1, Fig 8(b)", claim: "A reduction of more than 10 % in the RMS of suspension deflections is achieved with a preview time of 0.3 s", kind: preview_gain, system: sa_ic_cr_la, baseline: sa_ic, rule: more_than, criteria: [FSD, RSD], preview_s: 0.3, paper_value: 10.0}
  - {id: F8c-HPA-7, where: "Section 4.1, Fig 8(c)", claim: "A reduction of more than 7 % in HPA is achieved with a preview time of 0.4 s", kind: preview_gain, system: sa_ic_cr_la, baseline: sa_ic, rule: more_than, criteria: [HPA], preview_s: 0.4, paper_value: 7.0}
  - {id: C2-ride-7, where: "Conclusion 2", claim: "In the case of a slow-active system, an improvement of about 7 % in ride comfort is obtained by using the combined preview control strategy over that without preview at a speed of 20 m/s and preview time of 0.4 s", kind: preview_gain, system: sa_ic_cr_la, baseline: sa_ic, rule: about, criteria: [HPA], preview_s: 0.4, paper_value: 7.0}
  - {id: C2-significant, where: "Conclusion 2", claim: "The use of combined preview actions, wheelbase and look-ahead, improves the performance of the actively controlled suspensions significantly", kind: rms_pairs, rule: significant, better: [sa_ic_cr_la, fa_ic_cr_la], than: [sa_ic, fa_ic], criteria: [FTD, RTD, FSD, RSD, HPA]}
  - {id: C2-correlation, where: "Conclusion 2", claim: "It is strongly recommended to consider the use of correlation between front and rear wheel inputs in the design of the LQR of an active suspension system with look-ahead preview to get the optimum performance", kind: rms_pairs, rule: better_than, better: [sa_ic_cr_la, fa_ic_cr_la], than: [sa_ic_la, fa_ic_la], criteria: [FTD, RTD, FSD, RSD, HPA]}

  # ---- Section 4.2, Fig 9 (sine bump, 10 m/s, t_p = 0.3 s; time domain, exact delay)
  - {id: B-active-smaller, where: "Section 4.2, Fig 9", claim: "The active suspension systems, fully active and slow-active, exhibit smaller ... responses than passive suspension (peaks)", kind: bump, rule: better_than, better: [sa_ic_cr_la, fa_ic_cr_la], than: [passive, passive], measure: peak}
  - {id: B-active-damped, where: "Section 4.2, Fig 9", claim: "... and better damped responses than passive suspension (settling to 5 % of the peak)", kind: bump, rule: better_than, better: [sa_ic_cr_la, fa_ic_cr_la], than: [passive, passive], measure: settle_time_s}
  - {id: B-FA-peaks, where: "Section 4.2, Fig 9", claim: "The fully active suspension has the best results in terms of reduction of peak amplitudes", kind: bump, rule: better_than_all, better: [fa_ic_cr_la], than: [sa_ic_cr_la, passive], pairs: all, measure: peak}
  - {id: B-FA-settle, where: "Section 4.2, Fig 9", claim: "... and in quickly damping out oscillations", kind: bump, rule: better_than_all, better: [fa_ic_cr_la], than: [sa_ic_cr_la, passive], pairs: all, measure: settle_time_s}
  - {id: B-preview-SD, where: "Section 4.2, Fig 9", claim: "Using preview actions results in reduction of the suspension deflection", kind: bump, rule: better_than, better: [sa_ic_cr_la, fa_ic_cr_la], than: [sa_ic, fa_ic], measure: peak, signals: [FSD, RSD]}
  - {id: B-preview-TD-settle, where: "Section 4.2, Fig 9", claim: "... damping out quickly the tire deflection oscillations", kind: bump, rule: better_than, better: [sa_ic_cr_la, fa_ic_cr_la], than: [sa_ic, fa_ic], measure: settle_time_s, signals: [FTD, RTD]}
  - {id: B-preview-HPA-peak, where: "Section 4.2, Fig 9", claim: "... but with a penalty in increasing the peaks of the human perception acceleration ... for a slow-active system", kind: bump, rule: better_than, better: [sa_ic], than: [sa_ic_cr_la], measure: peak, signals: [HPA]}
  - {id: B-preview-rear-peak, where: "Section 4.2, Fig 9", claim: "... and [the peaks of the] rear wheel station characteristics for a slow-active system", kind: bump, rule: better_than, better: [sa_ic], than: [sa_ic_cr_la], measure: peak, signals: [RTD, RSD]}
