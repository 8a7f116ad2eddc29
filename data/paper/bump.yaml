# Paper Table 3: the single sine bump of eq 48-51.
h: 0.05          # m, bump height
Lb: 2.5          # m, bump length
# Table 3 gives Lb1 = 1-10 m; Fig 9 (v = 10 m/s, t_p = 0.3 s) needs the bump to start
# t_p * v = 3 m ahead of the front wheel (eq 50: t_b1 "is also the preview time").
Lb1: 3.0         # m, distance from the front wheel to the bump start
