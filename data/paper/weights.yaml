# Paper Table 6: weighting factors of the performance index (eq 73-74).
# The table's layout is garbled (ambiguity A8); read column by column:
# rho1 "—" (not applicable) / 7.50e-3, rho2 7.00e4 / 4.15e3, rho3 6.00e4 / 75.00,
# rho4 1.00e6 / 1.00e3, and a single rho_R = 1.30e-4.
fully_active:
  rho1: 0.0       # "not applicable": the body acceleration is proportional to the forces
  rho2: 7.0e+4
  rho3: 6.0e+4
  rho4: 1.0e+6
  rhoR: 1.3e-4    # N^-2
  source:
    rho1: "Table 6 (not applicable, taken as 0)"
    rho2: "Table 6"
    rho3: "Table 6"
    rho4: "Table 6"
    rhoR: "Table 6"
slow_active:
  rho1: 7.5e-3
  rho2: 4.15e+3
  rho3: 75.0
  rho4: 1.0e+3
  rhoR: 0.3       # m^-2, CALIBRATED: fitted to the Fig 6 claims (report/tables/rho_r_search.csv, ambiguity A1)
  source:
    rho1: "Table 6"
    rho2: "Table 6"
    rho3: "Table 6"
    rho4: "Table 6"
    rhoR: "CALIBRATED (ambiguity A1): Table 6 prints one rho_R (1.3e-4, in N^-2 for the force inputs); the slow-active input is a displacement demand in m, so its weight is the candidate with the best score on the calibration claims of data/paper/claims.yaml (the Fig 6 statements; report/tables/rho_r_search.csv). Those ledger rows are 'calibrated', never counted as reproduced; a test checks that this value is still the search's best"
