"""An independent implementation for cross-checks, written from the paper's
equations with hand-typed matrices and no halfcar model code (numpy and scipy only).

Passive / fully active car (`rigid`, `augmented`): states theta, theta', x,
x', x1, x1', x2, x2'; then road xo1, xo2; HPA filter q1, q2; integrals p1,
p2. Slow-active car (`slow_active_plant`, `slow_active_augmented`): the 16
states of eq 29, then xo1, xo2, q1, q2, p1, p2 (eq 60); Padé states, when
used, come last (eq 72). Seat d behind the CG (a_d = x'' - d theta''), pitch
positive nose up. SI units throughout; frequencies in Hz where a name says
f_hz, rad/s otherwise; PSDs one-sided in rad/s; HPA reported in g.
"""

import numpy as np
import scipy.linalg as sla
from scipy.integrate import simpson

G = 9.81


def rigid(p, springs=True):
    """Rigid half car of eqs 2-11 (8 states theta, theta', x, x', x1, x1', x2, x2').

    springs=True: the passive car (spring and damper, x3 = x_a, x4 = x_b).
    springs=False: the ideal fully active car (section 2.4), springs and
    dampers removed. Returns (A 8x8, Bf 8x2 for forces u1, u2 in N taking the
    place of F_a, F_b of eqs 2-5 (tensions: positive pulls body and wheel
    together), Dw 8x2 for road displacements xo1, xo2 in m).
    """
    a, b, m, I, m1, m2 = p["a"], p["b"], p["m"], p["I"], p["m1"], p["m2"]
    k1, k2, c1, c2 = (p["k1"], p["k2"], p["c1"], p["c2"]) if springs else (0.0, 0.0, 0.0, 0.0)
    kt1, kt2 = p["kt1"], p["kt2"]
    A = np.zeros((8, 8))
    A[0, 1] = A[2, 3] = A[4, 5] = A[6, 7] = 1.0
    # eq 13 (pitch), eq 12 (heave), eq 14-15 (wheels) with x3 = x_a, x4 = x_b
    A[1] = [(-a * a * k1 - b * b * k2) / I, (-a * a * c1 - b * b * c2) / I,
            (-a * k1 + b * k2) / I, (-a * c1 + b * c2) / I, a * k1 / I, a * c1 / I, -b * k2 / I, -b * c2 / I]
    A[3] = [(-a * k1 + b * k2) / m, (-a * c1 + b * c2) / m, -(k1 + k2) / m, -(c1 + c2) / m, k1 / m, c1 / m, k2 / m, c2 / m]
    A[5] = [a * k1 / m1, a * c1 / m1, k1 / m1, c1 / m1, -(k1 + kt1) / m1, -c1 / m1, 0, 0]
    A[7] = [-b * k2 / m2, -b * c2 / m2, k2 / m2, c2 / m2, 0, 0, -(k2 + kt2) / m2, -c2 / m2]
    Dw = np.zeros((8, 2))
    Dw[5, 0], Dw[7, 1] = kt1 / m1, kt2 / m2
    Bf = np.zeros((8, 2))  # forces u1 (front), u2 (rear) in place of F_a, F_b (eq 2-5)
    Bf[1] = [-a / I, b / I]
    Bf[3] = [-1 / m, -1 / m]
    Bf[5, 0], Bf[7, 1] = 1 / m1, 1 / m2
    return A, Bf, Dw


def matched_eigenvalues(A, B):
    """The eigenvalues of A and of B, paired by nearest (an assignment, not a sort: close pairs may swap order)."""
    from scipy.optimize import linear_sum_assignment

    a, b = np.linalg.eigvals(A), np.linalg.eigvals(B)
    rows, cols = linear_sum_assignment(np.abs(a[:, None] - b[None, :]))
    return a[rows], b[cols]


def passive_modes(p):
    """Sorted (natural frequency rad/s, damping ratio) of the passive car (Table 4)."""
    A, _, _ = rigid(p)
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    return sorted((abs(l), -l.real / abs(l)) for l in lam)


