"""Road inputs: the random road of eqs 38-47, the wheelbase delay of eqs 62-65,
and the sine bump of eqs 48-51.

Conventions (README, "Conventions"): the road PSD is one-sided in rad/s,
``phi(w) = 2 alpha v sigma^2 / (pi (alpha^2 v^2 + w^2))``, whose integral over
``w`` in ``[0, inf)`` is ``sigma^2``; the white noise ``xi`` of the shaping
filter ``xo' = -alpha v xo + xi`` (eq 39) has intensity ``2 alpha v sigma^2``
(eq 40), i.e. the one-sided PSD ``S_Q = 2 alpha v sigma^2 / pi`` (eq 89). A road given
as an ISO 8608 class or ``Gd(n0)`` is mapped onto this filter by :func:`halfcar.model.params.load_road`;
:func:`road_psds` gives both forms side by side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .linear import Lin, assemble
from .params import ISO8608_N0, Bump, InputError

if TYPE_CHECKING:  # the operating point is made from a case (halfcar.model.case), which needs this module's readings
    from .case import OperatingPoint

MAX_PADE_ORDER = 6
# The paper's wheelbase-delay model is second order (eq 65): the one default of every Padé order
# (the reading pade_order of halfcar.model.readings; a system row may name its own).
PAPER_PADE_ORDER = 2
# Evaluation modes (halfcar.analysis.evaluation.road_mode maps a system to its road in each).
EVALUATION_MODES = ("paper", "pade", "exact")
ROAD_KINDS = ("independent", "exact", "pade")


def check_pade_order(order) -> int:
    """``order`` as an int in ``1 .. MAX_PADE_ORDER``; an :class:`InputError` otherwise."""
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or not 1 <= int(order) <= MAX_PADE_ORDER:
        raise InputError("pade_order", "pade_order", order, f"must be a whole number from 1 to {MAX_PADE_ORDER}")
    return int(order)


@dataclass(frozen=True)
class RoadMode:
    """How the rear wheel's input follows the front one: the road an evaluation puts the car on.

    ``halfcar.EXACT`` and ``halfcar.INDEPENDENT`` are the two roads without an order; :func:`pade_road` makes a Padé
    road.

    Parameters
    ----------
    kind : {"independent", "exact", "pade"}
        Two independent white noises; the front input delayed by exactly tau = L / v; or the front input through a
        Padé model of that delay.
    pade_order : int, optional
        The Padé model's order (a Padé road always carries one, the others none).

    Raises
    ------
    ValueError
        An unknown kind, or an order where none belongs.
    """

    kind: str
    pade_order: int | None = None

    def __post_init__(self):
        if self.kind not in ROAD_KINDS:
            raise ValueError(f"road kind {self.kind!r} is not one of {ROAD_KINDS}")
        if self.kind == "pade":
            object.__setattr__(self, "pade_order", check_pade_order(self.pade_order))
        elif self.pade_order is not None:
            raise ValueError(f"a road of kind {self.kind} has no Padé order (got {self.pade_order})")

    def __str__(self) -> str:
        return f"Padé order {self.pade_order}" if self.kind == "pade" else self.kind


INDEPENDENT = RoadMode("independent")
EXACT = RoadMode("exact")


def pade_road(order: int) -> RoadMode:
    """The road whose rear input is the front one through a Padé model of the wheelbase delay.

    Parameters
    ----------
    order : int
        The Padé model's order (the paper's is 2, eq 65).

    Returns
    -------
    RoadMode
    """
    return RoadMode("pade", order)


def road_psd(point: OperatingPoint, omega: np.ndarray) -> np.ndarray:
    """Displacement PSD of eq 38 at temporal frequency ``omega`` (rad/s) on the case's road at ``point``, m^2 s/rad."""
    return point.white_noise_psd / (point.road_pole ** 2 + np.asarray(omega) ** 2)


