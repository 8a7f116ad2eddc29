"""Cross-checks against an independent implementation (tests/independent.py)."""

from dataclasses import asdict

import numpy as np
import pytest

import independent as ind
from halfcar.models import passive
from halfcar.modal import modes
from halfcar.frequency import CRITERIA, spectra
from halfcar.synthesis import design


def test_passive_modes_and_rms_agree(vehicle, road):
    p = asdict(vehicle)
    ours = sorted((m.wn_rad_s, m.zeta) for m in modes(passive(vehicle), vehicle))
    for (wn, z), (wn_i, z_i) in zip(ours, ind.passive_modes(p)):
        assert wn == pytest.approx(wn_i, rel=1e-10) and z == pytest.approx(z_i, rel=1e-10)
    f = np.geomspace(0.1, 30, 6000)
    A, B, D, rows = ind.augmented(p, road.alpha, 20.0)
    theirs = ind.rms_exact_delay(A, D, rows, road.alpha, road.sigma2, 20.0, vehicle.wheelbase, f)
    ours = spectra(vehicle, road, 20.0, 2 * np.pi * f, "exact").rms
    for c in CRITERIA:
        assert ours[c] == pytest.approx(theirs[c], rel=1e-4)


def test_fully_active_design_agrees(vehicle, road, weights):
    """FA+IC at 20 m/s, same readings (seat behind the CG, HPA weighted, exact road): within 0.5 %."""
    p = asdict(vehicle)
    A, B, D, rows = ind.augmented(p, road.alpha, 20.0, plant="fully_active")
    K = ind.lqr_gain(A, B, rows, asdict(weights["fully_active"]))
    d = design("fa_ic", vehicle, road, weights, 20.0)
    assert np.allclose(np.sort(np.abs(np.linalg.eigvals(A - B @ K))), np.sort(np.abs(d.closed_loop_eigenvalues)), rtol=1e-6)
    f = np.geomspace(0.1, 30, 6000)
    Ac = A - B @ K
    # the HPA row of the closed loop picks up the -d_u K term through q2, already inside Ac
    theirs = ind.rms_exact_delay(Ac, D, rows, road.alpha, road.sigma2, 20.0, vehicle.wheelbase, f)
    ours = spectra(vehicle, road, 20.0, 2 * np.pi * f, "exact", d).rms
    for c in CRITERIA:
        # the acceptance band is 0.5 %; the two implementations agree far closer
        assert ours[c] == pytest.approx(theirs[c], rel=1e-4)
