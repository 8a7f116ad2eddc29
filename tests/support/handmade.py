"""Closed loops of the systems of the systems table, assembled by hand from tests/support/independent.py.

Nothing here imports halfcar: the models are independent.py's hand-typed
matrices, the system ids are parsed here (``passive``, ``{sa,fa}_ic[_cr|_crx][_la]``),
and the package's state names of independent.py's state order are typed here
too (:func:`state_names`), so a package design's gains can be moved onto the
hand-typed model by name (:func:`package_loop`) and a swapped or misnamed state
shows up as a disagreement.

Two ways to get the gains of a loop:

* :func:`independent_loop`: the LQR of independent.py (``lqr_design``) on the
  hand-typed design model, the whole chain independent of the package;
* :func:`package_loop`: the package design's ``K1`` and ``P``, reordered by state
  name, wired to the hand-typed model: the closed-loop assembly (``A - B K1``,
  the preview kernel ``(A_d - B_d K1)'``, ``H = P D_c``, ``G = B K2``) is then
  the only thing under test.

Either loop gives PSDs through ``independent.closed_loop_psd`` (:func:`psd`) or
the complex response per unit noise on each channel (:func:`response`), with
the preview vector of eq 83 from ``independent.preview_vector`` (Van Loan
``expm`` per frequency). Also here: the raw a_d row of the slow-active car
(:func:`slow_active_ad_row`), and the cost of eq 74 with look-ahead preview,
from the wide-band PSDs (:func:`wide_band_lq_cost`) and in closed form
(:func:`preview_cost`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from . import independent as ind

RIGID = ("theta", "theta_dot", "x", "x_dot", "x1", "x1_dot", "x2", "x2_dot")  # independent.rigid
ACTUATOR = ("x3", "x3_dot", "x4", "x4_dot", "lpf1", "lpf1_dot", "lpf2", "lpf2_dot")  # x3.., u1', u1'_dot, u2', u2'_dot of eq 29
EXOGENOUS = ("xo1", "xo2", "q1", "q2")
INTEGRALS = ("p1", "p2")
PADE = ("pade1", "pade2")  # eta of eq 65
CRITERIA = ("FTD", "RTD", "FSD", "RSD", "HPA")
INPUTS = ("u1", "u2")


@dataclass(frozen=True)
class Spec:
    """What a system id says: plant family, wheelbase preview (none, pade, exact) and look-ahead."""

    plant: str
    wheelbase: str
    look_ahead: bool

    @property
    def controlled(self) -> bool:
        return self.plant != "passive"


def spec(system_id: str) -> Spec:
    """Parse ``passive`` or ``{sa,fa}_ic[_cr|_crx][_la]`` (the ids of the systems table)."""
    if system_id == "passive":
        return Spec("passive", "none", False)
    parts = system_id.split("_")
    family = {"sa": "slow_active", "fa": "fully_active"}[parts[0]]
    if parts[1] != "ic" or not set(parts[2:]) <= {"cr", "crx", "la"}:
        raise ValueError(f"no hand-made model of {system_id!r}")
    wheelbase = "pade" if "cr" in parts else "exact" if "crx" in parts else "none"
    return Spec(family, wheelbase, parts[-1] == "la")


def state_names(s: Spec) -> tuple[str, ...]:
    """The package's names of the states of independent.py's model of ``s``, in independent.py's order."""
    plant = RIGID + ACTUATOR if s.plant == "slow_active" else RIGID
    return plant + EXOGENOUS + (INTEGRALS if s.controlled else ()) + (PADE if s.wheelbase == "pade" else ())


def road_of(s: Spec, evaluation: str) -> str:
    """independent.closed_loop_psd's road for an evaluation mode (paper, pade, exact) of halfcar.analysis.evaluation.

    paper: each design on its own design road (independent inputs without wheelbase preview, the Padé road
    for Padé designs, the exact road for the exact-delay law), the passive car on the Padé road."""
    if evaluation != "paper":
        return evaluation
    if not s.controlled or s.wheelbase == "pade":
        return "pade"
    return "exact" if s.wheelbase == "exact" else "independent"


def weights_dict(w) -> dict:
    """rho1..rhoR of a weights object or mapping."""
    return {k: float(w[k] if isinstance(w, dict) else getattr(w, k)) for k in ("rho1", "rho2", "rho3", "rho4", "rhoR")}


