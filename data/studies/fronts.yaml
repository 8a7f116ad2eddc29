# The fair comparison: trade-off fronts instead of one point design per system, every design on the exact-delay
# road at the run's nominal speed (look-ahead at its nominal preview time), and the passive car over its springs
# (k1, k2) and dampers (c1, c2). The grids hold Table 6's designs and Table 1's car.
#
# How the weights are swept (one rule for both families):
# - rho1, rho2 and rho3, the weights of the compared criteria (HPA, the tyres, the suspensions), on log grids of
#   factors on Table 6, a decade a step, wide enough to reach the fronts where the fair comparison reads them;
#   the fully active rho1, "not applicable" and 0 in Table 6, on a grid of its own values from 0.
# - rho4, the integral of the suspension deflection, on one grid for both families: Table 6's two values, 1e3
#   (slow-active) and 1e6 (fully active). Held at each family's own value it handicaps the fully active car (a
#   search at the slow-active design's road holding: 0.0127 g with 1e6 against 0.0098 g with 1e3).
# - rhoR at Table 6's value in both families: scaling every weight by one factor gives the same controller
#   (tests/test_fronts.py checks it), so sweeping the others over ratios to a fixed rhoR sweeps rhoR as well.
# The resolution table (resolution.csv) measures how far half-step neighbours and a search move the fronts where
# the fair comparison reads them.
#   make fronts       (refuses a dirty tree; keeps report/snapshots/study_fronts/, which the report quotes)
description: "LQR weights on log grids (2,178 designs a slow-active system, 2,268 a fully active one) and 49 passive cars"
population:
  kind: weights
  systems: [sa_ic, sa_ic_cr, sa_ic_la, sa_ic_crx, fa_ic, fa_ic_cr, fa_ic_la, fa_ic_crx]
  grids:
    # 11 x 11 x 9 x 2 = 2,178 designs a slow-active system
    slow_active:
      rho1: {decades: [-2, 8], n: 11}
      rho2: {decades: [-2, 8], n: 11}
      rho3: {decades: [-2, 6], n: 9}
      rho4: {values: [1.0e+3, 1.0e+6]}
    # 14 x 9 x 9 x 2 = 2,268 designs a fully active system
    fully_active:
      rho1: {values: [0.0, 1.0, 10.0, 100.0, 1.0e+3, 1.0e+4, 1.0e+5, 1.0e+6, 1.0e+7, 1.0e+8, 1.0e+9, 1.0e+10, 1.0e+11, 1.0e+12]}
      rho2: {decades: [-2, 6], n: 9}
      rho3: {decades: [-6, 2], n: 9}
      rho4: {values: [1.0e+3, 1.0e+6]}
  passive:
    spring_scale: {factors: [0.5, 2.0], n: 7}
    damper_scale: {factors: [0.5, 4.0], n: 7}
  # the resolution table's searches (Nelder-Mead from the grid's deciding design): at most this many designs each
  search_evaluations: 300
# 400 designs a job: 45 jobs of about 8 s each on one core (on a quiet machine).
chunk_size: 400
# Band RMS on 600 points (the pipeline's 4000, or 8 times that, where a design's spectrum has not converged on
# 600): convergence.csv gives the difference on the point designs and the fronts' ends.
n_freq: 600
