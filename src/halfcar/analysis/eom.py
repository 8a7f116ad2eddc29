"""The half car's equations of motion written out as forces (paper section 2): the Monte Carlo's second route.

This module shares no model assembly with the PSD chain: it does not use
:mod:`halfcar.model.linear`, :mod:`halfcar.model.models`, :mod:`halfcar.control.augment`,
:mod:`halfcar.analysis.engine` or :mod:`halfcar.analysis.psd`. It takes from a design only what
a controller hands over (its gains ``K1, K2``, its Riccati solution ``P``,
its closed loop ``A_c``, the columns of its disturbance matrix and its state
names) and writes the car, the road and the augmentation states itself:

* the forces on the body and on each wheel: suspension forces ``F_a, F_b``
  (eqs 6-7; the passive car has ``x3 = x_a``), tyre forces ``F_t1, F_t2``
  (eqs 8-9), the body's heave and pitch (eqs 2-3) and the wheels (eqs 4-5),
  with the body tips of eqs 10-11; the fully active car has the forces
  ``u1, u2`` in place of ``F_a, F_b`` (a positive force pulls body and wheel
  together, as a stretched spring does);
* the slow-active actuator: two low-pass filters (eqs 16-17, 27-28) and the
  actuator output ``x3 = x_a - u1''`` (eqs 18-24);
* the road shaping filters (eq 39), the human-perception filter of eq 58
  driven by the driver's acceleration (eq 55), the integral states of eq 32
  and, for a Padé design, the delay states of eq 63-65 (the controller's
  internal model, driven by the front white noise);
* the control law ``u = -K1 x - K2 r`` (eq 80) with the columns of ``K1``
  looked up by state name, and the preview vector of eq 83,
  ``r(t) = sum_c int_0^{T_c} e^{A_k s} H_c xi_c(t + s) ds`` with ``A_k = A_c'``
  and ``H_c = P D_c`` (``D_c`` the design's column of disturbance ``c``).

States are indexed by name; every signal is a function of a mapping from
names to arrays, so the closed-loop matrices come from evaluating the rates on
unit vectors (:func:`closed_loop`), all of them at once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping

import numpy as np

from ..model.case import OperatingPoint
from ..model.params import Vehicle
from ..model.readings import Readings
from ..model.road import pade_sections

if TYPE_CHECKING:  # only the types: a design hands over its gains, it is not imported as a model
    from ..control.synthesis import Design
    from ..model.systems import System

CHANNELS = ("xi_f", "xi_r")  # the road's front and rear white noises, m/s
OUTPUTS = ("FTD", "RTD", "FSD", "RSD", "HPA")  # m, m, m, m, m/s^2

# Eq 58 (Muller et al., 1979), typed from the paper: q' = A_q q + g_q a_d, a_p = h_q' q.
HPA_A = ((0.0, 1.0), (-1200.0, -50.0))
HPA_H = (500.0, 50.0)
# Eq 65 with a0 = 12 / tau^2 and a1 = 6 / tau (Athans and Falb): the second-order Padé delay.
PADE2_A0, PADE2_A1 = 12.0, 6.0

# The states, grouped body by body (not in the design model's order: the gains are looked up by name).
BODY = ("x", "x_dot", "theta", "theta_dot")
WHEELS = ("x1", "x1_dot", "x2", "x2_dot")
ACTUATORS = ("lpf1", "lpf1_dot", "x3", "x3_dot", "lpf2", "lpf2_dot", "x4", "x4_dot")
ROAD = ("xo1", "xo2")
HPA = ("q1", "q2")
INTEGRALS = ("p1", "p2")
PADE = "pade"


@dataclass(frozen=True, eq=False)
class EomLoop:
    """A closed loop ``x' = A x - G r + D xi``, ``y = C x - Cr r`` over named ``states``.

    Channels are :data:`CHANNELS`; ``K`` is the preview kernel ``A_k`` (design
    coordinates), ``H`` its input per channel and ``windows`` the preview
    window of each channel (s, zero where it is not previewed).
    """

    states: tuple[str, ...]
    outputs: tuple[str, ...]
    A: np.ndarray
    D: np.ndarray
    C: np.ndarray
    K: np.ndarray | None = None
    G: np.ndarray | None = None
    H: np.ndarray | None = None
    Cr: np.ndarray | None = None
    windows: np.ndarray | None = None

    @property
    def has_preview(self) -> bool:
        return self.windows is not None and bool(np.any(self.windows > 0))

    def previewed(self) -> list[int]:
        return [c for c in range(len(CHANNELS)) if self.has_preview and self.windows[c] > 0]


def state_names(plant: str, pade_states: int = 0) -> tuple[str, ...]:
    """The states of the car of ``plant`` with its augmentation (``pade_states`` delay states)."""
    names = BODY + WHEELS + (ACTUATORS if plant == "slow_active" else ()) + ROAD + HPA
    if plant != "passive":
        names += INTEGRALS
    return names + tuple(f"{PADE}{i}" for i in range(1, pade_states + 1))


def _tips(v: Vehicle, s: Mapping[str, np.ndarray]):
    """Body tip displacements and velocities over the front and rear suspension (eqs 10-11), m and m/s."""
    xa, xb = s["x"] + v.a * s["theta"], s["x"] - v.b * s["theta"]
    return xa, xb, s["x_dot"] + v.a * s["theta_dot"], s["x_dot"] - v.b * s["theta_dot"]


def suspension_forces(plant: str, v: Vehicle, s, u) -> tuple[np.ndarray, np.ndarray]:
    """``F_a, F_b`` (N): positive when the suspension is stretched, pulling body and wheel together."""
    xa, xb, xa_dot, xb_dot = _tips(v, s)
    if plant == "fully_active":
        return u[0], u[1]
    top_a, top_b = (xa, xb) if plant == "passive" else (s["x3"], s["x4"])  # the spring's upper end
    return (v.k1 * (top_a - s["x1"]) + v.c1 * (xa_dot - s["x1_dot"]),
            v.k2 * (top_b - s["x2"]) + v.c2 * (xb_dot - s["x2_dot"]))


def _low_pass(v: Vehicle, y, y_dot, x):
    """Eq 1: the output's second derivative, ``y'' = wc^2 (x - y) - 2 zeta wc y'``."""
    wc = 2.0 * np.pi * v.omega_c_hz
    return wc * wc * (x - y) - 2.0 * v.zeta_c * wc * y_dot


def driver_acceleration(v: Vehicle, heave_acc, pitch_acc, side: str):
    """Eq 55 at the driver's seat ``d`` from the CG (m/s^2); ``eq56_literal`` mixes units, as printed."""
    return {"rear": heave_acc - v.d * pitch_acc, "front": heave_acc + v.d * pitch_acc,
            "eq56_literal": pitch_acc + v.d * heave_acc}[side]


