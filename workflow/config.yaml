# Run settings of the pipeline. Data files hold the paper's numbers; this file
# only says which files to use and where and how densely to evaluate.
# Swap a car or weights with: snakemake -c2 --config vehicle=my_car.yaml

vehicle: data/paper/vehicle.yaml
road: data/paper/road.yaml
bump: data/paper/bump.yaml
weights: data/paper/weights.yaml
reference: data/paper/reference.yaml
claims: data/paper/claims.yaml

speed: 20.0                 # m/s, nominal speed of section 4.1
speeds: [5.0, 6.0, 7.0, 7.5, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 22.0, 24.0, 26.0, 28.0, 30.0]
preview_time: 0.2           # s, look-ahead preview of Fig 7
preview_times: [0.0, 0.025, 0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25, 0.275, 0.3, 0.325, 0.35, 0.375, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.8]
band_hz: [0.1, 30.0]        # Hz, RMS integration band (section 4.1)
n_freq: 4000                # log-spaced points over band_hz

bump_speed: 10.0            # m/s, Fig 9
bump_preview_time: 0.3      # s, Fig 9
bump_duration: 3.0          # s, simulated time

# Candidate slow-active rho_R values for the search of the ambiguity register
# (DESIGN.md known issue 1), m^-2.
rho_r_candidates: [1.0e-4, 1.3e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2, 3.0e-2, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0]

# Overrides of the readings of the paper's ambiguities (halfcar.readings.Readings);
# empty means the documented defaults.
readings: {}
