# How robust is each conclusion to the car? 1,000 cars, every Table 1 parameter
# uniform within +-10 % of the paper's car (fixed seed), the slow-active rho_R
# held at the paper car's calibrated value (rho_r: recalibrate redoes the
# calibration for each car, about five times the time).
#   snakemake -c2 study_table1_pm10   (make study; about four minutes on 2 cores)
description: "1,000 cars, every Table 1 parameter uniform within +-10 %"
population:
  kind: monte_carlo
  n: 1000
  seed: 20261214
  distribution: uniform
  spread: 0.10
  parameters: all
rho_r: fixed
# 50 cars a job: 20 jobs. Measured on 2 cores: 3 min 40 s, against 4 min 35 s with
# 25 cars a job (twice the job start-ups); make bench measures the ratio at several sizes.
chunk_size: 50
n_freq: 800