def iso8608_psd(Gd_n0: float, speed: float, omega: np.ndarray) -> np.ndarray:
    """ISO 8608's straight line ``Gd(n) = Gd(n0) (n / n0)^-2`` (``Gd_n0`` in m^3, n0 = 0.1 cycles/m) seen at
    ``speed`` (m/s, checked by the caller's operating point), as a one-sided PSD in rad/s like :func:`road_psd`
    (m^2 s/rad): with ``n = omega / (2 pi v)``, ``S(omega) = Gd(n) / (2 pi v) = 2 pi v Gd(n0) n0^2 / omega^2``."""
    return 2.0 * np.pi * speed * Gd_n0 * ISO8608_N0**2 / np.asarray(omega, dtype=float) ** 2


def road_psds(point: OperatingPoint, omega: np.ndarray) -> dict[str, np.ndarray]:
    """Both forms of the road's displacement PSD on ``omega`` (rad/s), one-sided, m^2 s/rad:
    ``paper`` (eq 38's first-order filter, :func:`road_psd`) and ``iso8608`` (ISO 8608's line of
    ``road.Gd_n0``, :func:`iso8608_psd`). They agree above the filter's corner ``alpha v`` (rad/s), where the
    filter falls as 1/omega^2; below it the filter flattens to ``2 sigma2 / (pi alpha v)`` while ISO's line rises."""
    return {"paper": road_psd(point, omega), "iso8608": iso8608_psd(point.case.road.Gd_n0, point.speed, omega)}


def pade_denominator(order: int) -> np.ndarray:
    """Coefficients ``c_0 .. c_n`` (ascending powers of ``z = s tau``) of the denominator of the
    ``[n/n]`` Padé approximant ``Q(-z) / Q(z)`` of ``exp(-z)``:
    ``c_k = (2n - k)! n! / ((2n)! k! (n - k)!)``; ``n = 2`` gives ``1 + z/2 + z^2/12``, i.e. eq 65's
    ``a0 = 12 / tau^2``, ``a1 = 6 / tau``."""
    n = check_pade_order(order)
    return np.array([math.factorial(2 * n - k) * math.factorial(n) / (math.factorial(2 * n) * math.factorial(k) * math.factorial(n - k))
                     for k in range(n + 1)])


def pade_sections(tau: float, order: int) -> list[tuple[float, ...]]:
    """The Padé approximant as a cascade of all-pass sections, slowest first.

    A real pole ``-b`` gives ``(b - s) / (b + s)`` as ``(b,)``; a complex pair
    gives ``(s^2 - b1 s + b0) / (s^2 + b1 s + b0)`` as ``(b1, b0)`` (1/s, 1/s^2).
    Sections keep every realisation well conditioned at orders where the
    companion form of the whole polynomial is not.
    """
    roots = np.polynomial.polynomial.polyroots(pade_denominator(order)) / tau
    sections = []
    for r in sorted(roots, key=lambda z: (abs(z), z.imag)):
        if abs(r.imag) <= 1e-12 * abs(r):
            sections.append((-r.real,))
        elif r.imag > 0:
            sections.append((-2.0 * r.real, abs(r) ** 2))
    return sections


def pade_block(tau: float, order: int, front: Lin, prefix: str = "pade") -> tuple[dict[str, Lin], Lin, tuple[str, ...]]:
    """Rates of the Padé delay states driven by ``front``, the delayed output, and the state names.

    The one realisation of the wheelbase delay (eqs 62-65): each second-order
    section is eq 65's form, ``eta1' = eta2 - 2 b1 v``, ``eta2' = -b0 eta1 - b1 eta2 + 2 b1^2 v``,
    ``y = eta1 + v`` (with ``b1 = a1``, ``b0 = a0``, ``2 a1^2 = 6 a0``); a first-order
    section is ``eta' = -b eta + 2 b v``, ``y = eta - v``. States are named
    ``<prefix>1 .. <prefix>n``.
    """
    rates: dict[str, Lin] = {}
    names: list[str] = []
    v = front
    for b in pade_sections(tau, order):
        k = len(names) + 1
        if len(b) == 1:
            e = f"{prefix}{k}"
            rates[e] = Lin.of(e, -b[0]) + v * (2.0 * b[0])
            v = Lin.of(e) - v
            names.append(e)
        else:
            b1, b0 = b
            e1, e2 = f"{prefix}{k}", f"{prefix}{k + 1}"
            rates[e1] = Lin.of(e2) + v * (-2.0 * b1)
            rates[e2] = Lin.of(e1, -b0) + Lin.of(e2, -b1) + v * (2.0 * b1 * b1)
            v = Lin.of(e1) + v
            names += [e1, e2]
    return rates, v, tuple(names)


