# Values printed in the paper, used only as references to compare against.
# Each entry names its table; tolerances are the acceptance bands of this
# replication (relative), not the paper's.
table4:
  source: "Table 4, passive system, soft mode zeta_w = 0.1"
  tolerance: 0.02
  # The paper labels the 57 rad/s mode "front" and the 78 rad/s mode "rear"; by
  # mode shape the 57 rad/s mode is the heavier (rear) wheel (DESIGN.md known issue 7).
  # Values are keyed by the paper's row label; `mode` gives the mode matched by shape.
  modes:
    - {paper_label: "Body heave", mode: body_heave, wn_rad_s: 8.093, zeta: 0.079, real: -0.641, imag: 8.068}
    - {paper_label: "Body pitch", mode: body_pitch, wn_rad_s: 10.5, zeta: 0.116, real: -1.217, imag: 10.429}
    - {paper_label: "Front wheel hop", mode: rear_wheel_hop, wn_rad_s: 57.173, zeta: 0.1, real: -5.733, imag: 56.884}
    - {paper_label: "Rear wheel hop", mode: front_wheel_hop, wn_rad_s: 78.338, zeta: 0.1, real: -7.838, imag: 77.945}
table5:
  source: "Table 5, passive system RMS at 20 m/s, soft mode zeta_w = 0.1"
  tolerance: 0.02
  rms:
    FTD: {value: 0.00125, unit: m}
    RTD: {value: 0.00143, unit: m}
    FSD: {value: 0.00402, unit: m}
    RSD: {value: 0.00351, unit: m}
    HPA: {value: 0.02362, unit: g}
# Results the paper states for the slow-active design, used to score the
# candidate values of the slow-active rho_R (DESIGN.md known issue 1).
rho_r_targets:
  source: "Section 4.1 (Fig 5, Fig 6) and conclusion 1"
  rsd_peak_7_10_pct:
    value: 49.0
    text: "The optimum improvement in the RMS value of the rear suspension deflection, up to 49%, is achieved at speeds from 7 to 10 m/s (Fig 6)"
  limit_speed_m_s:
    value: 17.0
    text: "this type of preview, in the case of slow-active suspensions, is limited to low speeds, up to 17 m/s (Fig 6)"
  cr_rsd_gain_7p5_pct:
    value: 11.0
    text: "at a speed of 7.5 m/s, an improvement, over the uncorrelated case, of about 11% in rear suspension deflection (conclusion 1)"
  cr_ride_loss_7p5_pct:
    value: 3.5
    text: "along with a degradation in ride quality of about 3.5% (conclusion 1)"
  cr_handling_change_7p5_pct:
    value: 0.0
    text: "and no effect on handling (conclusion 1)"
  ranking:
    text: "the fully active suspension system has better improvements than all other systems in terms of ride quality, while the slow-active systems have more improvements in terms of handling and packaging (Fig 5)"
