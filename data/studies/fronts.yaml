# The fair comparison: trade-off fronts instead of one point design per system, every design on the exact-delay
# road at the run's nominal speed (look-ahead at its nominal preview time), and the passive car over its springs
# (k1, k2) and dampers (c1, c2). The grids hold Table 6's designs (factor 1) and Table 1's car.
#
# How the weights are swept (one rule for both families):
# - rho1, rho2 and rho3, the weights of the compared criteria (HPA, the tyres, the suspensions), on log grids of
#   factors on Table 6, the ride's half a decade a step, the deflections' a decade; the fully active rho1, "not applicable" and 0 in Table 6, on a grid
#   of its own values from 0 (the fronts must let fully active weight the ride too).
# - rhoR at Table 6's value in both families: scaling every weight by one factor gives the same controller
#   (tests/test_fronts.py checks it), so sweeping rho1-rho3 over ratios to a fixed rhoR sweeps rhoR as well.
# - rho4 at Table 6's value in both families (1e6 fully active, 1e3 slow-active: the same ratio to rho3 within
#   25 %, 16.7 and 13.3); it weights the integral of the suspension deflection, a criterion no front compares.
# The grids reach where the fronts sit near the slow-active design's road holding (the pareto_resolution table
# measures how far a finer grid would move them there).
#   make fronts       (refuses a dirty tree; keeps report/snapshots/study_fronts/, which the report quotes)
description: "LQR weights on log grids (1,701 designs a slow-active system, 1,134 a fully active one) and 49 passive cars"
population:
  kind: weights
  systems: [sa_ic, sa_ic_cr, sa_ic_la, sa_ic_crx, fa_ic, fa_ic_cr, fa_ic_la, fa_ic_crx]
  grids:
    # 21 x 9 x 9 = 1,701 designs a slow-active system
    slow_active:
      rho1: {decades: [-2, 8], n: 21}
      rho2: {decades: [-2, 6], n: 9}
      rho3: {decades: [-2, 6], n: 9}
    # 14 x 9 x 9 = 1,134 designs a fully active system
    fully_active:
      rho1: {values: [0.0, 1.0, 3.1622776601683795, 10.0, 31.622776601683793, 100.0, 316.22776601683796, 1000.0, 3162.2776601683795,
                      10000.0, 31622.776601683792, 100000.0, 316227.7660168379, 1000000.0]}
      rho2: {decades: [-2, 6], n: 9}
      rho3: {decades: [-6, 2], n: 9}
  passive:
    spring_scale: {factors: [0.5, 2.0], n: 7}
    damper_scale: {factors: [0.5, 4.0], n: 7}
  # the resolution table's searches (Nelder-Mead from the grid's deciding design): at most this many designs each
  search_evaluations: 300
# 300 designs a job: 38 jobs of about 6 s each on one core (on a quiet machine).
chunk_size: 300
# Band RMS on 600 points (the pipeline's 4000 where a design's spectrum has not converged on 600): convergence.csv
# gives the difference on the point designs and the fronts' ends.
n_freq: 600