@dataclass
class HandLoop:
    """A system on the hand-typed models: ``truth`` and ``design`` are (A, B, D, rows) of independent.py."""

    spec: Spec
    names: tuple[str, ...]
    truth: tuple
    design: tuple
    tau: float
    K1: np.ndarray | None = None
    P: np.ndarray | None = None
    rhoR: float | None = None

    @property
    def K2(self) -> np.ndarray:
        return self.design[1].T / self.rhoR  # eq 80 with R = rho_R I (no weighted signal depends on u)

    @property
    def Ac_design(self) -> np.ndarray:
        A, B = self.design[:2]
        return A - B @ self.K1

    def preview(self, preview_time: float) -> list:
        """(H, T, channel) terms of eq 83: look-ahead on the design's noises over t_p; the exact-delay law
        previews the rear noise over t_p + tau from the front road."""
        if not self.spec.controlled:
            return []
        D = self.design[2]
        tp = float(preview_time) if self.spec.look_ahead else 0.0
        terms = []
        if tp > 0 and self.spec.wheelbase == "none":  # both noises over the same window: one expm per frequency
            terms.append((self.P @ D, tp, (0, 1)))
        elif tp > 0:
            terms.append((self.P @ D[:, 0], tp, 0))
        if self.spec.wheelbase == "exact":
            terms.append((self.P @ D[:, 1], tp + self.tau, 1))
        return terms

    def outputs(self, names=CRITERIA) -> tuple[dict, dict]:
        """Rows over the states and over u of the named outputs (criteria, integrals p1, p2, inputs u1, u2)."""
        rows, n = self.truth[3], len(self.names)
        x_rows = {k: (np.zeros(n) if k in INPUTS else rows[k]) for k in names}
        u_rows = {k: np.eye(2)[INPUTS.index(k)] for k in names if k in INPUTS}
        return x_rows, u_rows


def models(system_id: str, p: dict, alpha: float, v: float) -> HandLoop:
    """The hand-typed design and truth models of a system (no gains yet)."""
    s = spec(system_id)
    tau = (p["a"] + p["b"]) / v
    if s.plant == "slow_active":
        base = ind.slow_active_augmented(p, alpha, v)
    else:
        base = ind.augmented(p, alpha, v, plant=s.plant)
    if s.wheelbase == "pade":
        design, truth = ind.pade2_design_model(*base, tau), ind.pade2_truth_model(*base, tau)
    else:
        design = truth = base
    names = state_names(s)
    assert len(names) == truth[0].shape[0] == design[0].shape[0], (system_id, len(names), truth[0].shape)
    return HandLoop(s, names, truth, design, tau)


def independent_loop(system_id: str, p: dict, w, alpha: float, v: float, rows=None) -> HandLoop:
    """The system with independent.py's LQR on the hand-typed design model (``rows`` overrides the weighted rows)."""
    loop = models(system_id, p, alpha, v)
    if loop.spec.controlled:
        w = weights_dict(w)
        A, B, _, design_rows = loop.design
        loop.K1, loop.P = ind.lqr_design(A, B, rows if rows is not None else design_rows, w)
        loop.rhoR = w["rhoR"]
    return loop


def reorder(design_states, names) -> np.ndarray:
    """Indices of ``names`` among ``design_states`` (every name must be there, once)."""
    design_states = list(design_states)
    if sorted(design_states) != sorted(names):
        raise AssertionError(f"state names differ: {sorted(set(design_states) ^ set(names))}")
    return np.array([design_states.index(k) for k in names])


def package_loop(system_id: str, p: dict, alpha: float, v: float, design) -> HandLoop:
    """The hand-typed models with a package design's K1 and P, moved onto independent.py's state order by name."""
    loop = models(system_id, p, alpha, v)
    idx = reorder(design.model.states, loop.names)
    assert tuple(design.model.inputs) == INPUTS
    loop.K1 = np.asarray(design.K1)[:, idx]
    loop.P = np.asarray(design.P)[np.ix_(idx, idx)]
    loop.rhoR = float(design.weights.rhoR)
    return loop


def psd(loop: HandLoop, road: str, preview_time: float, alpha: float, sigma2: float, v: float, f_hz,
        outputs=CRITERIA) -> dict:
    """independent.closed_loop_psd of the loop on ``road`` (HPA in g^2 per rad/s)."""
    A, B, D, _ = loop.truth
    x_rows, u_rows = loop.outputs(outputs)
    if not loop.spec.controlled:
        return ind.closed_loop_psd(A, B, D, np.zeros((2, A.shape[0])), x_rows, road=road, tau=loop.tau,
                                   alpha=alpha, sigma2=sigma2, v=v, f_hz=f_hz)
    terms = loop.preview(preview_time)
    return ind.closed_loop_psd(A, B, D, loop.K1, x_rows, Cu=u_rows, preview=terms or None, road=road, tau=loop.tau,
                               alpha=alpha, sigma2=sigma2, v=v, f_hz=f_hz, Ac_design=loop.Ac_design, K2=loop.K2)