def augmented(p, alpha, v, plant="passive"):
    """[plant; xo1, xo2; q1, q2; (p1, p2)] with inputs u and noises (xi_f, xi_r).

    plant: "passive" (no inputs, no integrals) or "fully_active" (forces u in
    N; a_d then depends on u and drives the HPA filter with its u terms,
    eq 54: B[q2] = c_u). Road filter eq 39/42, HPA filter eq 58, integrals
    eq 76. rows: FTD, RTD, FSD, RSD (m), HPA (m/s^2), and p1, p2 when
    controlled. Returns (A, B, D, rows).
    """
    A8, Bf, Dw = rigid(p, springs=(plant == "passive"))
    ctrl = plant != "passive"
    n = 8 + 4 + (2 if ctrl else 0)
    A = np.zeros((n, n))
    B = np.zeros((n, 2))
    D = np.zeros((n, 2))
    A[:8, :8] = A8
    A[:8, 8:10] = Dw
    if ctrl:
        B[:8] = Bf
    A[8, 8] = A[9, 9] = -alpha * v
    D[8, 0] = D[9, 1] = 1.0
    d = p["d"]
    ad_x = np.zeros(n)
    ad_x[:8] = A8[3] - d * A8[1]
    ad_x[8:10] = Dw[3] - d * Dw[1]
    ad_u = (Bf[3] - d * Bf[1]) if ctrl else np.zeros(2)
    A[10, 11] = 1.0
    A[11, 10], A[11, 11] = -1200.0, -50.0
    A[11] += ad_x
    B[11] += ad_u
    rows = {
        "FTD": np.eye(n)[4] - np.eye(n)[8],
        "RTD": np.eye(n)[6] - np.eye(n)[9],
        "FSD": np.eye(n)[2] + p["a"] * np.eye(n)[0] - np.eye(n)[4],
        "RSD": np.eye(n)[2] - p["b"] * np.eye(n)[0] - np.eye(n)[6],
        "HPA": 500.0 * np.eye(n)[10] + 50.0 * np.eye(n)[11],
    }
    if ctrl:
        A[12] = rows["FSD"]
        A[13] = rows["RSD"]
        rows["p1"], rows["p2"] = np.eye(n)[12], np.eye(n)[13]
    return A, B, D, rows


def rms_exact_delay(A, D, rows, alpha, sigma2, v, L, f_hz):
    """RMS over the frequency grid f_hz with rear input = front delayed by L / v (trapezoid in w).

    A, D: a closed (or passive) loop with noise columns (xi_f, xi_r); L in m.
    Returns {criterion: RMS}, m and g (HPA); the integral rows p1, p2 are skipped.
    """
    w = 2 * np.pi * np.asarray(f_hz)
    SQ = 2 * alpha * v * sigma2 / np.pi
    tau = L / v
    out = {}
    n = A.shape[0]
    H = np.array([np.linalg.solve(1j * wi * np.eye(n) - A, D @ np.array([1.0, np.exp(-1j * wi * tau)])) for wi in w])
    for name, c in rows.items():
        if name.startswith("p"):
            continue
        S = SQ * np.abs(H @ c) ** 2
        out[name] = np.sqrt(np.trapezoid(S, w)) / (G if name == "HPA" else 1.0)
    return out


# ---------------------------------------------------------------------------
# Slow-active half car (paper section 2.3)
# ---------------------------------------------------------------------------
# State indices of eq 29 (x_s, 16 states), then of eq 60 (x_sa, 22 states).
TH, THD, X, XD, X1, X1D, X2, X2D, X3, X3D, X4, X4D, U1F, U1FD, U2F, U2FD = range(16)
XO1, XO2, Q1, Q2, P1, P2 = range(16, 22)


