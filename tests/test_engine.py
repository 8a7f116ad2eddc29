"""The frequency engine (halfcar.analysis.engine.ClosedLoop.response) and the closed loop it is given.

What each check covers:

* ``test_engine_matches_the_hand_assembled_loop``: the closed-loop assembly
  (``halfcar.analysis.psd.system_loop`` / ``halfcar.analysis.engine.closed_loop``: truth model,
  ``A - B K1``, output rows, preview kernel, ``H = P D_c``, ``G = B K2``,
  ``C_r``, windows) and the engine together, against the loop rebuilt from
  ``tests/support/independent.py``'s hand-typed models with only the design's ``K1``
  and ``P`` taken over by state name (``engine_reference.handmade_response``),
  for every system of both plant families and every preview kind, outputs
  including the integrals and the inputs;
* ``test_eig_path_matches_hessenberg_solve``: the engine's two routes against
  each other on the whole grid;
* ``test_engine_matches_eq83_per_frequency`` and ``..._other_preview_times``:
  the engine against eq 83 evaluated literally at single frequencies (solve +
  expm, the reference of the benchmark in tests/support/bench.py) on the package's own
  loop matrices, so the frequency arithmetic only;
* ``test_closed_form_preview_matches_quadrature``: the closed-form preview term
  against numerical quadrature of its integral;
* ``test_engine_matches_python_control``: the same arithmetic through
  python-control's frequency responses.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.integrate import simpson

from support.engine_reference import control_response, handmade_response, max_relative_difference, naive_response
from halfcar.analysis.psd import system_loop
from halfcar.control.synthesis import design
from halfcar.model.systems import load_systems

SPEED = 20.0
PREVIEW_TIME = 0.2
TOLERANCE = 1e-10
QUADRATURE_TOLERANCE = 1e-8  # the quadrature's own error is far smaller
SYSTEMS = load_systems()
# Every system with a previewed channel: look-ahead, or the exact-delay wheelbase preview (listed, not derived from the code under test).
PREVIEWING = ["sa_ic_la", "sa_ic_cr_la", "fa_ic_la", "fa_ic_cr_la", "sa_ic_crx", "sa_ic_crx_la", "fa_ic_crx", "fa_ic_crx_la"]
HAND_MADE = ["passive", "sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr"] + PREVIEWING  # every system tests/support/independent.py models
# Worst per-output disagreement with the hand-assembled loop (max over frequencies and channels of |Y - Y_hand|,
# relative to the output's largest |Y_hand|), either engine route, on the 16 frequencies of the test: measured 3.9e-12
# at the paper's car (sa_ic_crx; 6e-13 to 3e-12 for the others). Bound 2e-11, 5 times that. (Over 60 random cars,
# factors 0.6-1.4, 5-30 m/s, t_p 0.01-0.8 s, it reaches 4.6e-11: the bound is for the paper's car.)
HAND_TOLERANCE = 2e-11
HAND_OUTPUTS = ("FTD", "RTD", "FSD", "RSD", "HPA", "p1", "p2", "u1", "u2")  # the integrals and inputs test C - C_u K1, C_r


def make_loop(system_id, case, speed=SPEED, preview_time=PREVIEW_TIME):
    """The closed loop of a system on its truth model (the passive car without a controller)."""
    system = SYSTEMS[system_id]
    d = design(system, case.at(speed)) if system.controlled else None
    return system_loop(case.at(speed), d, preview_time)


@pytest.fixture(scope="module")
def loops(case):
    return {sid: make_loop(sid, case) for sid in SYSTEMS}


@pytest.fixture(scope="module")
def spot_omega(omega):
    """A handful of grid frequencies from 0.1 Hz to 30 Hz."""
    return omega[[0, 400, 1300, 2200, 3100, omega.size - 1]]


def test_every_previewing_loop_has_its_windows(loops, case):
    tau = case.at(SPEED).delay
    for sid, loop in loops.items():
        s = SYSTEMS[sid]
        assert loop.has_preview == (sid in PREVIEWING), sid
        if s.wheelbase == "exact":
            assert loop.windows[1] == pytest.approx(tau + (PREVIEW_TIME if s.look_ahead else 0.0))
        assert np.all(np.linalg.eigvals(loop.A).real < 0), f"{sid}: closed loop not stable"


def per_output_difference(Y: np.ndarray, reference: np.ndarray) -> float:
    """``max_o max |Y_o - reference_o| / max |reference_o|`` over frequencies and channels: each output on its own scale."""
    return float(np.max(np.abs(Y - reference).max(axis=(0, 2)) / np.abs(reference).max(axis=(0, 2))))


@pytest.mark.parametrize("system_id", HAND_MADE)
def test_engine_matches_the_hand_assembled_loop(case, omega, system_id):
    """The package's loop (system_loop) and response against the loop assembled from the hand-typed models."""
    system = SYSTEMS[system_id]
    d = design(system, case.at(SPEED)) if system.controlled else None
    outputs = HAND_OUTPUTS if system.controlled else HAND_OUTPUTS[:5]
    loop = system_loop(case.at(SPEED), d, PREVIEW_TIME, outputs)
    freqs = omega[::250]
    reference = handmade_response(system_id, case, SPEED, d, PREVIEW_TIME, freqs, outputs)
    assert np.abs(reference).max(axis=(0, 2)).min() > 0
    for method in ("eig", "solve"):
        assert per_output_difference(loop.response(freqs, method), reference) <= HAND_TOLERANCE, method


