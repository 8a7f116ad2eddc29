"""Cross-checks against an independent implementation (tests/support/independent.py: hand-typed from the paper's
equations, importing nothing from halfcar), at 1e-6 relative on PSDs and RMS computed on the same grid."""

from dataclasses import asdict

import numpy as np
import pytest
import yaml

from support import independent as ind
from conftest import DATA
from halfcar.model.criteria import CRITERIA
from halfcar.model.modal import modes
from halfcar.model.models import passive, slow_active
from halfcar.analysis.psd import spectra
from halfcar.model.road import EXACT
from halfcar.control.synthesis import design

SPEED, TP = 20.0, 0.2
F_HZ = np.geomspace(0.1, 30.0, 2000)
WEIGHTS = yaml.safe_load((DATA / "weights.yaml").read_text())
TOL = 1e-6


@pytest.fixture(scope="module")
def grid_case(case):
    return case.replace(omega=2 * np.pi * F_HZ)


def ours(grid_case, sid, road=EXACT, tp=0.0):
    d = design(sid, grid_case.at(SPEED)) if sid != "passive" else None
    return spectra(grid_case.at(SPEED), road, d, tp, convergence_tol=None), d


def agree(s, theirs, rms_theirs):
    for i, c in enumerate(CRITERIA):
        assert np.allclose(s.psd[:, i], theirs[c], rtol=TOL, atol=0), c
        assert s.rms[c] == pytest.approx(rms_theirs[c], rel=TOL), c


def test_passive_modes_and_rms_agree(vehicle, road, grid_case):
    p = asdict(vehicle)
    mine = sorted((m.wn_rad_s, m.zeta) for m in modes(passive(vehicle), vehicle))
    for (wn, z), (wn_i, z_i) in zip(mine, ind.passive_modes(p), strict=True):
        assert wn == pytest.approx(wn_i, rel=1e-10) and z == pytest.approx(z_i, rel=1e-10)
    A, B, D, rows = ind.augmented(p, road.alpha, SPEED)
    S = ind.closed_loop_psd(A, B, D, np.zeros((2, A.shape[0])), {c: rows[c] for c in CRITERIA}, road="exact",
                            tau=vehicle.wheelbase / SPEED, alpha=road.alpha, sigma2=road.sigma2, v=SPEED, f_hz=F_HZ)
    agree(ours(grid_case, "passive")[0], S, ind.rms(F_HZ, S))


def test_slow_active_plant_is_eqs_12_to_28(vehicle):
    A, B, D = ind.slow_active_plant(asdict(vehicle))
    model = slow_active(vehicle)
    assert np.allclose(model.A, A, rtol=1e-12, atol=1e-12 * np.abs(A).max())
    assert np.allclose(model.B, B, rtol=1e-12) and np.allclose(model.D, D, rtol=1e-12)


def _sa_ic(vehicle, road):
    A, B, D, rows = ind.slow_active_augmented(asdict(vehicle), road.alpha, SPEED)
    K1, P = ind.lqr_design(A, B, rows, WEIGHTS["slow_active"])
    return A, B, D, rows, K1, P


def test_slow_active_design_agrees(vehicle, road, grid_case):
    """SA+IC: the gains (via the closed-loop eigenvalues) and the PSDs and RMS on the exact road."""
    A, B, D, rows, K1, P = _sa_ic(vehicle, road)
    s, d = ours(grid_case, "sa_ic")
    theirs_eigs = np.sort_complex(np.linalg.eigvals(A - B @ K1))
    assert np.allclose(np.sort_complex(d.closed_loop_eigenvalues), theirs_eigs, rtol=1e-8)
    S = ind.closed_loop_psd(A, B, D, K1, {c: rows[c] for c in CRITERIA}, road="exact", tau=vehicle.wheelbase / SPEED,
                            alpha=road.alpha, sigma2=road.sigma2, v=SPEED, f_hz=F_HZ)
    agree(s, S, ind.rms(F_HZ, S))


