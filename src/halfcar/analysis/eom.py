"""The Monte Carlo's second route: the half car's equations of motion typed from the parameters, on a road with a
true delay, integrated by RK4.

It shares nothing with the frequency-domain chain but the control law. It imports no module of :mod:`halfcar`
(only the standard library, numpy and scipy's FFT and BLAS), so no plant, road model, augmentation or
closed-loop assembly of the chain can reach it; what it knows comes in as plain values:

* the car: the floats of Table 1 (:class:`Car`); the road: ``alpha`` (1/m), ``sigma2`` (m^2) and the speed
  (m/s); the readings it needs as plain strings (the seat's side, what the integral states integrate);
* the control law ``u = -K1 x - K2 r`` (eq 78, :class:`Law`): ``K1`` with the name of the state each column
  multiplies, and the preview feed-forward ``K2 r`` as gains: per previewed white noise, the kernel
  ``K2 e^{A_k s} P D_c`` sampled over its window (:class:`Preview`). The kernel is the control law's
  feed-forward gain, computed from the design by the caller; it is not a model of the plant or of the road.

What it writes itself:

* the forces on the body and on each wheel (eqs 2-11): suspension forces ``F_a, F_b`` (springs and dampers
  of eqs 6-7; the passive car has its springs on the body tips, ``x3 = x_a``), tyre forces ``F_t1, F_t2``
  (eqs 8-9); the fully active car has the forces ``u1, u2`` in place of ``F_a, F_b``;
* the slow-active actuator (eqs 16-28): the demand through two second-order low-pass filters (eq 1), the
  second one's output the actuator displacement ``x_a - x3`` (eq 18);
* the human-perception filter of eq 58 driven by the driver's acceleration (eq 55), the integral states of
  eq 32 and, for a design with a Padé wheelbase model, the controller's own Padé states (eqs 63-65 at order 2,
  driven by the front white noise: part of the controller's internal model, never of the road);
* the road (:func:`front_road`): the shaping filter of eq 39 driven by white noise of intensity
  ``W = 2 alpha v sigma^2`` (eq 40), held constant over each step (samples of variance ``W / h``), solved
  exactly over a step and started in its stationary state; the rear wheel reads the front profile from a
  buffer ``tau = L / v`` later. The step is ``h = tau / N`` for a whole ``N``, so the buffer's delay is exact;
  there are no delay states in the road;
* the integrator: RK4 with the inputs at the start, middle and end of each step. The loop is linear and
  time-invariant, so one RK4 step is a matrix step (:func:`rk4_matrices`, which applies the plain
  stage-by-stage :func:`rk4_step` to unit vectors); the same step integrates the outputs over the step. The
  recursion runs eight steps a block (:class:`Lifted`, the same numbers with an eighth of the Python loop);
  tests compare it with plain stage-by-stage RK4 on the equations themselves;
* the estimator (:func:`band_mean_squares`): the outputs' step averages, each record's periodogram (no taper)
  summed over the band, edge bins by their overlap, divided by the two known responses ``sinc^2(f h)`` of the
  held noise and of the step average. (Point samples of a response to held noise alias coherently: at 7 ms
  they read the tyre deflections 0.6-1.4 % high.)

The step: ``h`` at most ``eom_dt`` of the settings. The convergence check, written down and tested
(``tests/test_beyond.py``): without sampling noise (the impulse response through the estimator), halving the
step from ``tau / 26`` (4.93 ms at 20 m/s) moves no band RMS by more than 0.05 % (FTD of the fully active
designs; 0.2 % from 7 ms), and the route then meets the frequency-domain RMS on the exact road to that.

States are indexed by name; the closed-loop matrices come from evaluating the rates on unit vectors
(:func:`linear_system`), all at once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Callable, Mapping, Sequence

import numpy as np
import scipy.fft as sfft
from scipy.linalg.blas import dgemm

PLANTS = ("passive", "slow_active", "fully_active")
DRIVER_SIDES = ("rear", "front", "eq56_literal")
INTEGRAL_SIGNALS = ("suspension_deflection", "actuator_stroke")
CHANNELS = ("xi_f", "xi_r")  # the front and rear white noises, m/s (the rear one the front one tau later)
OUTPUTS = ("FTD", "RTD", "FSD", "RSD", "HPA")  # m, m, m, m, m/s^2
# The loop's inputs: the road under each wheel (m), the front white noise (m/s) and the preview feed-forward K2 r.
INPUTS = ("xo1", "xo2", "xi_f", "v1", "v2")
ROAD = ("xo1", "xo2")

# Eq 58 (Muller et al., 1979), typed from the paper: q' = A_q q + g_q a_d, a_p = h_q' q.
HPA_A = ((0.0, 1.0), (-1200.0, -50.0))
HPA_H = (500.0, 50.0)

# The states, body by body, named as the design names them (eq 29: u_i' is lpf_i, the first filter's output).
BODY = ("x", "x_dot", "theta", "theta_dot")
WHEELS = ("x1", "x1_dot", "x2", "x2_dot")
ACTUATORS = ("x3", "x3_dot", "lpf1", "lpf1_dot", "x4", "x4_dot", "lpf2", "lpf2_dot")
HPA = ("q1", "q2")
INTEGRALS = ("p1", "p2")
PADE = "pade"


@dataclass(frozen=True)
class Car:
    """The half car of Table 1, plain floats in SI units.

    a, b: CG to front and rear axle (m); k1, k2: suspension springs (N/m); kt1, kt2: tyres (N/m);
    m (kg), I (kg m^2): sprung mass and pitch inertia; m1, m2: unsprung masses (kg); d: seat to CG (m);
    c1, c2: dampers (N s/m); omega_c_hz (Hz), zeta_c (-): the actuator's low-pass filters (eq 16-17).
    """

    a: float
    b: float
    k1: float
    k2: float
    kt1: float
    kt2: float
    m: float
    I: float  # noqa: E741 (the paper's symbol)
    m1: float
    m2: float
    d: float
    c1: float
    c2: float
    omega_c_hz: float
    zeta_c: float

    @classmethod
    def from_mapping(cls, values: Mapping[str, float]) -> "Car":
        """The car from a mapping with (at least) the keys of Table 1, as floats."""
        return cls(**{f.name: float(values[f.name]) for f in fields(cls)})


@dataclass(frozen=True, eq=False)
class Preview:
    """The preview feed-forward of one white noise: ``v(t) = int_0^T k(s) xi(t + s) ds`` (the ``K2 r`` of eq 83).

    channel: ``xi_f`` (the front noise) or ``xi_r`` (the rear one, the front noise ``tau`` earlier).
    window: ``T``, s. kernel: (2, M + 1), the gain ``k(s) = K2 e^{A_k s} P D_c`` at ``s = T i / M``, i = 0 .. M, in
    control-input units per m/s of noise per s of window (m/m for the slow-active demand, N/m for the fully active
    force); between samples it is taken as linear.
    """

    channel: str
    window: float
    kernel: np.ndarray


@dataclass(frozen=True, eq=False)
class Law:
    """The control law ``u = -K1 x - K2 r`` (eq 78): ``K1`` (2, n) on the states ``names`` (its columns, by name;
    ``xo1, xo2`` are the road under each wheel, ``pade1 ..`` the controller's Padé states) and the feed-forward
    ``K2 r`` of each previewed white noise."""

    names: tuple[str, ...]
    K1: np.ndarray
    previews: tuple[Preview, ...] = ()

    @property
    def pade_order(self) -> int:
        """The order of the controller's Padé model: it has as many states (0: none)."""
        return sum(1 for n in self.names if n.startswith(PADE))


@dataclass(frozen=True, eq=False)
class Setup:
    """One car on one road under one control law (``law`` None: no controller).

    plant: ``passive``, ``slow_active`` (the demands ``u`` in m) or ``fully_active`` (the forces ``u`` in N);
    speed (m/s), alpha (1/m), sigma2 (m^2): the road of eqs 38-40; driver_side: ``rear`` (the seat ``d`` behind
    the CG), ``front`` or ``eq56_literal`` (eq 56 as printed); integral_signal: ``suspension_deflection`` or
    ``actuator_stroke`` (eq 32).
    """

    plant: str
    car: Car
    speed: float
    alpha: float
    sigma2: float
    driver_side: str = "rear"
    integral_signal: str = "suspension_deflection"
    law: Law | None = None

    def __post_init__(self):
        for key, options in (("plant", PLANTS), ("driver_side", DRIVER_SIDES), ("integral_signal", INTEGRAL_SIGNALS)):
            if getattr(self, key) not in options:
                raise ValueError(f"{key} {getattr(self, key)!r} is not one of {list(options)}")
        if (self.law is None) != (self.plant == "passive"):
            raise ValueError(f"the {self.plant} car {'needs' if self.law is None else 'takes no'} control law")
        if self.law is not None:
            known = set(states(self)) | set(ROAD)
            unknown = [n for n in self.law.names if n not in known]
            if unknown:
                raise ValueError(f"the control law acts on states the {self.plant} car does not have: {unknown}")
            if self.law.K1.shape != (2, len(self.law.names)):
                raise ValueError(f"K1 is {self.law.K1.shape}, not (2, {len(self.law.names)}) for its names")
            for p in self.law.previews:
                if p.channel not in CHANNELS or not p.window > 0 or p.kernel.ndim != 2 or p.kernel.shape[0] != 2:
                    raise ValueError(f"a preview needs a channel of {CHANNELS}, a window > 0 and a (2, M + 1) kernel")

    @property
    def delay(self) -> float:
        """The wheelbase delay ``tau = (a + b) / v``, s."""
        return (self.car.a + self.car.b) / self.speed

    @property
    def road_pole(self) -> float:
        """``alpha v``, 1/s (eq 39)."""
        return self.alpha * self.speed

    @property
    def intensity(self) -> float:
        """``W = 2 alpha v sigma^2`` of the road's white noise, m^2/s (eq 40)."""
        return 2.0 * self.road_pole * self.sigma2


def states(setup: Setup) -> tuple[str, ...]:
    """The state names of ``setup``'s loop: body, wheels, the slow-active actuator, the HPA filter, the integrals
    (a controlled car) and the controller's Padé states. The road is an input, not a state."""
    names = BODY + WHEELS + (ACTUATORS if setup.plant == "slow_active" else ()) + HPA
    if setup.law is not None:
        names += INTEGRALS + tuple(f"{PADE}{i}" for i in range(1, setup.law.pade_order + 1))
    return names


# ----------------------------------------------------------------------------- the equations of motion

def _low_pass(car: Car, y, y_dot, x):
    """Eq 1 solved for the output's second derivative: ``y'' = wc^2 (x - y) - 2 zeta wc y'``."""
    wc = 2.0 * math.pi * car.omega_c_hz
    return wc * wc * (x - y) - 2.0 * car.zeta_c * wc * y_dot


def pade_sections(tau: float, order: int) -> list[tuple[float, ...]]:
    """The ``[order/order]`` Padé approximant of ``e^{-s tau}`` as all-pass sections, slowest first.

    Parameters
    ----------
    tau : float
        The delay, s.
    order : int
        The approximant's order, 1 or more.

    Returns
    -------
    list of tuple
        ``(b,)`` for a real pole ``-b`` (the section ``(b - s) / (b + s)``), ``(b1, b0)`` for a complex pair (the
        section ``(s^2 - b1 s + b0) / (s^2 + b1 s + b0)``), in 1/s and 1/s^2. Order 2 is eq 65's single section,
        ``b1 = a1 = 6 / tau`` and ``b0 = a0 = 12 / tau^2``.
    """
    n, f = int(order), math.factorial
    denominator = [f(2 * n - k) * f(n) / (f(2 * n) * f(k) * f(n - k)) for k in range(n + 1)]  # ascending powers of s tau
    roots = np.roots(denominator[::-1]) / tau
    sections = []
    for r in sorted(roots, key=lambda z: (abs(z), z.imag)):
        if abs(r.imag) <= 1e-12 * abs(r):
            sections.append((-float(r.real),))
        elif r.imag > 0:
            sections.append((-2.0 * float(r.real), float(abs(r)) ** 2))
    return sections


def _pade_rates(s: Mapping, tau: float, order: int, xi_f) -> dict:
    """The controller's Padé states driven by the front white noise: eq 65 (``eta1' = eta2 - 2 a1 xi_f``,
    ``eta2' = -a0 eta1 - a1 eta2 + 6 a0 xi_f``) for each complex section; a real section
    ``eta' = -b eta + 2 b w``. Each section delays the previous one's output (eq 64's ``eta1 + w``, or ``eta - w``)."""
    rates, k, w = {}, 1, xi_f
    for section in pade_sections(tau, order):
        if len(section) == 1:
            (b,) = section
            e = s[f"{PADE}{k}"]
            rates[f"{PADE}{k}"] = -b * e + 2.0 * b * w
            w, k = e - w, k + 1
        else:
            b1, b0 = section
            e1, e2 = s[f"{PADE}{k}"], s[f"{PADE}{k + 1}"]
            rates[f"{PADE}{k}"] = e2 - 2.0 * b1 * w
            rates[f"{PADE}{k + 1}"] = -b0 * e1 - b1 * e2 + 2.0 * b1 * b1 * w  # 2 a1^2 = 6 a0 at order 2
            w, k = e1 + w, k + 2
    return rates


def _tips(car: Car, s: Mapping):
    """Body displacement and velocity over the front and rear axle (eqs 10-11), m and m/s."""
    return (s["x"] + car.a * s["theta"], s["x"] - car.b * s["theta"],
            s["x_dot"] + car.a * s["theta_dot"], s["x_dot"] - car.b * s["theta_dot"])


def control(setup: Setup, s: Mapping, road, v) -> tuple:
    """The control inputs ``u = -K1 x - K2 r`` (eq 78): ``K1``'s columns by state name (the road ``xo1, xo2`` from
    ``road``), ``K2 r`` given as ``v`` (two signals). Zero for the passive car."""
    if setup.law is None:
        return 0.0, 0.0
    value = dict(s, xo1=road[0], xo2=road[1])
    K1 = setup.law.K1
    u = [-v[i] - sum(K1[i, j] * value[name] for j, name in enumerate(setup.law.names)) for i in range(2)]
    return u[0], u[1]


def driver_acceleration(car: Car, heave_acc, pitch_acc, side: str):
    """Eq 55 at the seat ``d`` from the CG, m/s^2; ``eq56_literal`` is eq 56 as printed (it mixes units)."""
    if side == "rear":
        return heave_acc - car.d * pitch_acc
    if side == "front":
        return heave_acc + car.d * pitch_acc
    return pitch_acc + car.d * heave_acc


def rates(setup: Setup, s: Mapping, road, xi_f, v) -> dict:
    """The time derivative of every state (:func:`states`).

    Parameters
    ----------
    setup : Setup
        The car, the road and the control law.
    s : mapping of str to array
        The states by name (m, rad, m/s, rad/s; the HPA filter, the integrals in m s, the Padé states in m/s).
    road : pair of arrays
        The road under the front and the rear wheel, m.
    xi_f : array
        The front white noise, m/s (drives the controller's Padé states).
    v : pair of arrays
        The preview feed-forward ``K2 r`` of each control input.

    Returns
    -------
    dict
        The rates by state name; every value is linear in the arguments and broadcasts like them.
    """
    car, plant = setup.car, setup.plant
    xa, xb, xa_dot, xb_dot = _tips(car, s)
    u = control(setup, s, road, v)
    if plant == "fully_active":
        Fa, Fb = u  # a positive force pulls body and wheel together, as a stretched spring does
    else:
        top_a, top_b = (xa, xb) if plant == "passive" else (s["x3"], s["x4"])  # the spring's upper end
        Fa = car.k1 * (top_a - s["x1"]) + car.c1 * (xa_dot - s["x1_dot"])  # eq 6
        Fb = car.k2 * (top_b - s["x2"]) + car.c2 * (xb_dot - s["x2_dot"])  # eq 7
    Ft1, Ft2 = car.kt1 * (s["x1"] - road[0]), car.kt2 * (s["x2"] - road[1])  # eqs 8-9
    heave_acc = (-Fa - Fb) / car.m  # eq 2
    pitch_acc = (-car.a * Fa + car.b * Fb) / car.I  # eq 3
    out = {"x": s["x_dot"], "x_dot": heave_acc, "theta": s["theta_dot"], "theta_dot": pitch_acc,
           "x1": s["x1_dot"], "x1_dot": (Fa - Ft1) / car.m1, "x2": s["x2_dot"], "x2_dot": (Fb - Ft2) / car.m2}  # eqs 4-5
    if plant == "slow_active":
        tip_acc = (heave_acc + car.a * pitch_acc, heave_acc - car.b * pitch_acc)
        for i, (tip, tip_dot, top) in enumerate(((xa, xa_dot, "x3"), (xb, xb_dot, "x4"))):
            lpf = f"lpf{i + 1}"
            # The actuator displacement u_i'' = tip - x_{3,4} is the second filter's output (eqs 17-19), so
            # x3'' = x_a'' - u1'' (eqs 22-23); the first filter follows the demand (eqs 27-28).
            stroke_acc = _low_pass(car, tip - s[top], tip_dot - s[f"{top}_dot"], s[lpf])
            out[top], out[f"{top}_dot"] = s[f"{top}_dot"], tip_acc[i] - stroke_acc
            out[lpf], out[f"{lpf}_dot"] = s[f"{lpf}_dot"], _low_pass(car, s[lpf], s[f"{lpf}_dot"], u[i])
    a_d = driver_acceleration(car, heave_acc, pitch_acc, setup.driver_side)
    out["q1"] = HPA_A[0][0] * s["q1"] + HPA_A[0][1] * s["q2"]
    out["q2"] = HPA_A[1][0] * s["q1"] + HPA_A[1][1] * s["q2"] + a_d
    if setup.law is not None:
        if setup.integral_signal == "actuator_stroke" and plant == "slow_active":
            out["p1"], out["p2"] = xa - s["x3"], xb - s["x4"]
        else:  # the suspension deflections (for the fully active car the actuator's stroke is the same)
            out["p1"], out["p2"] = xa - s["x1"], xb - s["x2"]
        if setup.law.pade_order:
            out.update(_pade_rates(s, setup.delay, setup.law.pade_order, xi_f))
    return out


def outputs(setup: Setup, s: Mapping, road) -> dict:
    """The criteria: tyre deflections (wheel minus road) and suspension deflections (body tip minus wheel), m,
    eqs 75-76; the perceived acceleration ``a_p = h_q' q`` of eq 52, m/s^2."""
    xa, xb, _, _ = _tips(setup.car, s)
    return {"FTD": s["x1"] - road[0], "RTD": s["x2"] - road[1], "FSD": xa - s["x1"], "RSD": xb - s["x2"],
            "HPA": HPA_H[0] * s["q1"] + HPA_H[1] * s["q2"]}


@dataclass(frozen=True)
class LinearSystem:
    """``x' = A x + B e``, ``y = C x + D e`` of a setup over its :func:`states`, inputs ``e`` = :data:`INPUTS` and
    outputs :data:`OUTPUTS` (SI units)."""

    states: tuple[str, ...]
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray

    @property
    def decay(self) -> float:
        """The slowest mode's decay rate, 1/s (a ``ValueError`` if the loop is not stable)."""
        rate = -float(np.linalg.eigvals(self.A).real.max())
        if not rate > 0:
            raise ValueError(f"the loop is not stable (slowest decay rate {rate:.3g} 1/s)")
        return rate


def _split(names: Sequence[str], e):
    """A mapping of ``names`` to the rows of ``e``."""
    return dict(zip(names, e))


def vector_rates(setup: Setup) -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
    """``f(x, e)``: :func:`rates` on state vectors ``x`` (n, ...) and input vectors ``e`` (5, ...), in the order of
    :func:`states` and :data:`INPUTS`."""
    names = states(setup)

    def f(x, e):
        r = rates(setup, _split(names, x), (e[0], e[1]), e[2], (e[3], e[4]))
        return np.array([np.broadcast_to(r[n], np.shape(x)[1:]) for n in names])

    return f


def linear_system(setup: Setup) -> LinearSystem:
    """The matrices of ``setup``'s loop, from :func:`rates` and :func:`outputs` evaluated on unit vectors (one probe
    per state and per input, all at once: both are linear in each)."""
    names = states(setup)
    n, q = len(names), len(INPUTS)
    probe = np.eye(n + q)
    x, e = probe[:n], probe[n:]
    M = vector_rates(setup)(x, e)
    road = (e[0], e[1])
    out = outputs(setup, _split(names, x), road)
    Y = np.array([np.broadcast_to(out[o], (n + q,)) for o in OUTPUTS])
    return LinearSystem(names, M[:, :n], M[:, n:], Y[:, :n], Y[:, n:])


# ----------------------------------------------------------------------------- RK4

def rk4_step(f: Callable, x, e0, eh, e1, h: float):
    """One classical Runge-Kutta step of ``x' = f(x, e(t))`` over ``h`` (s), the input ``e`` at the start, middle
    and end of the step."""
    k1 = f(x, e0)
    k2 = f(x + 0.5 * h * k1, eh)
    k3 = f(x + 0.5 * h * k2, eh)
    k4 = f(x + h * k3, e1)
    return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def rk4_matrices(system: LinearSystem, h: float) -> tuple[np.ndarray, tuple[np.ndarray, ...], np.ndarray, tuple[np.ndarray, ...]]:
    """RK4 on the linear loop as one matrix step, and the outputs' average over the step by the same step.

    ``x_{k+1} = Phi x_k + G0 e(t_k) + Gh e(t_k + h/2) + G1 e(t_k + h)`` and the step average
    ``y_k = (1/h) int y dt = Phi_y x_k + Gy0 e(t_k) + Gyh e(t_k + h/2) + Gy1 e(t_k + h)``: the outputs' integrals
    are states of the step (``z' = C x + D e``, fed back nowhere). The step is linear in the state and in the three
    inputs, so its matrices are :func:`rk4_step` applied to unit vectors: ``Phi = I + hA + (hA)^2/2 + (hA)^3/6 +
    (hA)^4/24``, ``G1 = h B / 6`` and so on.

    Returns
    -------
    (Phi, (G0, Gh, G1), Phi_y, (Gy0, Gyh, Gy1))
    """
    n, q = system.B.shape
    o = system.C.shape[0]
    A = np.block([[system.A, np.zeros((n, o))], [system.C, np.zeros((o, o))]])
    B = np.vstack([system.B, system.D])
    f = lambda x, e: A @ x + B @ e  # noqa: E731
    zero_x, zero_e = np.zeros((n + o, q)), np.zeros((q, q))
    Phi = rk4_step(f, np.eye(n + o)[:, :n], np.zeros((q, n)), np.zeros((q, n)), np.zeros((q, n)), h)
    units = [[np.eye(q) if i == j else zero_e for i in range(3)] for j in range(3)]
    G = [rk4_step(f, zero_x, *u, h) for u in units]
    return Phi[:n], tuple(g[:n] for g in G), Phi[n:] / h, tuple(g[n:] / h for g in G)


# ----------------------------------------------------------------------------- the road and the preview

def step(setup: Setup, dt_max: float) -> tuple[float, int]:
    """The step ``h = tau / N`` (s) with the fewest steps ``N`` no longer than ``dt_max`` (s), and ``N``: the rear
    wheel reads the front road exactly ``N`` steps later."""
    shift = max(1, math.ceil(setup.delay / dt_max - 1e-9))
    return setup.delay / shift, shift


def front_road(xi: np.ndarray, start: np.ndarray, pole: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    """The front road profile under held white noise, by the exact solution of eq 39 over each step.

    Parameters
    ----------
    xi : ndarray (steps, paths)
        The white noise over each step, m/s (held constant over the step).
    start : ndarray (paths,)
        The profile at the first step's start, m.
    pole : float
        ``alpha v``, 1/s.
    h : float
        The step, s.

    Returns
    -------
    (ndarray, ndarray)
        The profile at the steps' starts (steps + 1, paths) and middles (steps, paths), m.
    """
    decay, half = math.exp(-pole * h), math.exp(-0.5 * pole * h)
    gain, gain_half = -math.expm1(-pole * h) / pole, -math.expm1(-0.5 * pole * h) / pole
    at = np.concatenate([start[None], _first_order(gain * xi, start, decay)])
    return at, half * at[:-1] + gain_half * xi


def _first_order(drive: np.ndarray, start: np.ndarray, decay: float, block: int = 64) -> np.ndarray:
    """``x_1 .. x_K`` of ``x_{k+1} = decay x_k + drive_k`` from ``x_0 = start``, a block of steps per matrix product
    (``x_{b + j + 1} = decay^{j + 1} x_b + sum_{i <= j} decay^{j - i} drive_{b + i}``)."""
    steps, paths = drive.shape
    blocks = -(-steps // block)
    padded = np.zeros((blocks * block, paths))
    padded[:steps] = drive
    lag = np.subtract.outer(np.arange(block), np.arange(block))
    within = np.where(lag >= 0, decay ** np.maximum(lag, 0), 0.0)  # (j, i): decay^{j - i} for i <= j
    local = (within @ padded.reshape(blocks, block, paths))  # (blocks, block, paths)
    carry = decay ** np.arange(1, block + 1)[:, None]
    out = np.empty_like(local)
    x = np.asarray(start, dtype=float)
    for b in range(blocks):
        out[b] = carry * x + local[b]
        x = out[b, -1]
    return out.reshape(-1, paths)[:steps]


def stationary_road_std(setup: Setup, h: float) -> float:
    """The standard deviation (m) of the front road under held noise in its stationary state: the recursion
    ``x_{k+1} = e^{-ph} x_k + (1 - e^{-ph}) xi_k / p`` with ``var xi_k = W / h`` has variance
    ``W tanh(ph/2) / (p^2 h)``, which tends to ``sigma2`` as ``h`` vanishes."""
    p = setup.road_pole
    return math.sqrt(setup.intensity * math.tanh(0.5 * p * h) / (p * p * h))


def _kernel_primitive(preview: Preview, s: np.ndarray) -> np.ndarray:
    """``int_0^s k`` (2, len(s)) of the kernel taken as linear between its samples; ``s`` clipped to the window."""
    k = preview.kernel
    M = k.shape[1] - 1
    delta = preview.window / M
    nodes = np.concatenate([np.zeros((2, 1)), np.cumsum(0.5 * delta * (k[:, 1:] + k[:, :-1]), axis=1)], axis=1)
    s = np.clip(s, 0.0, preview.window)
    i = np.minimum((s / delta).astype(int), M - 1)
    r = s - i * delta
    return nodes[:, i] + k[:, i] * r + (k[:, i + 1] - k[:, i]) * r * r / (2.0 * delta)


def preview_taps(preview: Preview, h: float, offset: float) -> np.ndarray:
    """The feed-forward at ``t_k + offset`` (``offset`` in [0, h), s) on held noise: ``v = sum_m taps[:, m] xi_{k+m}``.

    Tap ``m`` is the kernel's integral over the part of the window that step ``k + m`` covers,
    ``[m h - offset, (m + 1) h - offset]``. Returns (2, taps).
    """
    count = math.ceil((preview.window + offset) / h)
    edges = np.arange(count + 1) * h - offset
    return np.diff(_kernel_primitive(preview, edges), axis=1)


def _correlate(xi: np.ndarray, taps: np.ndarray, first: int, count: int) -> np.ndarray:
    """``sum_m taps[:, m] xi[first + k + m]`` for k < count: (2, count, paths), by FFT."""
    width = taps.shape[1]
    segment = xi[first:first + count + width - 1]
    if segment.shape[0] < count + width - 1:
        raise ValueError(f"the noise ends {count + width - 1 - segment.shape[0]} steps before the preview's window does")
    n = sfft.next_fast_len(segment.shape[0] + width - 1, real=True)
    X = sfft.rfft(segment, n, axis=0)
    out = np.empty((2, count) + xi.shape[1:])
    for i in range(2):
        full = sfft.irfft(X * sfft.rfft(taps[i, ::-1], n)[:, None], n, axis=0)
        out[i] = full[width - 1:width - 1 + count]
    return out


# ----------------------------------------------------------------------------- simulation and estimator

@dataclass(frozen=True)
class Schedule:
    """How a path is laid out: step ``h`` (s), the rear wheel ``shift`` steps behind, ``warmup`` steps discarded
    and ``record`` steps recorded, ``ahead`` steps of noise beyond the last step for the preview."""

    h: float
    shift: int
    warmup: int
    record: int
    ahead: int

    @property
    def steps(self) -> int:
        return self.warmup + self.record

    @property
    def samples(self) -> int:
        """Noise samples a path draws: one for the road's start and one per step from ``-shift`` to the last
        step plus ``ahead``."""
        return 1 + self.shift + self.steps + self.ahead


def schedule(setup: Setup, dt_max: float, warmup_s: float, record_s: float) -> Schedule:
    """The layout of a path with a step of at most ``dt_max``, at least ``warmup_s`` discarded and ``record_s``
    recorded (s)."""
    h, shift = step(setup, dt_max)
    # The feed-forward at a step's middle reads ceil(T / h + 1/2) steps of its noise ahead (the rear noise is the
    # front one shift steps earlier), and at the last step's end one more.
    previews = setup.law.previews if setup.law is not None else ()
    ahead = max([2] + [math.ceil(p.window / h + 0.5) + 2 - (shift if p.channel == "xi_r" else 0) for p in previews])
    return Schedule(h, shift, math.ceil(warmup_s / h), sfft.next_fast_len(math.ceil(record_s / h), real=True), ahead)


def _inputs(setup: Setup, plan: Schedule, eta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each input of :data:`INPUTS` at the steps' starts (steps + 1, paths: the last one the last step's end) and
    middles (steps, paths), from standard normal ``eta`` (``plan.samples``, paths); the noise is held, so its start
    and middle are the same."""
    h, N, K = plan.h, plan.shift, plan.steps
    xi = math.sqrt(setup.intensity / h) * eta[1:]  # xi[j] is the noise of step j - N
    at, mid = front_road(xi[:N + K], stationary_road_std(setup, h) * eta[0], setup.road_pole, h)
    starts, middles = np.zeros((len(INPUTS), K + 1, eta.shape[1])), np.zeros((len(INPUTS), K, eta.shape[1]))
    starts[0], middles[0] = at[N:], mid[N:]
    starts[1], middles[1] = at[:K + 1], mid[:K]  # the rear wheel: the front road N steps earlier
    starts[2], middles[2] = xi[N:N + K + 1], xi[N:N + K]
    for p in setup.law.previews if setup.law is not None else ():
        lag = 0 if p.channel == "xi_f" else N  # the rear noise is the front one N steps earlier
        starts[3:] += _correlate(xi, preview_taps(p, h, 0.0), N - lag, K + 1)
        middles[3:] += _correlate(xi, preview_taps(p, h, 0.5 * h), N - lag, K)
    return starts, middles


LIFT = 8  # steps per block of the lifted recursion


@dataclass(frozen=True)
class Lifted:
    """The RK4 recursion ``x_{k+1} = Phi x_k + G E_k``, ``y_k = Phi_y x_k + G_y E_k`` (``E_k``: the step's inputs at
    its start, middle and end, stacked) lifted to blocks of :data:`LIFT` steps: ``s_{b+1} = Phi^L s_b + H E_b``
    and ``Y_b = O s_b + T E_b``, with ``E_b`` the block's inputs stacked step by step, ``Y_b`` its outputs. The
    same numbers as step by step (up to rounding), an eighth of the loop. (The main route lifts its own recursion
    alike, :func:`halfcar.analysis.montecarlo.discretise`; this module imports nothing of halfcar, so it has its own.)"""

    PhiL: np.ndarray  # (n, n)
    H: np.ndarray  # (n, L q)
    O: np.ndarray  # (L o, n)
    T: np.ndarray  # (L o, L q)

    @classmethod
    def of(cls, system: LinearSystem, h: float, used: np.ndarray) -> "Lifted":
        """The lifted recursion of RK4 at step ``h`` (s) on the inputs ``used`` (rows of the stacked inputs)."""
        Phi, G, Phi_y, Gy = rk4_matrices(system, h)
        G, Gy = np.hstack(G)[:, used], np.hstack(Gy)[:, used]
        n, q, o = Phi.shape[0], G.shape[1], Phi_y.shape[0]
        powers = [np.eye(n)]
        for _ in range(LIFT):
            powers.append(Phi @ powers[-1])
        H = np.hstack([powers[LIFT - 1 - j] @ G for j in range(LIFT)])
        O = np.vstack([Phi_y @ powers[i] for i in range(LIFT)])
        T = np.zeros((LIFT * o, LIFT * q))
        for i in range(LIFT):
            T[i * o:(i + 1) * o, i * q:(i + 1) * q] = Gy
            for j in range(i):
                T[i * o:(i + 1) * o, j * q:(j + 1) * q] = Phi_y @ powers[i - 1 - j] @ G
        return cls(powers[LIFT], H, O, T)


def _blocks(setup: Setup, plan: Schedule, eta: np.ndarray, read: np.ndarray) -> np.ndarray:
    """The inputs ``read`` (a mask of :data:`INPUTS`) at each step's start, middle and end, laid out as the lifted
    recursion takes them: (LIFT x inputs, blocks x paths), a block's steps one after another, a last partial block
    padded with zeros (its outputs are not recorded)."""
    starts, middles = _inputs(setup, plan, eta)
    K, paths = plan.steps, eta.shape[1]
    blocks = -(-K // LIFT)
    held = INPUTS.index("xi_f")  # held over the step: its end is its start, not the next step's
    signals = [starts[i, :K] for i in np.flatnonzero(read)] + [middles[i] for i in np.flatnonzero(read)] + \
              [starts[i, :K] if i == held else starts[i, 1:] for i in np.flatnonzero(read)]
    E = np.zeros((LIFT, len(signals), blocks, paths))
    padded = np.zeros((blocks * LIFT, paths))
    for c, signal in enumerate(signals):
        padded[:K] = signal
        E[:, c] = padded.reshape(blocks, LIFT, paths).transpose(1, 0, 2)
    return E.reshape(LIFT * len(signals), blocks * paths)


def simulate(setup: Setup, plan: Schedule, eta: np.ndarray, system: LinearSystem | None = None) -> np.ndarray:
    """The outputs' step averages (5, record, paths) in SI units over the recorded steps, each path from rest (the
    road stationary) driven by the standard normal samples ``eta`` (``plan.samples``, paths)."""
    system = system or linear_system(setup)
    # The inputs the loop reads (the passive car only the road, a design without preview no feed-forward ...).
    read = np.any(system.B != 0, axis=0) | np.any(system.D != 0, axis=0)
    lifted = Lifted.of(system, plan.h, np.flatnonzero(np.tile(read, 3)))
    E = _blocks(setup, plan, eta, read)
    paths, n, o = eta.shape[1], len(system.states), len(OUTPUTS)
    blocks = E.shape[1] // paths
    S = np.empty((blocks + 1, n, paths))  # S[b]: the state at block b's start, from rest
    S[0] = 0.0
    S[1:] = (lifted.H @ E).reshape(n, blocks, paths).transpose(1, 0, 2)  # each block's forcing, Phi^L s_b added below
    PhiT = np.asfortranarray(lifted.PhiL.T)
    for b in range(blocks):
        dgemm(1.0, S[b].T, PhiT, 1.0, S[b + 1].T, overwrite_c=True)  # C-ordered (n, paths) is Fortran (paths, n)
    Y = lifted.O @ S[:-1].transpose(1, 0, 2).reshape(n, -1)
    Y += lifted.T @ E  # (LIFT x outputs, blocks x paths)
    return Y.reshape(LIFT, o, blocks, paths).transpose(1, 2, 0, 3).reshape(o, -1, paths)[:, plan.warmup:plan.steps]


def band_weights(count: int, h: float, band_hz: tuple[float, float]) -> np.ndarray:
    """Weights ``w`` of the rFFT bins of ``count`` samples ``h`` apart: ``sum_b w_b |X_b|^2`` is the mean square in
    the band (Hz). A bin stands for the frequencies within half a spacing of it, an edge bin by its overlap with the
    band. Two known responses are divided out: the held noise's spectrum and the step average's, each ``sinc^2(f h)``."""
    f = np.fft.rfftfreq(count, h)
    spacing = 1.0 / (count * h)
    overlap = np.clip(np.minimum(f + 0.5 * spacing, band_hz[1]) - np.maximum(f - 0.5 * spacing, band_hz[0]), 0.0, spacing)
    return (overlap / spacing) * 2.0 / count**2 / np.sinc(f * h) ** 4


def band_mean_squares(y: np.ndarray, h: float, band_hz: tuple[float, float]) -> np.ndarray:
    """The band mean square (outputs, paths) of records ``y`` (outputs, steps, paths) of step averages over steps of
    ``h`` (s): each record's periodogram summed over ``band_hz`` (:func:`band_weights`)."""
    spectrum = sfft.rfft(y, axis=1)
    return np.tensordot(band_weights(y.shape[1], h, band_hz), spectrum.real**2 + spectrum.imag**2, axes=(0, 1))


def run(setup: Setup, plan: Schedule, seeds: Sequence[np.random.SeedSequence], paths: int,
        band_hz: tuple[float, float], system: LinearSystem | None = None) -> np.ndarray:
    """Band mean squares (len(seeds), paths, 5) in SI units (m^2, (m/s^2)^2): ``paths`` independent paths from each
    seed (numpy's PCG64), side by side."""
    eta = np.hstack([np.random.Generator(np.random.PCG64(s)).standard_normal((plan.samples, paths)) for s in seeds])
    ms = band_mean_squares(simulate(setup, plan, eta, system), plan.h, band_hz)
    return ms.T.reshape(len(seeds), paths, len(OUTPUTS))
