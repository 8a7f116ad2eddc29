# The fair comparison: trade-off fronts instead of one point design per system. Every design on a log
# grid of its LQR weights (factors on the weights file's Table 6 values; rho4 stays at Table 6's), and the
# passive car over its springs (k1, k2) and dampers (c1, c2), all on the exact-delay road at the run's
# nominal speed (look-ahead at its nominal preview time). The grids hold Table 6 (factor 1) and Table 1.
#   make fronts       (refuses a dirty tree; keeps report/snapshots/study_fronts/, which the report quotes)
description: "LQR weights on log grids (2,025 designs a slow-active system, 729 a fully active one) and 49 passive cars"
population:
  kind: weights
  systems: [sa_ic, sa_ic_cr, sa_ic_la, sa_ic_crx, fa_ic, fa_ic_cr, fa_ic_la, fa_ic_crx]
  grids:
    # two decades each side of Table 6; the ride's weights (rho1, rhoR) half a decade a step, the deflections' a
    # decade: 9 x 5 x 5 x 9 = 2,025 designs a slow-active system
    slow_active:
      rho1: {decades: [-2, 2], n: 9}
      rho2: {decades: [-2, 2], n: 5}
      rho3: {decades: [-2, 2], n: 5}
      rhoR: {decades: [-2, 2], n: 9}
    # half a decade a step: 9^3 = 729 designs a fully active system (rho1 = 0: "not applicable", Table 6)
    fully_active:
      rho2: {decades: [-2, 2], n: 9}
      rho3: {decades: [-2, 2], n: 9}
      rhoR: {decades: [-2, 2], n: 9}
  passive:
    spring_scale: {factors: [0.5, 2.0], n: 7}
    damper_scale: {factors: [0.5, 4.0], n: 7}
# 300 designs a job: 37 jobs of about 6 s each on one core (the whole study about 2 minutes on 2 cores).
chunk_size: 300
# Band RMS on 600 points (the pipeline's 4000 where a design's spectrum has not converged on 600): convergence.csv
# gives the difference on the point designs and the fronts' ends.
n_freq: 600
