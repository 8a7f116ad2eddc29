"""LQR synthesis with preview (paper section 3, eqs 73-83).

The performance index of eq 74 is a weighted sum of mean squares of named
signals; :func:`cost_matrices` turns it into ``Q, R, N`` of eq 77 by writing
each weighted signal as ``c_x x + c_u u``. :func:`lqr` solves the Riccati
equation with the cross term through scipy and checks the answer.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np
import scipy.linalg as sla

from .augment import PADE_PREFIX, ROAD_STATES, design_model
from ..model.case import OperatingPoint
from ..model.linear import StateSpace
from ..model.params import ComputationError, InputError, Weights
from ..model.readings import Readings
from ..model.systems import System, get


class SynthesisError(ComputationError):
    """The Riccati problem has no stabilising solution, or the answer fails a check."""


def weighted_signals(weights: Weights, readings: Readings) -> list[tuple[str, float]]:
    """The terms of eq 74 as ``(signal name, weight)``."""
    acceleration = "HPA" if readings.weighted_acceleration == "hpa" else "a_d"
    return [
        (acceleration, weights.rho1),
        ("FTD", weights.rho2),
        ("RTD", weights.rho2),
        ("FSD", weights.rho3),
        ("RSD", weights.rho3),
        ("p1", weights.rho4),
        ("p2", weights.rho4),
    ]


def cost_matrices(model: StateSpace, weights: Weights, readings: Readings,
                  apart: Mapping[str, float] | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``Q, R, N`` of eq 77 with ``J = E[x'Qx + u'Ru + 2x'Nu]``; ``apart``: weights of single signals (``{"RTD": ...}``)
    in place of their family's shared one (beyond the paper: the front and rear weighted apart)."""
    n, m = model.n, len(model.inputs)
    Q, N, R = np.zeros((n, n)), np.zeros((n, m)), weights.rhoR * np.eye(m)
    for name, rho in weighted_signals(weights, readings):
        rho = (apart or {}).get(name, rho)
        cx, cu, cw = model.output(name)
        if np.any(cw):
            raise SynthesisError(f"weighted signal {name} depends on the white noise directly")
        Q += rho * np.outer(cx, cx)
        N += rho * np.outer(cx, cu)
        R += rho * np.outer(cu, cu)
    return Q, R, N


def _stabilisable(A: np.ndarray, B: np.ndarray, tol: float = 1e-9) -> bool:
    """PBH test on every eigenvalue with non-negative real part."""
    n = A.shape[0]
    for lam in np.linalg.eigvals(A):
        if lam.real >= -tol:
            M = np.hstack([A - lam * np.eye(n), B])
            s = np.linalg.svd(M, compute_uv=False)
            if s[-1] <= tol * max(1.0, s[0]):
                return False
    return True


@dataclass(frozen=True)
class LqrSolution:
    """Riccati solution ``P``, gain ``K`` (``u = -K x``), closed loop ``Ac = A - B K`` and the checks of :func:`lqr`."""

    P: np.ndarray
    K: np.ndarray
    Ac: np.ndarray
    checks: dict = field(default_factory=dict)


def riccati_residual(A, B, Q, R, N, P) -> float:
    """Relative residual of ``A'P + PA - (PB + N) R^-1 (B'P + N') + Q = 0``."""
    G = P @ B + N
    res = A.T @ P + P @ A - G @ np.linalg.solve(R, G.T) + Q
    scale = np.linalg.norm(A.T @ P, 2) * 2 + np.linalg.norm(Q, 2) + np.linalg.norm(G @ np.linalg.solve(R, G.T), 2)
    return float(np.linalg.norm(res, 2) / scale)


def lqr(A, B, Q, R, N, *, context: str = "design", residual_tol: float = 1e-8) -> LqrSolution:
    """Solve the LQR problem with cross term and check the answer.

    Checks recorded in ``checks``: relative Riccati residual, largest real part
    of the closed-loop eigenvalues, smallest eigenvalue of ``[Q N; N' R]``
    relative to its largest, and stabilisability of ``(A, B)``.
    Raises :class:`SynthesisError` naming ``context`` when one fails.
    """
    joint = np.block([[Q, N], [N.T, R]])
    joint_eigs = np.linalg.eigvalsh(0.5 * (joint + joint.T))
    psd_margin = float(joint_eigs[0] / max(joint_eigs[-1], 1e-300))
    if psd_margin < -1e-10:
        raise SynthesisError(f"{context}: [Q N; N' R] is not positive semidefinite (min/max eigenvalue {psd_margin:.3g})")
    if np.linalg.eigvalsh(R)[0] <= 0:
        raise SynthesisError(f"{context}: R is not positive definite")
    if not _stabilisable(A, B):
        raise SynthesisError(f"{context}: (A, B) is not stabilisable")
    try:
        P = sla.solve_continuous_are(A, B, Q, R, s=N)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise SynthesisError(f"{context}: the Riccati equation has no stabilising solution ({exc})") from None
    P = 0.5 * (P + P.T)
    K = np.linalg.solve(R, B.T @ P + N.T)
    Ac = A - B @ K
    eigs = np.linalg.eigvals(Ac)
    checks = {
        "riccati_residual": riccati_residual(A, B, Q, R, N, P),
        "max_real_closed_loop": float(eigs.real.max()),
        "joint_weight_min_eig_ratio": psd_margin,
        "stabilisable": True,
        "P_min_eig": float(np.linalg.eigvalsh(P)[0]),
    }
    if not np.all(np.isfinite(P)):
        raise SynthesisError(f"{context}: the Riccati solution is not finite")
    if checks["max_real_closed_loop"] >= 0:
        raise SynthesisError(f"{context}: the closed loop is not stable (max real part {checks['max_real_closed_loop']:.3g})")
    if checks["riccati_residual"] > residual_tol:
        raise SynthesisError(f"{context}: Riccati residual {checks['riccati_residual']:.3g} exceeds {residual_tol:g}")
    return LqrSolution(P, K, Ac, checks)