def response(loop: HandLoop, preview_time: float, omega, outputs=CRITERIA) -> np.ndarray:
    """``Y[f, output, channel]`` per unit white noise on (xi_f, xi_r), outputs in SI (HPA in m/s^2).

    ``x = (jwI - (A - B K1))^-1 (D - B K2 r)``, ``y = (C - C_u K1) x - C_u K2 r``, with
    ``r = sum_c preview_vector((A_d - B_d K1), H_c, T_c, w) xi_c`` (eq 83-85), every matrix from independent.py."""
    A, B, D, _ = loop.truth
    x_rows, u_rows = loop.outputs(outputs)
    C = np.array([x_rows[k] for k in outputs])
    Cu = np.array([u_rows.get(k, np.zeros(2)) for k in outputs])
    omega = np.asarray(omega, dtype=float)
    n, nch = A.shape[0], D.shape[1]
    K1 = loop.K1 if loop.spec.controlled else np.zeros((2, n))
    Acl, Ccl = A - B @ K1, C - Cu @ K1
    terms = loop.preview(preview_time)
    R = np.zeros((omega.size, n, nch), dtype=complex)
    for H, T, channels in terms:
        r = ind.preview_vector(loop.Ac_design, H, T, omega)
        for j, c in enumerate(np.atleast_1d(channels)):
            R[:, :, c] += r[:, :, j]
    Y = np.empty((omega.size, len(outputs), nch), dtype=complex)
    for i, w in enumerate(omega):
        rhs = D.astype(complex)
        if terms:
            ff = loop.K2 @ R[i]
            rhs = rhs - B @ ff
        Y[i] = Ccl @ np.linalg.solve(1j * w * np.eye(n) - Acl, rhs)
        if terms:
            Y[i] -= Cu @ ff
    return Y


def slow_active_ad_row(p: dict) -> tuple[np.ndarray, np.ndarray]:
    """The driver acceleration a_d = x'' - d theta'' (eq 55-57, seat behind the CG) of the slow-active car as rows
    over the 22 states of independent.slow_active_augmented and over u, from the heave and pitch rows of eqs 12-13."""
    As, Bs, Ds = ind.slow_active_plant(p)
    d = p["d"]
    cx = np.zeros(22)
    cx[:16] = As[ind.XD] - d * As[ind.THD]
    cx[ind.XO1:ind.XO2 + 1] = Ds[ind.XD] - d * Ds[ind.THD]
    return cx, Bs[ind.XD] - d * Bs[ind.THD]


LQ_OUTPUTS = ("FTD", "RTD", "FSD", "RSD", "HPA", "p1", "p2", "u1", "u2")


def wide_band_lq_cost(loop: HandLoop, road: str, preview_time: float, alpha: float, sigma2: float, v: float, w,
                      f_hz) -> float:
    """independent.lq_cost of the loop's PSDs on the wide grid ``f_hz`` (Hz), plus the tail beyond it.

    Above the grid every weighted signal falls off at least like 1/w^2 (the road filter's xo ~ 1/w reaches the
    tyre deflections and, through K1, the inputs), so the tail of each PSD is taken as ``S(w_max) w_max``."""
    S = psd(loop, road, preview_time, alpha, sigma2, v, f_hz, outputs=LQ_OUTPUTS)
    w_max = 2.0 * np.pi * float(np.asarray(f_hz)[-1])
    flat = {k: np.full(3, s[-1] * w_max) for k, s in S.items()}  # integrates to s[-1] w_max over [0, 1] rad/s
    return ind.lq_cost(f_hz, S, weights_dict(w)) + ind.lq_cost(np.array([0.0, 0.5, 1.0]) / (2.0 * np.pi), flat,
                                                               weights_dict(w))


def preview_cost(loop: HandLoop, preview_time: float, intensity: float) -> float:
    """The cost of eq 74 of look-ahead preview over t_p on the design road, in closed form.

    For the design model driven by white noise of intensity W (no cross weight in u, R = rho_R I) and the preview law
    of eq 78-83, the cost is the no-preview one less what the preview recovers:
    ``J(t_p) = W tr(D'PD) - W tr(D'P X(t_p) P D)``, ``X(t_p) = int_0^t_p e^{A_c s} B R^-1 B' e^{A_c' s} ds``
    (the standard result of LQ preview of white noise; e.g. Hac, Vehicle System Dynamics 21, 1992), with
    ``X(t_p) = X_inf - e^{A_c t_p} X_inf e^{A_c' t_p}`` and ``A_c X_inf + X_inf A_c' + B R^-1 B' = 0`` (only decaying
    exponentials). P, A_c, B, D from the loop (independent.py's design model)."""
    _, B, D, _ = loop.design
    Ac, P = loop.Ac_design, loop.P
    M = B @ B.T / loop.rhoR
    X_inf = sla.solve_continuous_lyapunov(Ac, -M)
    E = sla.expm(Ac * float(preview_time))
    X = X_inf - E @ X_inf @ E.T
    return float(intensity * (np.trace(D.T @ P @ D) - np.trace(D.T @ P @ X @ P @ D)))