def _pade_rates(s, tau: float, order: int, xi_f) -> dict:
    """Eqs 63-65 (order 2; other orders as cascaded all-pass sections), driven by the front white noise."""
    rates = {}
    if order == 2:
        a0, a1 = PADE2_A0 / tau**2, PADE2_A1 / tau
        rates[f"{PADE}1"] = s[f"{PADE}2"] - 2.0 * a1 * xi_f
        rates[f"{PADE}2"] = -a0 * s[f"{PADE}1"] - a1 * s[f"{PADE}2"] + 6.0 * a0 * xi_f
        return rates
    k, w = 1, xi_f  # w: the section's input, the previous section's delayed noise
    for b in pade_sections(tau, order):
        if len(b) == 1:
            e = s[f"{PADE}{k}"]
            rates[f"{PADE}{k}"] = -b[0] * e + 2.0 * b[0] * w
            w, k = e - w, k + 1
        else:
            b1, b0 = b
            e1, e2 = s[f"{PADE}{k}"], s[f"{PADE}{k + 1}"]
            rates[f"{PADE}{k}"] = e2 - 2.0 * b1 * w
            rates[f"{PADE}{k + 1}"] = -b0 * e1 - b1 * e2 + 2.0 * b1 * b1 * w
            w, k = e1 + w, k + 2
    return rates