@pytest.mark.parametrize("system_id", list(SYSTEMS))
def test_eig_path_matches_hessenberg_solve(loops, omega, system_id):
    loop = loops[system_id]
    Y_eig = loop.response(omega, "eig")
    Y_solve = loop.response(omega, "solve")
    assert Y_eig.shape == Y_solve.shape == (omega.size, len(loop.outputs), 2)
    assert max_relative_difference(Y_eig, Y_solve) <= TOLERANCE


@pytest.mark.parametrize("system_id", list(SYSTEMS))
def test_engine_matches_eq83_per_frequency(loops, spot_omega, system_id):
    loop = loops[system_id]
    reference = naive_response(loop, spot_omega)
    for method in ("eig", "solve"):
        assert max_relative_difference(loop.response(spot_omega, method), reference) <= TOLERANCE, method


@pytest.mark.parametrize("preview_time", [0.005, 0.025, 0.8])
@pytest.mark.parametrize("system_id", ["sa_ic_cr_la", "fa_ic_cr_la", "fa_ic_la"])
def test_engine_matches_eq83_other_preview_times(loops, spot_omega, system_id, preview_time):
    # The gains do not depend on t_p: only the preview window changes.
    loop = loops[system_id].with_windows(np.where(loops[system_id].windows > 0, preview_time, 0.0))
    reference = naive_response(loop, spot_omega)
    for method in ("eig", "solve"):
        assert max_relative_difference(loop.response(spot_omega, method), reference) <= TOLERANCE, method


def quadrature_preview(loop, freqs: np.ndarray, intervals: int = 4000) -> np.ndarray:
    """``int_0^t_p e^{A_c' s} e^{jws} ds H`` (eq 83 for a stationary input) by Simpson's rule.

    ``e^{A_c' s} H`` on the uniform grid comes from powers of ``expm(A_c' h)``
    (no inverse of ``A_c' + jwI``, no eigenvectors); the rule's error is about
    ``t_p h^4 (|A_c'| + w)^4 / 180``, below 1e-10 relative here.
    """
    out = np.zeros((freqs.size,) + loop.H.shape, dtype=complex)
    for c in loop.previewed():
        T = loop.windows[c]
        s = np.linspace(0.0, T, intervals + 1)
        step = sla.expm(loop.K * (T / intervals))
        kernel = np.empty((s.size, loop.H.shape[0]))
        kernel[0] = loop.H[:, c]
        for i in range(1, s.size):
            kernel[i] = step @ kernel[i - 1]
        integrand = np.exp(1j * np.outer(freqs, s))[:, :, None] * kernel[None]
        out[:, :, c] = simpson(integrand, x=s, axis=1)
    return out


@pytest.mark.parametrize("system_id", PREVIEWING)
def test_closed_form_preview_matches_quadrature(loops, system_id):
    loop = loops[system_id]
    freqs = 2.0 * np.pi * np.array([0.1, 1.3, 9.0, 30.0])
    r_quad = quadrature_preview(loop, freqs)
    # The Hessenberg/expm closed form of F(w) H.
    assert max_relative_difference(loop.preview_vector(freqs), r_quad) <= QUADRATURE_TOLERANCE
    # The eigendecomposition closed form, through the outputs it drives.
    n = loop.A.shape[0]
    Y_quad = np.array([
        loop.C @ np.linalg.solve(1j * w * np.eye(n) - loop.A, loop.D - loop.G @ r) - loop.Cr @ r
        for w, r in zip(freqs, r_quad)
    ])
    for method in ("eig", "solve"):
        assert max_relative_difference(loop.response(freqs, method), Y_quad) <= QUADRATURE_TOLERANCE, method


def test_eigendecomposition_is_computed_once(loops, omega):
    loop = loops["sa_ic_cr_la"].with_windows(loops["sa_ic_cr_la"].windows)
    assert loop._eigen_ok()
    first = loop.eigensystem("A"), loop.eigensystem("K")
    Y_auto = loop.response(omega, "auto")
    assert loop.eigensystem("A") is first[0] and loop.eigensystem("K") is first[1]
    np.testing.assert_array_equal(Y_auto, loop.response(omega, "eig"))


@pytest.mark.parametrize("system_id", ["sa_ic_crx_la", "fa_ic_cr_la"])
def test_engine_matches_python_control(loops, spot_omega, system_id):
    pytest.importorskip("control")
    loop = loops[system_id]
    assert max_relative_difference(loop.response(spot_omega), control_response(loop, spot_omega)) <= TOLERANCE