def slow_active_plant(p):
    """Slow-active plant of eqs 12-15 and 25-28 (eq 31): x_s' = A x_s + B u + D w.

    p: the keys of data/paper/vehicle.yaml in SI units (omega_c_hz in Hz, so
    omega_c = 2 pi omega_c_hz rad/s). State order of eq 29 (m, rad, m/s,
    rad/s): theta, theta', x, x', x1, x1', x2, x2', x3, x3', x4, x4', u1',
    u1'_dot, u2', u2'_dot. Inputs u = [u1, u2]: displacement demands (m) of the
    front / rear actuator (u'' = x_a - x3, eq 18). Disturbances w = [xo1, xo2]:
    road displacement under the front / rear wheel (m).
    Returns (A 16x16, B 16x2, D 16x2).
    """
    a, b, m, I, m1, m2 = p["a"], p["b"], p["m"], p["I"], p["m1"], p["m2"]
    k1, k2, kt1, kt2, c1, c2 = p["k1"], p["k2"], p["kt1"], p["kt2"], p["c1"], p["c2"]
    wc, z = 2.0 * np.pi * p["omega_c_hz"], p["zeta_c"]
    wc2 = wc * wc
    Ca, Cab, Cb = 1 / m + a * a / I, 1 / m - a * b / I, 1 / m + b * b / I  # below eq 26
    A = np.zeros((16, 16))
    B = np.zeros((16, 2))
    D = np.zeros((16, 2))
    A[TH, THD] = A[X, XD] = A[X1, X1D] = A[X2, X2D] = A[X3, X3D] = A[X4, X4D] = A[U1F, U1FD] = A[U2F, U2FD] = 1.0
    # columns: theta, theta', x, x', x1, x1', x2, x2', x3, x3', x4, x4', u1', u1'_dot, u2', u2'_dot
    A[THD] = [0.0, (-a * a * c1 - b * b * c2) / I, 0.0, (-a * c1 + b * c2) / I, a * k1 / I, a * c1 / I, -b * k2 / I, -b * c2 / I, -a * k1 / I, 0.0, b * k2 / I, 0.0, 0.0, 0.0, 0.0, 0.0]  # eq 13
    A[XD] = [0.0, (-a * c1 + b * c2) / m, 0.0, -(c1 + c2) / m, k1 / m, c1 / m, k2 / m, c2 / m, -k1 / m, 0.0, -k2 / m, 0.0, 0.0, 0.0, 0.0, 0.0]  # eq 12
    A[X1D] = [0.0, a * c1 / m1, 0.0, c1 / m1, -(k1 + kt1) / m1, -c1 / m1, 0.0, 0.0, k1 / m1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]  # eq 14
    A[X2D] = [0.0, -b * c2 / m2, 0.0, c2 / m2, 0.0, 0.0, -(k2 + kt2) / m2, -c2 / m2, 0.0, 0.0, k2 / m2, 0.0, 0.0, 0.0, 0.0, 0.0]  # eq 15
    A[X3D] = [a * wc2, 2 * a * z * wc - a * c1 * Ca + b * c2 * Cab, wc2, 2 * z * wc - c1 * Ca - c2 * Cab,  # eq 25
              k1 * Ca, c1 * Ca, k2 * Cab, c2 * Cab, -(wc2 + k1 * Ca), -2 * z * wc, -k2 * Cab, 0.0, -wc2, 0.0, 0.0, 0.0]
    A[X4D] = [-b * wc2, -(2 * b * z * wc + a * c1 * Cab - b * c2 * Cb), wc2, 2 * z * wc - c1 * Cab - c2 * Cb,  # eq 26
              k1 * Cab, c1 * Cab, k2 * Cb, c2 * Cb, -k1 * Cab, 0.0, -(wc2 + k2 * Cb), -2 * z * wc, 0.0, 0.0, -wc2, 0.0]
    A[U1FD, U1F], A[U1FD, U1FD], B[U1FD, 0] = -wc2, -2 * z * wc, wc2  # eq 27
    A[U2FD, U2F], A[U2FD, U2FD], B[U2FD, 1] = -wc2, -2 * z * wc, wc2  # eq 28
    D[X1D, 0], D[X2D, 1] = kt1 / m1, kt2 / m2  # eq 14-15, tyre forces (eq 8-9)
    return A, B, D


