"""Plant models of the half car (paper section 2).

Three plants share the rigid-body part of eqs 2-11 and differ in the
suspension force:

* ``passive`` (8 states): spring and damper, eqs 2-11 with ``x3 = x_a``;
* ``slow_active`` (16 states, eqs 12-28): an actuator of limited bandwidth
  (two second-order low-pass filters, eq 16-17, in series with a perfect
  displacement actuator) in series with the spring, the pair in parallel with
  the damper; the inputs ``u1, u2`` are displacement demands in m;
* ``fully_active`` (8 states, section 2.4): springs and dampers removed, the
  inputs ``u1, u2`` are suspension forces in N.

The plants' disturbances are the road displacements ``xo1, xo2`` (m) under the
front and rear wheel. States are named as in eq 29; positions in m, pitch in
rad, velocities in m/s and rad/s. Each plant carries named signals: tyre
deflections ``FTD, RTD`` (wheel minus road), suspension deflections ``FSD,
RSD`` (body tip minus wheel, eq 76), body accelerations ``a_heave`` (m/s^2)
and ``a_pitch`` (rad/s^2), and the driver acceleration ``a_d`` (m/s^2).
"""

from __future__ import annotations

from dataclasses import asdict

import numpy as np

from .linear import Lin, StateSpace, assemble
from .params import InputError, Vehicle

RIGID_STATES = ("theta", "theta_dot", "x", "x_dot", "x1", "x1_dot", "x2", "x2_dot")
ACTUATOR_STATES = ("x3", "x3_dot", "x4", "x4_dot", "lpf1", "lpf1_dot", "lpf2", "lpf2_dot")
INPUTS = ("u1", "u2")
ROAD_INPUTS = ("xo1", "xo2")
PLANTS = ("passive", "slow_active", "fully_active")

DRIVER_SIDES = ("rear", "front", "eq56_literal")

L = Lin.of


def _tips(v: Vehicle) -> tuple[Lin, Lin, Lin, Lin]:
    """Body displacement and velocity at the front and rear tips (eq 10-11)."""
    xa = L("x") + L("theta", v.a)
    xb = L("x") - L("theta", v.b)
    xa_dot = L("x_dot") + L("theta_dot", v.a)
    xb_dot = L("x_dot") - L("theta_dot", v.b)
    return xa, xb, xa_dot, xb_dot


def _rigid_body(v: Vehicle, Fa: Lin, Fb: Lin) -> dict[str, Lin]:
    """Eqs 2-5 and 8-9 for given suspension forces ``Fa`` (front) and ``Fb`` (rear)."""
    Ft1 = (L("x1") - L("xo1")) * v.kt1
    Ft2 = (L("x2") - L("xo2")) * v.kt2
    return {
        "theta": L("theta_dot"),
        "theta_dot": (Fa * -v.a + Fb * v.b) / v.I,
        "x": L("x_dot"),
        "x_dot": (-Fa - Fb) / v.m,
        "x1": L("x1_dot"),
        "x1_dot": (Fa - Ft1) / v.m1,
        "x2": L("x2_dot"),
        "x2_dot": (Fb - Ft2) / v.m2,
    }


def driver_acceleration(rates: dict[str, Lin], v: Vehicle, side: str = "rear") -> Lin:
    """Vertical acceleration at the driver's seat, m/s^2 (eq 55-57).

    ``side="rear"``: the seat is ``d`` behind the CG, ``a_d = x'' - d theta''``
    (pitch positive nose up, eq 10). ``"front"``: ``x'' + d theta''``.
    ``"eq56_literal"``: eq 56 as printed, ``theta'' + d x''``, which mixes
    rad/s^2 with m/s^2 (ambiguity A2; kept only to measure it).
    """
    heave, pitch = rates["x_dot"], rates["theta_dot"]
    if side == "rear":
        return heave - pitch * v.d
    if side == "front":
        return heave + pitch * v.d
    if side == "eq56_literal":
        return pitch + heave * v.d
    raise ValueError(f"driver side {side!r} is not one of {DRIVER_SIDES}")


def _signals(rates: dict[str, Lin], v: Vehicle, driver_side: str) -> dict[str, Lin]:
    xa, xb, _, _ = _tips(v)
    return {
        "FTD": L("x1") - L("xo1"),
        "RTD": L("x2") - L("xo2"),
        "FSD": xa - L("x1"),
        "RSD": xb - L("x2"),
        "a_heave": rates["x_dot"],
        "a_pitch": rates["theta_dot"],
        "a_d": driver_acceleration(rates, v, driver_side),
    }


def passive(v: Vehicle, driver_side: str = "rear") -> StateSpace:
    """Passive half car: 8 states, disturbances ``xo1, xo2`` (m)."""
    xa, xb, xa_dot, xb_dot = _tips(v)
    Fa = (xa - L("x1")) * v.k1 + (xa_dot - L("x1_dot")) * v.c1
    Fb = (xb - L("x2")) * v.k2 + (xb_dot - L("x2_dot")) * v.c2
    rates = _rigid_body(v, Fa, Fb)
    return assemble(rates, RIGID_STATES, (), ROAD_INPUTS, _signals(rates, v, driver_side))


