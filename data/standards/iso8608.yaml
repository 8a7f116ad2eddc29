# Road classes of ISO 8608:2016 "Mechanical vibration - Road surface profiles - Reporting of
# measured data" (same classes as ISO 8608:1995): the degree of roughness Gd(n0), the one-sided
# displacement PSD of the road profile at the reference spatial frequency n0 = 0.1 cycles/m, with
# Gd(n) = Gd(n0) (n / n0)^-w and waviness w = 2. Each class spans a factor 4 (two octaves of
# amplitude): its limits and the geometric mean of the limits (the value a road file's
# `iso8608_class: C` stands for), in m^3 (the standard tabulates 10^-6 m^3). Class A has no lower
# limit and class H no upper limit in the standard (null here).
source: "ISO 8608:2016, road classification by the degree of roughness Gd(n0) at n0 = 0.1 cycles/m, w = 2 (lower limit, geometric mean, upper limit, 10^-6 m^3)"
n0: 0.1         # cycles/m, reference spatial frequency
waviness: 2.0   # w, exponent of the straight line Gd(n) = Gd(n0) (n / n0)^-w
classes:
  A: {lower: null,         geometric_mean: 16.0e-6,     upper: 32.0e-6}      # very good
  B: {lower: 32.0e-6,      geometric_mean: 64.0e-6,     upper: 128.0e-6}     # good
  C: {lower: 128.0e-6,     geometric_mean: 256.0e-6,    upper: 512.0e-6}     # average
  D: {lower: 512.0e-6,     geometric_mean: 1024.0e-6,   upper: 2048.0e-6}    # poor
  E: {lower: 2048.0e-6,    geometric_mean: 4096.0e-6,   upper: 8192.0e-6}    # very poor
  F: {lower: 8192.0e-6,    geometric_mean: 16384.0e-6,  upper: 32768.0e-6}
  G: {lower: 32768.0e-6,   geometric_mean: 65536.0e-6,  upper: 131072.0e-6}
  H: {lower: 131072.0e-6,  geometric_mean: 262144.0e-6, upper: null}
