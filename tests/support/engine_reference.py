"""Second routes to the frequency engine's response, for its tests and benchmarks.

``naive_response`` evaluates eq 83 literally, one frequency at a time (solve and
``expm`` on the shifted matrix per channel window); ``control_response``
assembles the same from python-control frequency responses. Both take the
package's own loop matrices (``halfcar.analysis.psd.system_loop``: ``A``, ``D``, ``C``, the
kernel, ``H``, ``G``, ``C_r``), so they check the frequency arithmetic only.

``handmade_response`` does not: it assembles the closed loop from
``tests/support/independent.py``'s hand-typed models (through ``tests/support/handmade.py``)
with only the package design's ``K1`` and ``P`` taken over, reordered onto the
hand-typed state order by name, so it checks the closed-loop assembly too
(``A - B K1``, ``C - C_u K1``, the kernel ``(A_d - B_d K1)'``, ``H = P D_c``,
``G = B K2``, ``C_r = C_u K2``, the preview windows, the truth model's channels).
"""

from __future__ import annotations

from dataclasses import asdict

import numpy as np
import scipy.linalg as sla


def naive_response(loop, omega: np.ndarray) -> np.ndarray:
    """``Y[f, output, channel]``: for each w and previewed channel c,
    ``r_c = (A_k + jwI)^-1 (expm((A_k + jwI) T_c) - I) H_c``, ``x = (jwI - A)^-1 (D - G r)``, ``y = C x - C_r r``."""
    omega = np.asarray(omega, dtype=float)
    n = loop.A.shape[0]
    Y = np.empty((omega.size, loop.C.shape[0], loop.D.shape[1]), dtype=complex)
    chans = loop.previewed()
    for i, w in enumerate(omega):
        rhs = loop.D.astype(complex)
        r = np.zeros((loop.K.shape[0] if chans else 0, loop.D.shape[1]), dtype=complex)
        for c in chans:
            shifted = loop.K + 1j * w * np.eye(loop.K.shape[0])
            r[:, c] = np.linalg.solve(shifted, (sla.expm(shifted * loop.windows[c]) - np.eye(loop.K.shape[0])) @ loop.H[:, c])
        if chans:
            rhs = rhs - loop.G @ r
        x = np.linalg.solve(1j * w * np.eye(n) - loop.A, rhs)
        Y[i] = loop.C @ x
        if chans:
            Y[i] -= loop.Cr @ r
    return Y


def control_response(loop, omega: np.ndarray) -> np.ndarray:
    """``Y[f, output, channel]`` from python-control: the plant part ``(A, D, C, 0)``, and per previewed channel
    ``F_c H_c = e^{jw T} (jwI + A_k)^-1 E H - (jwI + A_k)^-1 H`` with ``E = expm(A_k T)``, through ``(A, G, C, C_r)``."""
    import control

    omega = np.asarray(omega, dtype=float)

    def fresp(A, B, C, D):  # (outputs, inputs, F)
        return control.frequency_response(control.ss(A, B, C, D), omega, squeeze=False).frdata

    C, D = loop.C, loop.D
    Y = fresp(loop.A, D, C, np.zeros((C.shape[0], D.shape[1])))
    chans = loop.previewed()
    if chans:
        K = loop.K
        nk = K.shape[0]
        TG = fresp(loop.A, loop.G, C, loop.Cr)  # C (jwI - A)^-1 G + C_r
        for c in chans:
            T, H = loop.windows[c], loop.H[:, [c]]
            E = sla.expm(K * T)
            FH = np.exp(1j * omega * T) * fresp(-K, E @ H, np.eye(nk), np.zeros((nk, 1))) - fresp(-K, H, np.eye(nk), np.zeros((nk, 1)))
            Y[:, c:c + 1] -= np.matmul(TG.transpose(2, 0, 1), FH.transpose(2, 0, 1)).transpose(1, 2, 0)
    return np.ascontiguousarray(Y.transpose(2, 0, 1))


def handmade_response(system_id: str, case, speed: float, design, preview_time: float, omega: np.ndarray,
                      outputs: tuple[str, ...]) -> np.ndarray:
    """``Y[f, output, channel]`` of ``system_id`` (``design``: the package's, ``None`` for the passive car) per unit
    white noise on (xi_f, xi_r), from the hand-typed models with the design's ``K1`` and ``P`` moved on by state name
    (:func:`support.handmade.response`; SI units, HPA in m/s^2)."""
    from . import handmade  # here, not at the top: the benchmarks import this module and need none of it

    p = asdict(case.vehicle)
    if design is None:
        loop = handmade.models(system_id, p, case.road.alpha, speed)
    else:
        loop = handmade.package_loop(system_id, p, case.road.alpha, speed, design)
    return handmade.response(loop, preview_time, omega, outputs)


def max_relative_difference(Y: np.ndarray, reference: np.ndarray) -> float:
    """``max |Y - reference| / max |reference|`` (the agreement measure of the engine tests)."""
    return float(np.max(np.abs(Y - reference)) / np.max(np.abs(reference)))