@dataclass(frozen=True)
class Car:
    """The car of ``plant`` on a road of shaping-filter pole ``road_pole`` (alpha v, rad/s) with the wheelbase delay
    ``delay`` (s) under ``readings``, ``pade_order`` delay states (or none)."""

    plant: str
    vehicle: Vehicle
    road_pole: float
    delay: float
    readings: Readings = Readings()
    pade_order: int | None = None

    @property
    def states(self) -> tuple[str, ...]:
        return state_names(self.plant, self.pade_order or 0)  # an order-n Padé model has n states

    def rates(self, s: Mapping[str, np.ndarray], u, xi) -> dict:
        """Time derivative of every state for states ``s``, inputs ``u = (u1, u2)`` (m or N) and noises ``xi``."""
        v, plant = self.vehicle, self.plant
        xa, xb, xa_dot, xb_dot = _tips(v, s)
        Fa, Fb = suspension_forces(plant, v, s, u)
        Ft1, Ft2 = v.kt1 * (s["x1"] - s["xo1"]), v.kt2 * (s["x2"] - s["xo2"])
        heave_acc = (-Fa - Fb) / v.m
        pitch_acc = (-v.a * Fa + v.b * Fb) / v.I
        out = {"x": s["x_dot"], "x_dot": heave_acc, "theta": s["theta_dot"], "theta_dot": pitch_acc,
               "x1": s["x1_dot"], "x1_dot": (Fa - Ft1) / v.m1, "x2": s["x2_dot"], "x2_dot": (Fb - Ft2) / v.m2}
        if plant == "slow_active":
            # u_i'' = tip - x_{3,4} is the second filter's output (eqs 18-19), so x3'' = x_a'' - u1'' (eqs 22-23).
            tip_acc = (heave_acc + v.a * pitch_acc, heave_acc - v.b * pitch_acc)
            for i, (tip, tip_dot, top) in enumerate(((xa, xa_dot, "x3"), (xb, xb_dot, "x4"))):
                lpf = f"lpf{i + 1}"
                stroke_acc = _low_pass(v, tip - s[top], tip_dot - s[f"{top}_dot"], s[lpf])
                out[top], out[f"{top}_dot"] = s[f"{top}_dot"], tip_acc[i] - stroke_acc
                out[lpf], out[f"{lpf}_dot"] = s[f"{lpf}_dot"], _low_pass(v, s[lpf], s[f"{lpf}_dot"], u[i])
        pole = self.road_pole
        out["xo1"], out["xo2"] = -pole * s["xo1"] + xi[0], -pole * s["xo2"] + xi[1]
        a_d = driver_acceleration(v, heave_acc, pitch_acc, self.readings.driver_side)
        out["q1"] = HPA_A[0][0] * s["q1"] + HPA_A[0][1] * s["q2"]
        out["q2"] = HPA_A[1][0] * s["q1"] + HPA_A[1][1] * s["q2"] + a_d
        if plant != "passive":
            out["p1"], out["p2"] = self.integrands(s)
        if self.pade_order is not None:
            out.update(_pade_rates(s, self.delay, self.pade_order, xi[0]))
        return out

    def integrands(self, s) -> tuple:
        """What the integral states integrate (eq 32; ``readings.integral_signal``), m."""
        xa, xb, _, _ = _tips(self.vehicle, s)
        if self.readings.integral_signal == "actuator_stroke":
            tops = ("x3", "x4") if self.plant == "slow_active" else ("x1", "x2")
            return xa - s[tops[0]], xb - s[tops[1]]
        return xa - s["x1"], xb - s["x2"]

    def outputs(self, s) -> dict:
        """The criteria (m; HPA in m/s^2): tyre deflections (wheel minus road), suspension deflections (tip minus
        wheel), and the perceived acceleration of eq 52."""
        xa, xb, _, _ = _tips(self.vehicle, s)
        return {"FTD": s["x1"] - s["xo1"], "RTD": s["x2"] - s["xo2"], "FSD": xa - s["x1"], "RSD": xb - s["x2"],
                "HPA": HPA_H[0] * s["q1"] + HPA_H[1] * s["q2"]}