def _low_pass(v: Vehicle, y_value: Lin, y_dot: Lin, u: Lin) -> Lin:
    """Second derivative of the output of eq 1: y'' = wc^2 (u - y) - 2 zeta wc y'."""
    wc = v.omega_c
    return (u - y_value) * wc**2 - y_dot * (2.0 * v.zeta_c * wc)


def slow_active(v: Vehicle, driver_side: str = "rear") -> StateSpace:
    """Slow-active half car of eqs 12-28: 16 states, inputs ``u1, u2`` (m).

    The actuator output ``x3`` (``x4``) carries the spring; the actuator
    displacement ``u'' = x_a - x3`` (eq 18) is the output of the second filter
    of eq 17, driven by the first filter's output ``lpf1`` (eq 16), which is
    driven by the demand ``u1``. Eq 22-26 follow by differentiating eq 18.
    """
    xa, xb, xa_dot, xb_dot = _tips(v)
    Fa = (L("x3") - L("x1")) * v.k1 + (xa_dot - L("x1_dot")) * v.c1
    Fb = (L("x4") - L("x2")) * v.k2 + (xb_dot - L("x2_dot")) * v.c2
    rates = _rigid_body(v, Fa, Fb)
    xa_ddot = rates["x_dot"] + rates["theta_dot"] * v.a
    xb_ddot = rates["x_dot"] - rates["theta_dot"] * v.b
    for tip_ddot, tip, tip_dot, out, first, demand in (
        (xa_ddot, xa, xa_dot, "x3", "lpf1", "u1"),
        (xb_ddot, xb, xb_dot, "x4", "lpf2", "u2"),
    ):
        stroke, stroke_dot = tip - L(out), tip_dot - L(f"{out}_dot")
        stroke_ddot = _low_pass(v, stroke, stroke_dot, L(first))
        rates[out] = L(f"{out}_dot")
        rates[f"{out}_dot"] = tip_ddot - stroke_ddot
        rates[first] = L(f"{first}_dot")
        rates[f"{first}_dot"] = _low_pass(v, L(first), L(f"{first}_dot"), L(demand))
    signals = _signals(rates, v, driver_side)
    # The actuator sits between the body tip and the spring top and carries the spring force:
    # it pushes its ends apart with k (x_wheel - x_top) while extending at x_tip' - x_top'.
    for i, (tip, tip_dot, top, wheel, k) in enumerate(((xa, xa_dot, "x3", "x1", v.k1), (xb, xb_dot, "x4", "x2", v.k2)), 1):
        signals[f"act_force{i}"] = (L(wheel) - L(top)) * k
        signals[f"act_stroke{i}"] = tip - L(top)
        signals[f"act_rate{i}"] = tip_dot - L(f"{top}_dot")
    signals.update({u: L(u) for u in INPUTS})
    return assemble(rates, RIGID_STATES + ACTUATOR_STATES, INPUTS, ROAD_INPUTS, signals)


def fully_active(v: Vehicle, driver_side: str = "rear") -> StateSpace:
    """Ideal fully active half car (section 2.4): 8 states, forces ``u1, u2`` (N).

    Springs and dampers are removed and ``u1, u2`` take the place of the
    suspension forces ``F_a, F_b`` of eqs 2-5: a positive force is a tension,
    pulling body and wheel together like an extended spring.
    """
    rates = _rigid_body(v, L("u1"), L("u2"))
    signals = _signals(rates, v, driver_side)
    xa, xb, xa_dot, xb_dot = _tips(v)
    for i, (tip, tip_dot, wheel) in enumerate(((xa, xa_dot, "x1"), (xb, xb_dot, "x2")), 1):
        signals[f"act_force{i}"] = L(f"u{i}", -1.0)  # the push is the negative of the tension u
        signals[f"act_stroke{i}"] = tip - L(wheel)
        signals[f"act_rate{i}"] = tip_dot - L(f"{wheel}_dot")
    signals.update({u: L(u) for u in INPUTS})
    return assemble(rates, RIGID_STATES, INPUTS, ROAD_INPUTS, signals)


def plant(kind: str, v: Vehicle, driver_side: str = "rear") -> StateSpace:
    """Build one of :data:`PLANTS` by name."""
    builders = {"passive": passive, "slow_active": slow_active, "fully_active": fully_active}
    if kind not in builders:
        raise ValueError(f"plant {kind!r} is not one of {PLANTS}")
    return builders[kind](v, driver_side)


def check_passive_stable(vehicle: Vehicle, source: str, driver_side: str = "rear") -> float:
    """The largest real part (1/s) of the passive car's eigenvalues, which must be < 0 (else its PSDs are
    unbounded); an :class:`InputError` on ``source`` otherwise."""
    worst = float(np.linalg.eigvals(passive(vehicle, driver_side).A).real.max())
    if not worst < 0:
        raise InputError(source, "<file>", {k: float(f"{v:.6g}") for k, v in asdict(vehicle).items()},
                         f"the passive car is not stable (largest real part of its eigenvalues {worst:.3g} 1/s); "
                         "springs, tyres, masses and dampers must all be > 0")
    return worst
