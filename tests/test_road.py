"""Road model: PSD normalisation, Padé delay, bump input."""

import numpy as np
import pytest
from scipy import integrate, signal

from halfcar.params import Bump
from halfcar.params import InputError
from halfcar.road import (MAX_PADE_ORDER, bump_profile, bump_white_noise, check_pade_order, exact_delay_response, pade_response,
                          pade_sections, pade_state_space, road_psd, white_noise_psd)


def test_road_psd_integrates_to_variance(road):
    speed = 20.0
    value, _ = integrate.quad(lambda w: road_psd(road, speed, w), 0, np.inf, limit=200)
    assert value == pytest.approx(road.sigma2, rel=1e-8)


def test_white_noise_level_is_eq89(road):
    assert white_noise_psd(road, 20.0) == pytest.approx(2 * road.alpha * 20.0 * road.sigma2 / np.pi)


@pytest.mark.parametrize("order", range(1, MAX_PADE_ORDER + 1))
def test_the_one_pade_realisation_is_the_approximant(order):
    """The state space of the sections, their product, and the [n/n] ratio Q(-s tau) / Q(s tau) written out."""
    import math

    tau = 0.128
    A, B, C, D = pade_state_space(tau, order)
    w = np.geomspace(0.1, 400, 60)
    _, H = signal.freqresp(signal.StateSpace(A, B[:, None], C[None, :], np.array([[D]])), w)
    q = [math.factorial(2 * order - k) * math.factorial(order) / (math.factorial(2 * order) * math.factorial(k) * math.factorial(order - k))
         for k in range(order + 1)]
    z = 1j * w * tau
    ratio = np.polyval(q[::-1], -z) / np.polyval(q[::-1], z)
    assert np.allclose(H, ratio, rtol=1e-10, atol=1e-12)
    assert np.allclose(pade_response(tau, w, order), ratio, rtol=1e-12, atol=1e-13)
    assert np.allclose(np.abs(H), 1.0, rtol=1e-10)  # all-pass
    assert np.all(np.linalg.eigvals(A).real < 0)
    assert np.linalg.cond(np.linalg.eig(A)[1]) < 1e4  # sections keep the realisation well conditioned


def test_second_order_is_eq65():
    """a1 = 6 / tau, a0 = 12 / tau^2, B = [-2 a1, 6 a0], C = [1, 0] and D = 1 (eq 63-65)."""
    tau = 0.128
    A, B, C, D = pade_state_space(tau, 2)
    a0, a1 = 12 / tau**2, 6 / tau
    assert np.allclose(A, [[0, 1], [-a0, -a1]], rtol=1e-14) and np.allclose(B, [-2 * a1, 6 * a0], rtol=1e-14)
    assert np.array_equal(C, [1.0, 0.0]) and D == 1.0
    assert pade_sections(tau, 1) == [pytest.approx((2 / tau,))]


@pytest.mark.parametrize("bad", [0, 7, -1, 2.5, True, "2"])
def test_pade_order_outside_the_supported_range_is_refused(bad):
    with pytest.raises(InputError, match="pade_order"):
        check_pade_order(bad)


@pytest.mark.parametrize("order,limit,probe", [(2, 1e-3, 0.05), (1, 3e-2, 0.05), (4, 1e-7, 0.3)])
def test_pade_matches_exact_delay_at_low_frequency(order, limit, probe):
    tau = 0.128
    w = np.linspace(0.01, 0.5, 50) / tau  # omega tau <= 0.5
    err = np.abs(pade_response(tau, w, order) - exact_delay_response(tau, w))
    assert err.max() < limit
    # and the error grows as (omega tau)^(2 order + 1)
    w1, w2 = probe / tau, 2 * probe / tau
    e1, e2 = (abs(pade_response(tau, x, order) - exact_delay_response(tau, x)) for x in (w1, w2))
    assert np.log2(e2 / e1) == pytest.approx(2 * order + 1, abs=0.1)


def test_bump_white_noise_drives_the_shaping_filter_to_the_profile(road):
    bump, speed = Bump(h=0.05, Lb=2.5, Lb1=3.0), 10.0
    t = np.linspace(0, 1.5, 30001)
    xi = bump_white_noise(bump, road, speed, t)
    sys = signal.StateSpace([[-road.alpha * speed]], [[1.0]], [[1.0]], [[0.0]])
    _, y, _ = signal.lsim(sys, xi, t)
    assert np.max(np.abs(y - bump_profile(bump, speed, t))) < 1e-6 * bump.h
    assert bump_profile(bump, speed, np.array([0.3 + 0.125]))[0] == pytest.approx(bump.h)