def slow_active_augmented(p, alpha, v):
    """Design model of eqs 59-61: x_sa' = A x_sa + B u + D xi, 22 states.

    State order [x_s (16, eq 29); xo1, xo2 (m); q1, q2 (HPA filter); p1, p2
    (m s)]. alpha in 1/m, v in m/s. Noises xi = (xi_f, xi_r) (m/s) drive the
    road filters xo' = -alpha v xo + xi (eq 39, 42-45), independent here.
    Driver acceleration a_d = x'' - d theta'' (seat d behind the CG, pitch
    positive nose up); it has no direct u term for this car. HPA filter eq 58;
    integrals p' = [x_a - x1, x_b - x2] (eq 32, 76).
    Returns (A, B, D, rows); rows maps FTD, RTD, FSD, RSD (m), HPA (m/s^2),
    p1, p2 to row vectors over the 22 states.
    """
    As, Bs, Ds = slow_active_plant(p)
    a, b, d = p["a"], p["b"], p["d"]
    n = 22
    A = np.zeros((n, n))
    B = np.zeros((n, 2))
    D = np.zeros((n, 2))
    A[:16, :16], A[:16, XO1:XO2 + 1], B[:16] = As, Ds, Bs  # first block row of eq 61
    A[XO1, XO1] = A[XO2, XO2] = -alpha * v  # A_w = -alpha v I, eq 44
    D[XO1, 0] = D[XO2, 1] = 1.0  # b_w = I, eq 45
    # a_d = c_x x + c_u u (eq 55-57, project reading: heave - d * pitch), over the 22 states
    cx = np.zeros(n)
    cx[:16] = As[XD] - d * As[THD]
    cx[XO1:XO2 + 1] = Ds[XD] - d * Ds[THD]  # zero for this car: the road reaches the body through the springs
    cu = Bs[XD] - d * Bs[THD]  # zero for this car
    # HPA filter, eq 53-54 and 58: q1' = q2, q2' = -1200 q1 - 50 q2 + a_d
    A[Q1, Q2] = 1.0
    A[Q2, Q1], A[Q2, Q2] = -1200.0, -50.0
    A[Q2] += cx
    B[Q2] += cu
    e = np.eye(n)
    rows = {
        "FTD": e[X1] - e[XO1],  # eq 75
        "RTD": e[X2] - e[XO2],
        "FSD": e[X] + a * e[TH] - e[X1],  # eq 76 with x_a = x + a theta (eq 10)
        "RSD": e[X] - b * e[TH] - e[X2],  # x_b = x - b theta (eq 11)
        "HPA": 500.0 * e[Q1] + 50.0 * e[Q2],  # a_p = h_q' q, eq 52, 58
        "p1": e[P1],
        "p2": e[P2],
    }
    A[P1], A[P2] = rows["FSD"], rows["RSD"]  # p' = S x_s, eq 32-33 read as eq 76
    return A, B, D, rows


# ---------------------------------------------------------------------------
# LQR of eqs 74-82
# ---------------------------------------------------------------------------
def cost_matrices(rows, w, n_inputs=2, rows_u=None):
    """Q, R, N of eq 77 for J = E[rho1 HPA^2 + rho2 (FTD^2 + RTD^2) + rho3 (FSD^2 + RSD^2) + rho4 (p1^2 + p2^2) + rhoR u'u].

    w: rho1..rho4, rhoR (other keys ignored). rows: output rows over the
    states; rows_u (optional): their rows over u. None of the weighted outputs
    depends on u for either car (the fully active a_d does, but HPA = h_q' q
    does not), so by default N = 0 and R = rhoR I.
    """
    terms = (("HPA", w["rho1"]), ("FTD", w["rho2"]), ("RTD", w["rho2"]), ("FSD", w["rho3"]), ("RSD", w["rho3"]),
             ("p1", w["rho4"]), ("p2", w["rho4"]))
    n = len(rows["FTD"])
    Q, N, R = np.zeros((n, n)), np.zeros((n, n_inputs)), w["rhoR"] * np.eye(n_inputs)
    for name, rho in terms:
        cx = np.asarray(rows[name], dtype=float)
        cu = np.zeros(n_inputs) if rows_u is None or name not in rows_u else np.asarray(rows_u[name], dtype=float)
        Q += rho * np.outer(cx, cx)
        N += rho * np.outer(cx, cu)
        R += rho * np.outer(cu, cu)
    return Q, R, N


def lqr_design(A, B, rows, w, rows_u=None):
    """LQR of eqs 79-81: returns (K1, P) with u = -K1 x, K1 = R^-1 (N' + B' P).

    Works for any of the augmented models here (fully active, slow-active,
    with or without Padé states); see cost_matrices for the weights.
    """
    Q, R, N = cost_matrices(rows, w, B.shape[1], rows_u)
    P = sla.solve_continuous_are(A, B, Q, R, s=N)
    P = 0.5 * (P + P.T)
    return np.linalg.solve(R, N.T + B.T @ P), P


