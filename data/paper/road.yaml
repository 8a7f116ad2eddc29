# Paper Table 2: asphalt road (eq 38).
alpha: 0.15      # 1/m, road constant
sigma2: 9.0e-6   # m^2, variance of road irregularities
