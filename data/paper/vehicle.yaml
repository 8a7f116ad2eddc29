# Paper Table 1: values of vehicle parameters (SI units; omega_c_hz in Hz).
# The dampers c1, c2 correspond to the wheel damping ratio zeta_w = 0.1 ("soft mode", section 4).
a: 1.0978        # m, front axle to sprung-mass CG
b: 1.4676        # m, rear axle to sprung-mass CG
k1: 19960.0      # N/m, front suspension spring
k2: 22590.0      # N/m, rear suspension spring
kt1: 155900.0    # N/m, front tyre
kt2: 155900.0    # N/m, rear tyre
m: 505.1         # kg, sprung mass (printed "505.I")
I: 651.0         # kg m^2, pitch inertia (printed "65 I")
m1: 28.58        # kg, front unsprung mass
m2: 54.43        # kg, rear unsprung mass
d: 0.32          # m, driver seat to sprung-mass CG (side: readings.driver_side)
c1: 438.0        # N s/m, front damper
c2: 582.0        # N s/m, rear damper
omega_c_hz: 3.0  # Hz, actuator low-pass cut-off (eq 16-17)
zeta_c: 0.7071067811865476  # 1/sqrt(2), actuator low-pass damping ratio