# ---------------------------------------------------------------------------
# Wheelbase delay: second-order Padé states (section 2.7)
# ---------------------------------------------------------------------------
def pade2_matrices(tau):
    """A_eta, B_eta, C_eta of eq 65 with a0 = 12 / tau^2, a1 = 6 / tau (tau in s); xi_r = C_eta eta + xi_f (eq 64)."""
    a0, a1 = 12.0 / tau**2, 6.0 / tau
    return np.array([[0.0, 1.0], [-a0, -a1]]), np.array([-2.0 * a1, 6.0 * a0]), np.array([1.0, 0.0])


def _pad_rows(rows, k):
    return {name: np.concatenate([np.asarray(r, dtype=float), np.zeros(k)]) for name, r in rows.items()}


def pade2_design_model(A, B, D, rows, tau):
    """Design model with wheelbase preview, eqs 69-72.

    A, B, D, rows: a model with noises (xi_f, xi_r) in the two columns of D
    (D_F, D_R of eq 69). Two Padé states eta are appended (last), and the rear
    noise is eliminated: A_sc = [[A, D_R C_eta], [0, A_eta]], B_sc = [B; 0],
    D_sc = [D_F + D_R; B_eta] (one column, xi_f). tau = L / v in s.
    Returns (A_sc, B_sc, D_sc (n+2 x 1), rows padded with zeros).
    """
    Ae, Be, Ce = pade2_matrices(tau)
    n = A.shape[0]
    Asc = np.zeros((n + 2, n + 2))
    Asc[:n, :n] = A
    Asc[:n, n:] = np.outer(D[:, 1], Ce)  # D_R C_eta
    Asc[n:, n:] = Ae
    Bsc = np.vstack([B, np.zeros((2, B.shape[1]))])
    Dsc = np.concatenate([D[:, 0] + D[:, 1], Be])[:, None]  # [D_F + D_R; B_eta]
    return Asc, Bsc, Dsc, _pad_rows(rows, 2)


def pade2_truth_model(A, B, D, rows, tau):
    """Evaluation model with the states of pade2_design_model.

    The Padé states are the controller's internal delay model, driven by xi_f
    only; the rear road filter is driven by its own true input xi_r. Noise
    columns (xi_f, xi_r). Feeding xi_r = Padé(s) xi_f gives the design model
    back; xi_r = exp(-s tau) xi_f is the exact road.
    Returns (A_t, B_t, D_t (n+2 x 2), rows padded with zeros).
    """
    Ae, Be, _ = pade2_matrices(tau)
    n = A.shape[0]
    At = np.zeros((n + 2, n + 2))
    At[:n, :n] = A
    At[n:, n:] = Ae
    Bt = np.vstack([B, np.zeros((2, B.shape[1]))])
    Dt = np.zeros((n + 2, 2))
    Dt[:n] = D
    Dt[n:, 0] = Be
    return At, Bt, Dt, _pad_rows(rows, 2)


# ---------------------------------------------------------------------------
# Look-ahead preview, eq 83, per frequency (Van Loan)
# ---------------------------------------------------------------------------
def preview_vector(Ac, H, T, omega):
    """r(jw) per unit noise, eq 83: integral_0^T exp(Ac' s) exp(j w s) ds H.

    Ac: closed-loop matrix A - B K1 of the design model; H: previewed input
    column(s) multiplied by the Riccati solution (H = P D_c); T: preview window (s);
    omega: rad/s (scalar or array). Each frequency is a separate
    scipy.linalg.expm of the Van Loan block [[M, I], [0, 0]] T with
    M = Ac' + j w I, whose top-right block is integral_0^T exp(M s) ds.
    Returns shape (F, n, k) for k columns of H (F = number of frequencies).
    """
    H = np.asarray(H, dtype=complex)
    if H.ndim == 1:
        H = H[:, None]
    n = Ac.shape[0]
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    out = np.empty((omega.size, n, H.shape[1]), dtype=complex)
    big = np.zeros((2 * n, 2 * n), dtype=complex)
    big[:n, n:] = np.eye(n)
    for i, wi in enumerate(omega):
        big[:n, :n] = Ac.T + 1j * wi * np.eye(n)
        out[i] = sla.expm(big * T)[:n, n:] @ H
    return out