def _unit_columns(names: tuple[str, ...], count: int, offset: int) -> dict:
    """Each name's probe values over ``count`` probes: probe ``offset + i`` sets name ``i`` to one."""
    eye = np.zeros((len(names), count))
    eye[np.arange(len(names)), offset + np.arange(len(names))] = 1.0
    return dict(zip(names, eye))


def car_of(system: System | None, point: OperatingPoint) -> Car:
    """The car a system's controller runs on (``None``: the passive car) at ``point``: its case's vehicle and readings."""
    vehicle, readings = point.case.vehicle, point.case.readings
    if system is None or not system.controlled:
        return Car("passive", vehicle, point.road_pole, point.delay, readings)
    return Car(system.plant, vehicle, point.road_pole, point.delay, readings, system.design_pade_order(readings.pade_order))


def closed_loop(car: Car, design: Design | None = None, windows: Mapping[str, float] | None = None,
                outputs: tuple[str, ...] = OUTPUTS) -> EomLoop:
    """The matrices of ``car`` under ``design`` (``None``: no controller), probed from :meth:`Car.rates`.

    Every probe is one column: the states (unit states, no noise, no preview), the noises and the preview
    vector's components; the rates are linear in each, so the columns are the matrices.
    """
    states = car.states
    n = len(states)
    if design is not None and set(design.model.states) != set(states):
        raise ValueError(f"{design.system.id}: the design's states {design.model.states} are not the car's {states}")
    nk = design.model.n if design is not None else 0
    probes = n + len(CHANNELS) + nk
    s = _unit_columns(states, probes, 0)
    xi = np.zeros((len(CHANNELS), probes))
    xi[np.arange(len(CHANNELS)), n + np.arange(len(CHANNELS))] = 1.0
    r = np.zeros((nk, probes))
    r[np.arange(nk), n + len(CHANNELS) + np.arange(nk)] = 1.0
    if design is None:
        u = np.zeros((2, probes))
    else:
        x_design = np.array([s[name] for name in design.model.states])  # the design's order, by name
        u = -design.K1 @ x_design - design.K2 @ r  # eq 80
    rates = car.rates(s, u, xi)
    M = np.array([rates[name] for name in states])
    out = car.outputs(s)
    Y = np.array([out[name] for name in outputs])
    A, D = M[:, :n], M[:, n:n + len(CHANNELS)]
    C = Y[:, :n]
    if design is None:
        return EomLoop(states, tuple(outputs), A, D, C)
    G, Cr = -M[:, n + len(CHANNELS):], -Y[:, n + len(CHANNELS):]
    K = design.Ac.T if design.readings.preview_kernel == "closed_loop_transpose" else design.Ac
    H = np.zeros((nk, len(CHANNELS)))
    T = np.zeros(len(CHANNELS))
    for name, window in (windows or {}).items():
        if window > 0:
            c = CHANNELS.index(name)
            H[:, c] = design.P @ design.model.D[:, design.model.disturbances.index(name)]
            T[c] = float(window)
    return EomLoop(states, tuple(outputs), A, D, C, K, G, H, Cr, T)


def system_loop(system: System | None, design: Design | None, point: OperatingPoint, preview_time: float) -> EomLoop:
    """The closed loop of a system (``None`` or the passive system: no controller) at ``point`` with look-ahead
    ``preview_time`` (s), windows from :meth:`halfcar.model.systems.System.preview_windows`."""
    car = car_of(system, point)
    if design is None:
        return closed_loop(car)
    return closed_loop(car, design, point.preview_windows(design.system, preview_time))
