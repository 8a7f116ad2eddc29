# The test-sized reading search: two register entries, alone and as a pair.
#   snakemake -c2 study_readings_smoke        -> report/studies/readings_smoke/
description: "two entries of the register (A3, A4), alone and as a pair"
population:
  kind: readings
  pairs: true
  entries: [A3, A4]
rho_r: fixed
chunk_size: 2
n_freq: 800