@dataclass(frozen=True)
class Design:
    """A synthesised controller, ``u = -K1 x - K2 r`` (eqs 78-80), made by :func:`design`.

    The gains do not depend on the preview time: look-ahead enters only through ``r`` (eq 83), which the evaluation
    builds for the preview time it is given. The design model has n states and m inputs (the slow-active input is a
    displacement demand in m, the fully active one a force in N).

    Attributes
    ----------
    system : System
        The system designed.
    point : OperatingPoint
        Where it was designed (its ``speed`` in m/s).
    model : StateSpace
        The design model (eq 59 or 71), its states and inputs named (``model.states``, ``model.inputs``).
    Q, R, N : numpy.ndarray
        (n, n), (m, m) and (n, m): the cost E[x'Qx + u'Ru + 2x'Nu] of eq 77, from ``weights``.
    P : numpy.ndarray
        (n, n) the stabilising Riccati solution.
    K1 : numpy.ndarray
        (m, n) the state feedback.
    K2 : numpy.ndarray
        (m, n) the preview gain R^-1 B' on the preview vector r (n,).
    Ac : numpy.ndarray
        (n, n) the closed-loop matrix A - B K1, 1/s.
    checks : dict
        The synthesis checks: the Riccati residual, the largest closed-loop real part (1/s), ...
    readings : Readings
        The readings it was designed under (an evaluation under others is refused).
    weights : Weights
        The weights it was designed with.
    """

    system: System
    point: OperatingPoint
    model: StateSpace
    Q: np.ndarray
    R: np.ndarray
    N: np.ndarray
    P: np.ndarray
    K1: np.ndarray
    K2: np.ndarray
    Ac: np.ndarray
    checks: dict
    readings: Readings
    weights: Weights

    @property
    def speed(self) -> float:
        return self.point.speed

    @property
    def closed_loop_eigenvalues(self) -> np.ndarray:
        return np.linalg.eigvals(self.Ac)


def own_weights_error(sys: System, point: OperatingPoint, exc: SynthesisError) -> Exception:
    """A failed design of a system with weights of its own read from the weights file (``systems.<id>``): bad
    input, an :class:`InputError` naming the file, the system and its values; of any other system (or of values
    set in code, as a weights study's members), ``exc`` itself (the family's weights are checked by the preflight,
    :mod:`halfcar.control.preflight`)."""
    weights = point.case.weights
    if sys.id not in weights.from_file:
        return exc
    return InputError(weights.source, f"systems.{sys.id}", dict(weights.systems[sys.id]),
                      f"these weights give no usable LQR design for this vehicle ({exc}); rho4 and rhoR must be > 0")


def design(system: System | str, point: OperatingPoint, apart: Mapping[str, float] | None = None) -> Design:
    """The LQR preview controller of a system at an operating point (eqs 73-82).

    Parameters
    ----------
    system : System or str
        The system, or its id of the systems table (``"sa_ic_cr_la"``).
    point : OperatingPoint
        The case (its vehicle, road, weights and readings) at a speed: ``case.at(20.0)``.
    apart : mapping of str to float, optional
        Beyond the paper: single signals weighted apart from their pair (``{"RTD": 1e6}``, :func:`cost_matrices`).

    Returns
    -------
    Design
        The gains, the design model and the synthesis checks.

    Raises
    ------
    ValueError
        For the passive system, which has no controller.
    SynthesisError
        When the weights admit no stabilising Riccati solution (its message names the system and speed).
    InputError
        The same for a system with weights of its own (the weights file's ``systems.<id>``): bad input.
    """
    sys = get(system)
    try:
        return _design(sys, point, apart)
    except SynthesisError as exc:
        raise own_weights_error(sys, point, exc) from None


