"""Road model: PSD normalisation, Padé delay, bump input."""

import numpy as np
import pytest
from scipy import integrate, signal

from halfcar.params import Bump
from halfcar.road import (bump_profile, bump_white_noise, exact_delay_response, pade_response, pade_state_space,
                          road_psd, white_noise_psd)


def test_road_psd_integrates_to_variance(road):
    speed = 20.0
    value, _ = integrate.quad(lambda w: road_psd(road, speed, w), 0, np.inf, limit=200)
    assert value == pytest.approx(road.sigma2, rel=1e-8)


def test_white_noise_level_is_eq89(road):
    assert white_noise_psd(road, 20.0) == pytest.approx(2 * road.alpha * 20.0 * road.sigma2 / np.pi)


def test_pade_state_space_realises_the_second_order_approximant():
    tau = 0.128
    A, B, C, D = pade_state_space(tau)
    w = np.geomspace(0.1, 200, 50)
    _, H = signal.freqresp(signal.StateSpace(A, B[:, None], C[None, :], np.array([[D]])), w)
    assert np.allclose(H, pade_response(tau, w, 2), rtol=1e-10)
    assert np.allclose(np.abs(H), 1.0, rtol=1e-12)  # all-pass


@pytest.mark.parametrize("order,limit", [(2, 1e-3), (1, 3e-2)])
def test_pade_matches_exact_delay_at_low_frequency(order, limit):
    tau = 0.128
    w = np.linspace(0.01, 0.5, 50) / tau  # omega tau <= 0.5
    err = np.abs(pade_response(tau, w, order) - exact_delay_response(tau, w))
    assert err.max() < limit
    # and the error grows as (omega tau)^(2 order + 1)
    w1, w2 = 0.05 / tau, 0.1 / tau
    e1, e2 = (abs(pade_response(tau, x, order) - exact_delay_response(tau, x)) for x in (w1, w2))
    assert np.log2(e2 / e1) == pytest.approx(2 * order + 1, abs=0.05)


def test_bump_white_noise_drives_the_shaping_filter_to_the_profile(road):
    bump, speed = Bump(h=0.05, Lb=2.5, Lb1=3.0), 10.0
    t = np.linspace(0, 1.5, 30001)
    xi = bump_white_noise(bump, road, speed, t)
    sys = signal.StateSpace([[-road.alpha * speed]], [[1.0]], [[1.0]], [[0.0]])
    _, y, _ = signal.lsim(sys, xi, t)
    assert np.max(np.abs(y - bump_profile(bump, speed, t))) < 1e-6 * bump.h
    assert bump_profile(bump, speed, np.array([0.3 + 0.125]))[0] == pytest.approx(bump.h)
