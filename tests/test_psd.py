"""Frequency-domain physics: PSD integrals against the exact covariance, roads, preview identities."""

import numpy as np
import pytest
import scipy.linalg as sla

from halfcar.model.case import frequency_grid
from halfcar.model.criteria import CRITERIA, scale
from halfcar.analysis.evaluation import evaluate, preview_sweep, road_mode
from halfcar.analysis.moments import covariance_rms
from halfcar.model.params import load_vehicle
from halfcar.analysis.psd import spectra
from halfcar.model.case import Case
from halfcar.model.params import load_road, load_weights
from halfcar.model.road import EXACT, INDEPENDENT, pade_road
from halfcar.control.synthesis import design
from halfcar.model.systems import load_systems
from support.project import ROOT

WIDE = frequency_grid((1e-4, 1e5), 30000)


SYSTEM_PREVIEW = [("passive", 0.0), ("sa_ic", 0.0), ("sa_ic_cr", 0.0), ("fa_ic", 0.0), ("sa_ic_la", 0.2), ("sa_ic_cr_la", 0.2),
                  ("fa_ic_cr_la", 0.2), ("sa_ic_crx", 0.0), ("fa_ic_crx_la", 0.2)]
DELAY_20 = Case(load_vehicle(ROOT / "data/paper/vehicle.yaml"), load_road(ROOT / "data/paper/road.yaml"),
                load_weights(ROOT / "data/paper/weights.yaml")).at(20.0).delay


def previews_the_rear_input(sid: str, tp: float) -> bool:
    """On a Padé road the rear input is a filtered front input, not white: the preview laws assume it is white."""
    return "xi_r" in load_systems()[sid].preview_windows(tp, DELAY_20)


@pytest.mark.parametrize("sid,tp,road_", [(sid, tp, road_) for road_ in (INDEPENDENT, EXACT, pade_road(2))
                                          for sid, tp in SYSTEM_PREVIEW
                                          if not (road_.kind == "pade" and previews_the_rear_input(sid, tp))], ids=str)
def test_wide_band_integral_equals_the_exact_covariance(case, systems, sid, tp, road_):
    """The PSD integral over 1e-4..1e5 Hz meets the time-domain covariance (preview and exact delay included)."""
    s = systems[sid]
    d = design(s, case.at(20.0)) if s.controlled else None
    wide = case.replace(omega=WIDE)
    band = spectra(wide.at(20.0), road_, d, tp, convergence_tol=None).rms
    exact = covariance_rms(case.at(20.0), road_, d, tp)
    for c in CRITERIA:
        assert band[c] == pytest.approx(exact[c], rel=3e-5), c


def test_pade_road_on_a_cr_design_is_its_own_design_model(case):
    """Feeding xi_r = Padé(xi_f) to the truth model gives back the design model of eq 71-72."""
    d = design("sa_ic_cr", case.at(20.0))
    C, Cu, _ = d.model.output_matrices(CRITERIA)
    X = sla.solve_continuous_lyapunov(d.Ac, -case.at(20.0).intensity * d.model.D @ d.model.D.T)
    direct = np.sqrt(np.einsum("oi,ij,oj->o", C - Cu @ d.K1, X, C - Cu @ d.K1)) * np.array([scale(c) for c in CRITERIA])
    via_truth = covariance_rms(case.at(20.0), pade_road(2), d)
    assert np.allclose(direct, [via_truth[c] for c in CRITERIA], rtol=1e-9)


def test_exact_and_pade_roads_agree_where_the_pade_is_good(case):
    """Below 1 Hz at 20 m/s (omega tau < 0.81), where the second-order Padé approximant of e^{-j omega tau} is off by at
    most 4.5e-4, the exact-delay and the Padé PSDs agree to 5e-4 (measured 1.7e-4); past 5 Hz they part by far more."""
    f = case.omega / (2 * np.pi)
    a, b = spectra(case.at(20.0), EXACT).psd, spectra(case.at(20.0), pade_road(2)).psd
    assert np.allclose(a[f < 1.0], b[f < 1.0], rtol=5e-4, atol=0)
    assert np.max(np.abs(a[f > 5.0] / b[f > 5.0] - 1)) > 1e-2  # the comparison sees a difference where there is one


@pytest.mark.parametrize("sid", ["sa_ic_la", "sa_ic_cr_la", "fa_ic_la", "fa_ic_cr_la"])
def test_zero_preview_time_equals_no_preview(case, systems, sid):
    """t_p = 0 through the preview machinery equals the same design without look-ahead, bit for bit."""
    d = design(sid, case.at(20.0))
    base = sid.replace("_la", "")
    with_zero = evaluate(sid, case.at(20.0), 0.0, the_design=d)
    no_la = evaluate(base, case.at(20.0))
    for mode in with_zero:
        assert np.array_equal(with_zero[mode].psd, no_la[mode].psd), mode
    tiny = evaluate(sid, case.at(20.0), 1e-9, the_design=d)
    for mode in tiny:
        assert np.allclose(tiny[mode].psd, no_la[mode].psd, rtol=1e-6), mode
    # and the preview term vanishes at first order in t_p: a tenth of the window, a tenth of the change
    gaps = [np.abs(evaluate(sid, case.at(20.0), tp, the_design=d)["exact"].psd / no_la["exact"].psd - 1.0).max() for tp in (1e-3, 1e-4)]
    assert 7.0 < gaps[0] / gaps[1] < 13.0, gaps


def test_preview_improvement_saturates(case):
    """The preview kernel decays with A_c's slowest mode, so long preview adds nothing."""
    d = design("sa_ic_cr_la", case.at(20.0))
    slowest = -np.linalg.eigvals(d.Ac).real
    slowest = slowest[slowest > 3.01].min()  # skip the road-filter pole -alpha v (it never enters the kernel)
    table = preview_sweep("sa_ic_cr_la", case.at(20.0), [3.0 / slowest, 6.0 / slowest, 12.0 / slowest])
    for mode, sub in table.groupby("mode"):
        for c in CRITERIA:
            values = sub[c].to_numpy()
            assert abs(values[2] - values[1]) <= 0.1 * abs(values[1] - values[0]) + 1e-9 * values[0]


def test_evaluation_modes_pick_the_roads(systems):
    assert road_mode(systems["passive"], "paper", 2) == pade_road(2)
    assert road_mode(systems["sa_ic"], "paper", 2) == INDEPENDENT
    assert road_mode(systems["sa_ic_cr"], "paper", 3) == pade_road(3)  # the reading in force
    assert road_mode(systems["sa_ic_crx"], "paper", 2) == EXACT
    assert road_mode(systems["sa_ic_cr"].replace(pade_order=5), "paper", 2) == pade_road(5)  # the row's own order
    assert {road_mode(s, "pade", 2) for s in systems.values()} == {pade_road(2)}
    assert {road_mode(s, "exact", 2) for s in systems.values()} == {EXACT}


def test_bad_band_is_refused():
    from halfcar.model.params import InputError

    with pytest.raises(InputError, match="band_hz"):
        frequency_grid((30.0, 0.1), 100)
