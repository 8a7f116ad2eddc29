"""Road inputs: the random road of eqs 38-47, the wheelbase delay of eqs 62-65,
and the sine bump of eqs 48-51.

Conventions (DESIGN.md): the road PSD is one-sided in rad/s,
``phi(w) = 2 alpha v sigma^2 / (pi (alpha^2 v^2 + w^2))``, whose integral over
``w`` in ``[0, inf)`` is ``sigma^2``; the white noise ``xi`` of the shaping
filter ``xo' = -alpha v xo + xi`` (eq 39) has intensity ``2 alpha v sigma^2``
(eq 40), i.e. the one-sided PSD ``S_Q = 2 alpha v sigma^2 / pi`` (eq 89).
"""

from __future__ import annotations

import numpy as np

from .params import Bump, Road, check_speed

PADE_ORDERS = (1, 2)


def white_noise_psd(road: Road, speed: float) -> float:
    """One-sided PSD ``S_Q`` of the shaping-filter input xi, m^2/s^2 per rad/s (eq 89)."""
    speed = check_speed(speed)
    return 2.0 * road.alpha * speed * road.sigma2 / np.pi


def white_noise_intensity(road: Road, speed: float) -> float:
    """Intensity ``W`` of xi in ``E[xi(t) xi(t - s)] = W delta(s)``, m^2/s (eq 40)."""
    return 2.0 * road.alpha * check_speed(speed) * road.sigma2


def road_psd(road: Road, speed: float, omega: np.ndarray) -> np.ndarray:
    """Displacement PSD of eq 38 at temporal frequency ``omega`` (rad/s), m^2 s/rad."""
    speed = check_speed(speed)
    return white_noise_psd(road, speed) / ((road.alpha * speed) ** 2 + np.asarray(omega) ** 2)


def pade_coefficients(tau: float) -> tuple[float, float]:
    """``(a0, a1) = (12 / tau^2, 6 / tau)`` of the second-order Padé form (Athans and Falb)."""
    return 12.0 / tau**2, 6.0 / tau


def pade_state_space(tau: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """``(A_eta, B_eta, C_eta, 1)`` of eq 63-65: ``xi_r = C_eta eta + xi_f``.

    Its transfer function is ``(s^2 - a1 s + a0) / (s^2 + a1 s + a0)``, the
    second-order Padé approximant of ``exp(-tau s)``; eq 62 prints the
    first-order-looking ratio, but eq 65 is this second-order realisation.
    """
    a0, a1 = pade_coefficients(tau)
    A = np.array([[0.0, 1.0], [-a0, -a1]])
    B = np.array([-2.0 * a1, 6.0 * a0])
    C = np.array([1.0, 0.0])
    return A, B, C, 1.0


def pade_response(tau: float, omega: np.ndarray, order: int = 2) -> np.ndarray:
    """Frequency response of the Padé approximant of ``exp(-j omega tau)``."""
    s = 1j * np.asarray(omega, dtype=float) * tau
    if order == 2:
        return (12.0 - 6.0 * s + s**2) / (12.0 + 6.0 * s + s**2)
    if order == 1:
        return (2.0 - s) / (2.0 + s)
    raise ValueError(f"Padé order {order!r} is not one of {PADE_ORDERS}")


def exact_delay_response(tau: float, omega: np.ndarray) -> np.ndarray:
    """``exp(-j omega tau)``."""
    return np.exp(-1j * np.asarray(omega, dtype=float) * tau)


def bump_profile(bump: Bump, speed: float, t: np.ndarray, delay: float = 0.0) -> np.ndarray:
    """Road height under a wheel that reaches the bump start at ``Lb1/v + delay`` (eq 48), m."""
    speed = check_speed(speed)
    t = np.asarray(t, dtype=float)
    tb = bump.Lb / speed
    t1 = bump.Lb1 / speed + delay
    phase = 2.0 * np.pi * (t - t1) / tb
    on = (t >= t1) & (t <= t1 + tb)
    return np.where(on, 0.5 * bump.h * (1.0 - np.cos(phase)), 0.0)


def bump_slope(bump: Bump, speed: float, t: np.ndarray, delay: float = 0.0) -> np.ndarray:
    """Time derivative of :func:`bump_profile`, m/s."""
    speed = check_speed(speed)
    t = np.asarray(t, dtype=float)
    tb = bump.Lb / speed
    t1 = bump.Lb1 / speed + delay
    omega_b = 2.0 * np.pi / tb
    on = (t >= t1) & (t <= t1 + tb)
    return np.where(on, 0.5 * bump.h * omega_b * np.sin(omega_b * (t - t1)), 0.0)


def bump_white_noise(bump: Bump, road: Road, speed: float, t: np.ndarray, delay: float = 0.0) -> np.ndarray:
    """The shaping-filter input that reproduces the bump exactly: ``xi = w' + alpha v w`` (eq 39), m/s."""
    return bump_slope(bump, speed, t, delay) + road.alpha * speed * bump_profile(bump, speed, t, delay)