def _design(sys: System, point: OperatingPoint, apart: Mapping[str, float] | None = None) -> Design:
    if not sys.controlled:
        raise ValueError("the passive system has no controller to design")
    readings = point.case.readings
    w = point.case.weights_of(sys)
    model = design_model(sys, point)
    Q, R, N = cost_matrices(model, w, readings, apart)
    context = f"{sys.id} at {point.speed:g} m/s"
    sol = lqr(model.A, model.B, Q, R, N, context=context)
    K2 = np.linalg.solve(R, model.B.T)
    return Design(sys, point, model, Q, R, N, sol.P, sol.K, K2, sol.Ac, sol.checks, readings, w)


EXOGENOUS_STATES = ROAD_STATES + (PADE_PREFIX,)  # road filters and Padé delay states: driven by the noise, never by u


def designs_over_speeds(system: System | str, points: Sequence[OperatingPoint]) -> dict[float, Design]:
    """Designs of ``system`` at each of ``points`` (of one case), by speed (m/s), one Riccati solution shared by all.

    The design model is block triangular: the plant (with its HPA filter and
    integral states) does not depend on the speed, and the exogenous states
    (road filters, Padé delay) are driven by the noise alone. So the plant block
    ``P_pp`` of the Riccati solution, and the feedback gain on the plant, are
    the same at every speed; at each speed only the coupling ``P_pe`` (a
    Sylvester equation) and ``P_ee`` (a Lyapunov equation) are solved:

        A_cp' P_pe + P_pe A_ee + P_pp A_pe + Q_pe - K_p' N_e' = 0,   A_cp = A_pp - B_p K_p,
        A_ee' P_ee + P_ee A_ee + A_pe' P_pe + P_pe' A_pe + Q_ee - K_e' R K_e = 0,

    with ``K = R^-1 (B'P + N')``. Each design carries the usual checks (the
    Riccati residual of the whole ``P`` included).
    """
    sys = get(system)
    try:
        return _designs_over_speeds(sys, points)
    except SynthesisError as exc:
        raise own_weights_error(sys, points[0], exc) from None


def _designs_over_speeds(sys: System, points: Sequence[OperatingPoint]) -> dict[float, Design]:
    if not sys.controlled:
        raise ValueError("the passive system has no controller to design")
    if len({id(p.case) for p in points}) > 1:
        raise ValueError("designs over speeds share one case: the points must be of the same case")
    out: dict[float, Design] = {}
    plant_block = None
    for point in points:
        readings, w, speed = point.case.readings, point.case.weights_of(sys), point.speed
        model = design_model(sys, point)
        Q, R, N = cost_matrices(model, w, readings)
        e = np.array([s.startswith(EXOGENOUS_STATES) for s in model.states])
        p = ~e
        A, B = model.A, model.B
        if np.any(B[e]) or np.any(A[np.ix_(e, p)]):
            raise SynthesisError(f"{sys.id}: the exogenous states are not exogenous; design at each speed instead")
        context = f"{sys.id} at {speed:g} m/s"
        if plant_block is None:
            plant_block = lqr(A[np.ix_(p, p)], B[p], Q[np.ix_(p, p)], R, N[p], context=context)
        Ppp, Kp = plant_block.P, plant_block.K
        Acp = A[np.ix_(p, p)] - B[p] @ Kp
        Ape, Aee = A[np.ix_(p, e)], A[np.ix_(e, e)]
        Ppe = sla.solve_sylvester(Acp.T, Aee, -(Ppp @ Ape + Q[np.ix_(p, e)] - Kp.T @ N[e].T))
        Ke = np.linalg.solve(R, B[p].T @ Ppe + N[e].T)
        rhs = Ape.T @ Ppe + Ppe.T @ Ape + Q[np.ix_(e, e)] - Ke.T @ R @ Ke
        Pee = sla.solve_continuous_lyapunov(Aee.T, -0.5 * (rhs + rhs.T))
        P = np.zeros_like(A)
        P[np.ix_(p, p)], P[np.ix_(p, e)], P[np.ix_(e, p)], P[np.ix_(e, e)] = Ppp, Ppe, Ppe.T, 0.5 * (Pee + Pee.T)
        K = np.linalg.solve(R, B.T @ P + N.T)
        Ac = A - B @ K
        checks = dict(plant_block.checks, riccati_residual=riccati_residual(A, B, Q, R, N, P),
                      max_real_closed_loop=float(np.linalg.eigvals(Ac).real.max()), P_min_eig=float(np.linalg.eigvalsh(P)[0]))
        if checks["max_real_closed_loop"] >= 0 or checks["riccati_residual"] > 1e-8:
            raise SynthesisError(f"{context}: the speed-reused design fails its checks ({checks})")
        out[speed] = Design(sys, point, model, Q, R, N, P, K, np.linalg.solve(R, B.T), Ac, checks, readings, w)
    return out
