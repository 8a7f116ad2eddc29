# The test-sized study: 20 cars, every Table 1 parameter uniform within +-10 % of
# the paper's car (fixed seed), the slow-active rho_R held at the paper car's value.
#   snakemake -c2 study_smoke        -> report/studies/smoke/
description: "20 cars, every Table 1 parameter uniform within +-10 %"
population:
  kind: monte_carlo
  n: 20
  seed: 2026
  distribution: uniform
  spread: 0.10
  parameters: all
rho_r: fixed
chunk_size: 10
n_freq: 800
