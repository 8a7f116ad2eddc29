# Values printed in the paper, used only as references to compare against
# (Tables 4 and 5). How close counts as reproduced is the wording rule
# printed_value of data/paper/wording_rules.yaml, not a tolerance here.
table4:
  source: "Table 4, passive system, soft mode zeta_w = 0.1"
  # The paper labels the 57 rad/s mode "front" and the 78 rad/s mode "rear"; by
  # mode shape the 57 rad/s mode is the heavier (rear) wheel (ambiguity A7).
  # Values are keyed by the paper's row label; `mode` gives the mode matched by shape.
  modes:
    - {paper_label: "Body heave", mode: body_heave, wn_rad_s: 8.093, zeta: 0.079, real: -0.641, imag: 8.068}
    - {paper_label: "Body pitch", mode: body_pitch, wn_rad_s: 10.5, zeta: 0.116, real: -1.217, imag: 10.429}
    - {paper_label: "Front wheel hop", mode: rear_wheel_hop, wn_rad_s: 57.173, zeta: 0.1, real: -5.733, imag: 56.884}
    - {paper_label: "Rear wheel hop", mode: front_wheel_hop, wn_rad_s: 78.338, zeta: 0.1, real: -7.838, imag: 77.945}
table5:
  source: "Table 5, passive system RMS at 20 m/s, soft mode zeta_w = 0.1"
  rms:
    FTD: {value: 0.00125, unit: m}
    RTD: {value: 0.00143, unit: m}
    FSD: {value: 0.00402, unit: m}
    RSD: {value: 0.00351, unit: m}
    HPA: {value: 0.02362, unit: g}