def pade_state_space(tau: float, order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """``(A, B, C, D)`` of :func:`pade_block`: ``eta' = A eta + B xi_f``, ``xi_r = C eta + D xi_f``."""
    rates, out, names = pade_block(tau, order, Lin.of("xi_f"))
    model = assemble(rates, names, (), ("xi_f",))
    C = out.vector(names)
    return model.A, model.D[:, 0], C, out.get("xi_f", 0.0)


def pade_response(tau: float, omega: np.ndarray, order: int) -> np.ndarray:
    """Frequency response of the order-``order`` Padé approximant of ``exp(-j omega tau)`` (its sections' product)."""
    s = 1j * np.asarray(omega, dtype=float)
    out = np.ones_like(s)
    for b in pade_sections(tau, order):
        if len(b) == 1:
            out *= (b[0] - s) / (b[0] + s)
        else:
            out *= (s * s - b[0] * s + b[1]) / (s * s + b[0] * s + b[1])
    return out


def exact_delay_response(tau: float, omega: np.ndarray) -> np.ndarray:
    """``exp(-j omega tau)``."""
    return np.exp(-1j * np.asarray(omega, dtype=float) * tau)


def channel_weights(road: RoadMode, tau: float, omega: np.ndarray) -> np.ndarray | None:
    """``G(jw)`` with ``xi_r = G xi_f`` on ``road``, or ``None`` for independent front and rear noises; ``tau`` (s)
    is the wheelbase delay, ``omega`` (rad/s) the grid."""
    if road.kind == "independent":
        return None
    if road.kind == "exact":
        return exact_delay_response(tau, omega)
    return pade_response(tau, omega, road.pade_order)


def bump_profile(bump: Bump, speed: float, t: np.ndarray, delay: float = 0.0) -> np.ndarray:
    """Road height under a wheel that reaches the bump start at ``Lb1/v + delay`` (eq 48), m; ``speed`` (m/s)
    from an operating point, ``t`` and ``delay`` in s."""
    t = np.asarray(t, dtype=float)
    tb = bump.Lb / speed
    t1 = bump.Lb1 / speed + delay
    phase = 2.0 * np.pi * (t - t1) / tb
    on = (t >= t1) & (t <= t1 + tb)
    return np.where(on, 0.5 * bump.h * (1.0 - np.cos(phase)), 0.0)


def bump_slope(bump: Bump, speed: float, t: np.ndarray, delay: float = 0.0) -> np.ndarray:
    """Time derivative of :func:`bump_profile`, m/s."""
    t = np.asarray(t, dtype=float)
    tb = bump.Lb / speed
    t1 = bump.Lb1 / speed + delay
    omega_b = 2.0 * np.pi / tb
    on = (t >= t1) & (t <= t1 + tb)
    return np.where(on, 0.5 * bump.h * omega_b * np.sin(omega_b * (t - t1)), 0.0)


def bump_white_noise(bump: Bump, point: OperatingPoint, t: np.ndarray, delay: float = 0.0) -> np.ndarray:
    """The shaping-filter input that reproduces the bump exactly at ``point``: ``xi = w' + alpha v w`` (eq 39), m/s."""
    return bump_slope(bump, point.speed, t, delay) + point.road_pole * bump_profile(bump, point.speed, t, delay)