# ---------------------------------------------------------------------------
# Output PSDs and RMS (section 3.3, eqs 84-89)
# ---------------------------------------------------------------------------
def road_psd_level(alpha, sigma2, v):
    """S_Q = 2 alpha v sigma2 / pi (eq 89): one-sided PSD of xi in rad/s, (m/s)^2 per rad/s."""
    return 2.0 * alpha * v * sigma2 / np.pi


def closed_loop_psd(A, B, D, K1, outputs, Cu=None, preview=None, road="exact", tau=None, alpha=None, sigma2=None,
                    v=None, f_hz=None, *, Ac_design=None, K2=None):
    """One-sided output PSDs (unit^2 per rad/s) of a state-feedback design on a road.

    A, B, D: evaluation (truth) model with noise columns (xi_f, xi_r) (or one
    column); K1: feedback gain, u = -K1 x - K2 r. outputs: {name: row over the
    states}; Cu: {name: row over u} for outputs that depend on u (e.g. u
    itself, or the fully active a_d). preview: list of (H, T, channel) terms,
    H = P D_c (column(s) over the design states), T the window (s), channel
    the noise index(es) (0 = xi_f, 1 = xi_r) each column of H previews; the
    feed-forward is r = sum preview_vector(Ac_design, H, T, w) xi_channel.
    Ac_design defaults to A - B K1 (right when the truth model is the design
    model); K2 = R^-1 B' must be given with preview.
    road: "exact" (xi_r = exp(-j w tau) xi_f), "pade" (second-order Padé of
    it), "independent" (xi_f, xi_r uncorrelated, each with PSD S_Q).
    tau in s, alpha 1/m, sigma2 m^2, v m/s; f_hz the frequencies (Hz).
    Returns {name: PSD array over f_hz}, in rad/s; HPA divided by 9.81 (g^2 per rad/s).
    """
    w = 2.0 * np.pi * np.asarray(f_hz, dtype=float)
    n, m = A.shape[0], B.shape[1]
    names = list(outputs)
    C = np.array([np.asarray(outputs[k], dtype=float) for k in names])
    Cuu = np.array([np.asarray((Cu or {}).get(k, np.zeros(m)), dtype=float) for k in names])
    Acl = A - B @ K1  # eq 84 with the feedback part of eq 78
    Ccl = C - Cuu @ K1
    nch = D.shape[1]
    # Y[f, o, c]: response of output o to a unit noise on channel c
    Y = np.empty((w.size, len(names), nch), dtype=complex)
    if preview:
        if K2 is None:
            raise ValueError("K2 = R^-1 B' is needed with preview")
        Acd = Acl if Ac_design is None else Ac_design
        R_prev = np.zeros((w.size, Acd.shape[0], nch), dtype=complex)
        for H, T, channel in preview:
            H = np.asarray(H, dtype=float)
            H = H[:, None] if H.ndim == 1 else H
            ch = np.atleast_1d(channel)
            r = preview_vector(Acd, H, T, w)  # (F, n, k)
            for j, c in enumerate(ch):
                R_prev[:, :, c] += r[:, :, j]
    I = np.eye(n)
    for i, wi in enumerate(w):
        rhs = D.astype(complex)
        if preview:
            ff = K2 @ R_prev[i]  # K2 r per unit noise, (m, nch)
            rhs = rhs - B @ ff
        X = np.linalg.solve(1j * wi * I - Acl, rhs)  # eq 85
        Y[i] = Ccl @ X
        if preview:
            Y[i] -= Cuu @ ff
    SQ = road_psd_level(alpha, sigma2, v)
    if nch == 1:
        S = SQ * np.abs(Y[:, :, 0]) ** 2
    elif road == "independent":
        S = SQ * (np.abs(Y[:, :, 0]) ** 2 + np.abs(Y[:, :, 1]) ** 2)
    else:
        if road == "exact":
            Gd = np.exp(-1j * w * tau)
        elif road == "pade":
            s = 1j * w * tau
            Gd = (12.0 - 6.0 * s + s**2) / (12.0 + 6.0 * s + s**2)
        else:
            raise ValueError(f"unknown road {road!r}")
        S = SQ * np.abs(Y[:, :, 0] + Gd[:, None] * Y[:, :, 1]) ** 2  # eq 86 with xi_r = G xi_f
    return {k: S[:, i] / (G**2 if k == "HPA" else 1.0) for i, k in enumerate(names)}