def test_look_ahead_preview_term_agrees(vehicle, road, grid_case):
    """SA+IC+LA at t_p = 0.2 s: the preview vector of eq 83 per frequency by expm (Van Loan), both tracks previewed."""
    A, B, D, rows, K1, P = _sa_ic(vehicle, road)
    K2 = B.T / WEIGHTS["slow_active"]["rhoR"]
    preview = [(P @ D[:, 0], TP, 0), (P @ D[:, 1], TP, 1)]
    S = ind.closed_loop_psd(A, B, D, K1, {c: rows[c] for c in CRITERIA}, preview=preview, road="exact",
                            tau=vehicle.wheelbase / SPEED, alpha=road.alpha, sigma2=road.sigma2, v=SPEED, f_hz=F_HZ, K2=K2)
    agree(ours(grid_case, "sa_ic_la", tp=TP)[0], S, ind.rms(F_HZ, S))


@pytest.mark.parametrize("tp", [0.0, TP])
def test_cr_design_on_the_exact_road_agrees(vehicle, road, grid_case, tp):
    """SA+IC+Cr (and +LA): designed on the Padé model of eq 71-72, evaluated where the rear input is the front one delayed."""
    tau = vehicle.wheelbase / SPEED
    A, B, D, rows = ind.slow_active_augmented(asdict(vehicle), road.alpha, SPEED)
    Asc, Bsc, Dsc, rows_c = ind.pade2_design_model(A, B, D, rows, tau)
    K1, P = ind.lqr_design(Asc, Bsc, rows_c, WEIGHTS["slow_active"])
    At, Bt, Dt, rows_t = ind.pade2_truth_model(A, B, D, rows, tau)
    preview = [(P @ Dsc[:, 0], tp, 0)] if tp > 0 else None
    S = ind.closed_loop_psd(At, Bt, Dt, K1, {c: rows_t[c] for c in CRITERIA}, preview=preview, road="exact", tau=tau,
                            alpha=road.alpha, sigma2=road.sigma2, v=SPEED, f_hz=F_HZ, Ac_design=Asc - Bsc @ K1,
                            K2=Bsc.T / WEIGHTS["slow_active"]["rhoR"])
    agree(ours(grid_case, "sa_ic_cr_la" if tp else "sa_ic_cr", tp=tp)[0], S, ind.rms(F_HZ, S))


@pytest.mark.parametrize("sid,tp", [("fa_ic_crx", 0.0), ("fa_ic_crx_la", TP)])
def test_exact_delay_preview_law_agrees(vehicle, road, grid_case, sid, tp):
    theirs = ind.exact_preview_rms(asdict(vehicle), WEIGHTS["fully_active"], road.alpha, road.sigma2, SPEED, tp, F_HZ)
    s, _ = ours(grid_case, sid, tp=tp)
    for c in CRITERIA:
        assert s.rms[c] == pytest.approx(theirs[c], rel=TOL), c


def test_fully_active_design_agrees(vehicle, road, grid_case):
    p = asdict(vehicle)
    A, B, D, rows = ind.augmented(p, road.alpha, SPEED, plant="fully_active")
    K1, _ = ind.lqr_design(A, B, rows, WEIGHTS["fully_active"])
    S = ind.closed_loop_psd(A, B, D, K1, {c: rows[c] for c in CRITERIA}, road="exact", tau=vehicle.wheelbase / SPEED,
                            alpha=road.alpha, sigma2=road.sigma2, v=SPEED, f_hz=F_HZ)
    agree(ours(grid_case, "fa_ic")[0], S, ind.rms(F_HZ, S))


def test_lq_cost_agrees(vehicle, road, case):
    """The performance index of eq 74 of SA+IC on the exact road: the package's covariance route against the
    hand-typed model's PSDs (the weighted signals and both inputs), integrated over a wide band."""
    from halfcar.analysis.moments import lq_cost

    A, B, D, rows, K1, P = _sa_ic(vehicle, road)
    wide = np.geomspace(1e-7, 1e5, 50000)  # the integral states p carry power down to very low frequencies
    outputs = {k: rows[k] for k in ("FTD", "RTD", "FSD", "RSD", "HPA", "p1", "p2")} | {"u1": np.zeros(A.shape[0]), "u2": np.zeros(A.shape[0])}
    S = ind.closed_loop_psd(A, B, D, K1, outputs, Cu={"u1": [1.0, 0.0], "u2": [0.0, 1.0]}, road="exact",
                            tau=vehicle.wheelbase / SPEED, alpha=road.alpha, sigma2=road.sigma2, v=SPEED, f_hz=wide)
    theirs = ind.lq_cost(wide, S, WEIGHTS["slow_active"])
    assert lq_cost(case.at(SPEED), EXACT, design("sa_ic", case.at(SPEED))) == pytest.approx(theirs, rel=1e-4)
