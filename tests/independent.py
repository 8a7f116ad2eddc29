"""An independent implementation for cross-checks, written from the paper's
equations with hand-typed matrices and no halfcar model code.

States (eq 29 order): theta, theta', x, x', x1, x1', x2, x2'; then road
xo1, xo2; HPA filter q1, q2; integrals p1, p2. Seat d behind the CG.
"""

import numpy as np
import scipy.linalg as sla

G = 9.81


def rigid(p, springs=True):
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
    Bf = np.zeros((8, 2))  # forces u1 (front), u2 (rear) pushing body and wheel apart
    Bf[1] = [-a / I, b / I]
    Bf[3] = [-1 / m, -1 / m]
    Bf[5, 0], Bf[7, 1] = 1 / m1, 1 / m2
    return A, Bf, Dw


def passive_modes(p):
    A, _, _ = rigid(p)
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    return sorted((abs(l), -l.real / abs(l)) for l in lam)


def augmented(p, alpha, v, plant="passive"):
    """[plant; xo1, xo2; q1, q2; (p1, p2)] with inputs u and noises (xi_f, xi_r)."""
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


def lqr_gain(A, B, rows, w):
    """Weights of eq 74: rho1 on HPA, rho2 tyres, rho3 suspensions, rho4 integrals."""
    n = A.shape[0]
    Q = np.zeros((n, n))
    for name, rho in (("HPA", w["rho1"]), ("FTD", w["rho2"]), ("RTD", w["rho2"]), ("FSD", w["rho3"]), ("RSD", w["rho3"]),
                      ("p1", w["rho4"]), ("p2", w["rho4"])):
        Q += rho * np.outer(rows[name], rows[name])
    R = w["rhoR"] * np.eye(2)
    P = sla.solve_continuous_are(A, B, Q, R)
    return np.linalg.solve(R, B.T @ P)


def rms_exact_delay(A, D, rows, alpha, sigma2, v, L, f_hz):
    """RMS over the frequency grid f_hz with rear input = front delayed by L / v (trapezoid in w)."""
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
