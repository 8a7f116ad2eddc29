"""Frequency-domain physics: PSD integrals, Lyapunov cross-checks, preview identities."""

import numpy as np
import pytest

from halfcar.evaluation import evaluate, preview_sweep, road_mode
from halfcar.frequency import CRITERIA, frequency_grid, lyapunov_rms, spectra
from halfcar.synthesis import design
from halfcar.systems import get

WIDE = frequency_grid((1e-4, 1e5), 30000)


@pytest.mark.parametrize("mode", ["independent", "pade"])
def test_passive_wide_band_integral_equals_lyapunov(vehicle, road, mode):
    band = spectra(vehicle, road, 20.0, WIDE, mode).rms
    exact = lyapunov_rms(vehicle, road, 20.0, mode)
    for c in CRITERIA:
        assert band[c] == pytest.approx(exact[c], rel=2e-5)


@pytest.mark.parametrize("sid,mode", [("sa_ic", "independent"), ("sa_ic_cr", "pade"), ("fa_ic", "independent"), ("fa_ic_cr", "pade")])
def test_design_wide_band_integral_equals_lyapunov(vehicle, road, weights, sid, mode):
    d = design(sid, vehicle, road, weights, 20.0)
    band = spectra(vehicle, road, 20.0, WIDE, mode, d).rms
    exact = lyapunov_rms(vehicle, road, 20.0, mode, d)
    for c in CRITERIA:
        assert band[c] == pytest.approx(exact[c], rel=2e-5)


def test_pade_road_on_a_cr_design_is_its_own_design_model(vehicle, road, weights):
    """Feeding xi_r = Padé(xi_f) to the truth model gives back the design model of eq 71-72."""
    import scipy.linalg as sla
    from halfcar.road import white_noise_intensity

    d = design("sa_ic_cr", vehicle, road, weights, 20.0)
    C, Cu, _ = d.model.output_matrices(CRITERIA)
    X = sla.solve_continuous_lyapunov(d.Ac, -white_noise_intensity(road, 20.0) * d.model.D @ d.model.D.T)
    direct = np.sqrt(np.einsum("oi,ij,oj->o", C - Cu @ d.K1, X, C - Cu @ d.K1))
    via_truth = lyapunov_rms(vehicle, road, 20.0, "pade", d)
    scale = np.array([1 / 9.81 if c == "HPA" else 1.0 for c in CRITERIA])
    assert np.allclose(direct * scale, [via_truth[c] for c in CRITERIA], rtol=1e-9)


def test_exact_and_pade_roads_agree_where_the_pade_is_good(vehicle, road, omega):
    low = omega / (2 * np.pi) < 1.0  # omega tau < 0.8 at 20 m/s
    a = spectra(vehicle, road, 20.0, omega, "exact").psd[low]
    b = spectra(vehicle, road, 20.0, omega, "pade").psd[low]
    assert np.allclose(a, b, rtol=2e-3)


@pytest.mark.parametrize("sid", ["sa_ic_la", "sa_ic_cr_la", "fa_ic_la", "fa_ic_cr_la"])
@pytest.mark.parametrize("mode", ["paper", "exact"])
def test_zero_preview_time_equals_no_preview(vehicle, road, weights, omega, sid, mode):
    """t_p = 0 through the preview machinery equals the same design without look-ahead."""
    d = design(sid, vehicle, road, weights, 20.0, 0.0)
    base_id = sid.replace("_la", "")
    with_zero = spectra(vehicle, road, 20.0, omega, road_mode(get(sid), mode), d, CRITERIA, 0.0)
    no_la = evaluate(base_id, vehicle, road, weights, 20.0, omega, mode)
    assert np.array_equal(with_zero.psd, no_la.psd)
    tiny = spectra(vehicle, road, 20.0, omega, road_mode(get(sid), mode), d, CRITERIA, 1e-9)
    assert np.allclose(tiny.psd, no_la.psd, rtol=1e-6)


def test_preview_improvement_saturates(vehicle, road, weights, omega):
    """The preview kernel decays with A_c's slowest mode, so long preview adds nothing."""
    d = design("sa_ic_cr_la", vehicle, road, weights, 20.0)
    slowest = -np.linalg.eigvals(d.Ac).real
    slowest = slowest[slowest > 3.01].min()  # skip the road-filter pole -alpha v (it never enters the kernel)
    long = [3.0 / slowest, 6.0 / slowest, 12.0 / slowest]
    table = preview_sweep("sa_ic_cr_la", vehicle, road, weights, 20.0, long, omega)
    for mode in ("paper", "exact"):
        sub = table[table["mode"] == mode]
        for c in CRITERIA:
            values = sub[c].to_numpy()
            assert abs(values[2] - values[1]) <= 0.1 * abs(values[1] - values[0]) + 1e-9 * values[0]


def test_bad_band_is_refused():
    from halfcar.params import InputError

    with pytest.raises(InputError, match="band_hz"):
        frequency_grid((30.0, 0.1), 100)
