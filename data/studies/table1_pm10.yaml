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
# 25 cars a job: 40 jobs, so both cores stay busy to the end and job start-ups cost
# under 10 % (make bench measures the ratio at several chunk sizes).
chunk_size: 25
n_freq: 800