def riccati_residual(A, B, Q, R, N, P):
    """Largest entry of A'P + PA - (PB + N) R^-1 (B'P + N') + Q, relative to the largest entry of Q and of A'P."""
    G = P @ B + N
    res = A.T @ P + P @ A - G @ np.linalg.inv(R) @ G.T + Q
    return np.abs(res).max() / max(np.abs(Q).max(), np.abs(A.T @ P).max())


def rms(f_hz, S):
    """sqrt(integral S dw) with Simpson's rule in w = 2 pi f_hz (rad/s); S an array or a dict of arrays."""
    x = 2.0 * np.pi * np.asarray(f_hz, dtype=float)
    if isinstance(S, dict):
        return {k: float(np.sqrt(simpson(s, x=x))) for k, s in S.items()}
    return np.sqrt(simpson(S, x=x))


def lq_cost(f_hz, S, w):
    """Weighted sum of mean squares of eq 74 from PSDs S (as closed_loop_psd returns: HPA in g, u1, u2 in input units)."""
    ms = {k: float(simpson(s, x=2.0 * np.pi * np.asarray(f_hz, dtype=float))) for k, s in S.items()}
    return (w["rho1"] * ms["HPA"] * G**2 + w["rho2"] * (ms["FTD"] + ms["RTD"]) + w["rho3"] * (ms["FSD"] + ms["RSD"])
            + w["rho4"] * (ms["p1"] + ms["p2"]) + w["rhoR"] * (ms["u1"] + ms["u2"]))


# ---------------------------------------------------------------------------
# Exact-delay wheelbase preview for the fully active car
# ---------------------------------------------------------------------------
CRITERIA = ("FTD", "RTD", "FSD", "RSD", "HPA")


def exact_preview_psd(p, w, alpha, sigma2, v, t_p, f_hz, tau=None, rear_window=None, outputs=CRITERIA):
    """PSDs of the "exact-delay wheelbase preview" law on the exact road (fully active car).

    Feedback K1: FA+IC design on the independent-noise model of `augmented`
    (no Padé states). Feed-forward r = int_0^{t_p} e^{Ac' s} P D_F xi_f(t+s) ds
    + int_0^{T_r} e^{Ac' s} P D_R xi_r(t+s) ds, T_r = t_p + tau by default
    (rear_window overrides it), Ac = A - B K1, tau = (a + b) / v unless given
    (it is then both the window offset and the road delay). w: the
    fully_active weights. outputs may include p1, p2, u1, u2 (N).
    Returns {name: PSD over f_hz}, HPA in g.
    """
    A, B, D, rows = augmented(p, alpha, v, plant="fully_active")
    K1, P = lqr_design(A, B, rows, w)
    K2 = B.T / w["rhoR"]  # eq 80 with R = rhoR I
    Ac = A - B @ K1
    tau = (p["a"] + p["b"]) / v if tau is None else tau
    T_r = t_p + tau if rear_window is None else rear_window
    preview = [term for term in ((P @ D[:, 0], t_p, 0), (P @ D[:, 1], T_r, 1)) if term[1] > 0]
    n = A.shape[0]
    out_rows, out_u = {}, {}
    for k in outputs:
        if k in ("u1", "u2"):
            out_rows[k], out_u[k] = np.zeros(n), np.eye(2)[int(k[1]) - 1]
        else:
            out_rows[k] = rows[k]
    return closed_loop_psd(A, B, D, K1, out_rows, Cu=out_u, preview=preview or None, road="exact", tau=tau,
                           alpha=alpha, sigma2=sigma2, v=v, f_hz=f_hz, Ac_design=Ac, K2=K2)


def exact_preview_rms(p, w, alpha, sigma2, v, t_p, f_hz=None, tau=None, rear_window=None):
    """RMS over 0.1-30 Hz (2000 log-spaced points unless f_hz is given) of FTD, RTD, FSD, RSD (m) and HPA (g)
    for the exact-delay wheelbase preview law: fa_ic_crx (t_p = 0) and fa_ic_crx_la (t_p > 0). See exact_preview_psd."""
    f_hz = np.geomspace(0.1, 30.0, 2000) if f_hz is None else f_hz
    return rms(f_hz, exact_preview_psd(p, w, alpha, sigma2, v, t_p, f_hz, tau, rear_window))
