# The test-sized weights study: two or three values of two weights a family, four passive cars.
#   snakemake -c2 study_fronts_smoke        -> report/studies/fronts_smoke/
description: "a test-sized weights study: 4 designs a slow-active system, 6 a fully active one, 4 passive cars"
population:
  kind: weights
  systems: [sa_ic, sa_ic_cr, sa_ic_la, sa_ic_crx, fa_ic, fa_ic_cr, fa_ic_la, fa_ic_crx]
  grids:
    slow_active:
      rho1: {decades: [0, 1], n: 2}
      rho2: {decades: [-1, 0], n: 2}
    fully_active:
      rho1: {values: [0.0, 100.0, 1000.0]}
      rho2: {decades: [0, 1], n: 2}
  passive:
    spring_scale: {factors: [0.8, 1.0], n: 2}
    damper_scale: {factors: [1.0, 2.0], n: 2}
chunk_size: 20
n_freq: 400
