"""Road model: PSD normalisation, Padé delay, bump input."""

import numpy as np
import pytest
from scipy import integrate, signal

from halfcar.model.params import Bump
from halfcar.model.params import InputError
from halfcar.model.road import (MAX_PADE_ORDER, bump_profile, bump_white_noise, check_pade_order, exact_delay_response, pade_response,
                          pade_sections, pade_state_space, road_psd)


def test_road_psd_integrates_to_variance(case, road):
    point = case.replace(road=road).at(20.0)
    value, _ = integrate.quad(lambda w: road_psd(point, w), 0, np.inf, limit=200)
    assert value == pytest.approx(road.sigma2, rel=1e-8)


def test_white_noise_level_is_eq89(case, road):
    point = case.replace(road=road).at(20.0)
    assert point.white_noise_psd == pytest.approx(2 * road.alpha * 20.0 * road.sigma2 / np.pi)
    assert point.intensity == pytest.approx(2 * road.alpha * 20.0 * road.sigma2)  # eq 40
    assert point.road_pole == pytest.approx(road.alpha * 20.0) and point.delay == pytest.approx(case.vehicle.wheelbase / 20.0)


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


def test_bump_white_noise_drives_the_shaping_filter_to_the_profile(case, road):
    bump, speed = Bump(h=0.05, Lb=2.5, Lb1=3.0), 10.0
    point = case.replace(road=road).at(speed)
    t = np.linspace(0, 1.5, 30001)
    xi = bump_white_noise(bump, point, t)
    sys = signal.StateSpace([[-road.alpha * speed]], [[1.0]], [[1.0]], [[0.0]])
    _, y, _ = signal.lsim(sys, xi, t)
    assert np.max(np.abs(y - bump_profile(bump, speed, t))) < 1e-6 * bump.h
    assert bump_profile(bump, speed, np.array([0.3 + 0.125]))[0] == pytest.approx(bump.h)


# --- ISO 8608 roads ---------------------------------------------------------------------------------

def _road_file(tmp_path, text):
    path = tmp_path / "road.yaml"
    path.write_text(text)
    return path


def test_iso8608_line_is_the_spatial_psd_seen_at_speed():
    """Gd(n) in m^3 over n in cycles/m, at speed v: f = n v (Hz), omega = 2 pi f; the variance in a band of
    spatial frequencies is the same whether integrated over n or over omega."""
    from halfcar.model.road import iso8608_psd

    Gd_n0, v, n0, (n1, n2) = 256e-6, 20.0, 0.1, (0.05, 2.0)
    spatial, _ = integrate.quad(lambda n: Gd_n0 * (n / n0) ** -2.0, n1, n2)
    temporal, _ = integrate.quad(lambda w: iso8608_psd(Gd_n0, v, w), 2 * np.pi * v * n1, 2 * np.pi * v * n2)
    assert temporal == pytest.approx(spatial, rel=1e-10)


@pytest.mark.parametrize("form,Gd_n0", [("iso8608_class: C", 256e-6), ("iso8608_class: D", 1024e-6), ("Gd_n0: 1.0e-4", 1e-4)])
def test_an_iso_road_is_the_paper_filter_that_meets_its_line_above_the_corner(case, tmp_path, form, Gd_n0):
    from halfcar.model.params import load_road
    from halfcar.model.road import road_psds

    road = load_road(_road_file(tmp_path, f"alpha: 0.15\n{form}\n"))
    assert road.sigma2 == pytest.approx(np.pi**2 * Gd_n0 * 0.1**2 / 0.15, rel=1e-12)
    assert road.Gd_n0 == pytest.approx(Gd_n0, rel=1e-12) and "ISO 8608" in road.origin
    v = 20.0
    corner = road.alpha * v
    omega = np.array([corner / 10, corner, 100 * corner, 1000 * corner])
    psd = road_psds(case.replace(road=road).at(v), omega)
    ratio = psd["paper"] / psd["iso8608"]  # = omega^2 / (corner^2 + omega^2)
    assert np.allclose(ratio, omega**2 / (corner**2 + omega**2), rtol=1e-12)
    assert ratio[2] == pytest.approx(1.0, abs=1e-4) and ratio[0] < 0.01  # flat below the corner, ISO keeps rising


def test_the_paper_road_is_about_iso_class_a(road):
    from halfcar.model.params import iso8608_class_of

    assert road.Gd_n0 == pytest.approx(road.sigma2 * road.alpha / (np.pi**2 * 0.01))
    assert iso8608_class_of(road.Gd_n0) == "A" and road.origin.endswith("(the paper's form)")


def test_the_iso8608_classes_are_geometric_means_a_factor_4_apart():
    from halfcar.model.params import iso8608_class_of, iso8608_classes

    classes = iso8608_classes()
    assert list(classes) == list("ABCDEFGH")
    means = np.array([c["geometric_mean"] for c in classes.values()])
    assert means[0] == pytest.approx(16e-6) and np.allclose(means[1:] / means[:-1], 4.0)
    for name, c in classes.items():
        if c["lower"] is not None and c["upper"] is not None:
            assert c["geometric_mean"] == pytest.approx(np.sqrt(c["lower"] * c["upper"]))
        assert iso8608_class_of(c["geometric_mean"]) == name
    assert classes["A"]["lower"] is None and classes["H"]["upper"] is None


@pytest.mark.parametrize("text,key,value,allowed", [
    ("alpha: 0.15\n", "sigma2", "<missing>", "exactly one of sigma2 (m^2, the paper's form), iso8608_class (A to H) or Gd_n0"),
    ("alpha: 0.15\nsigma2: 9.0e-6\niso8608_class: C\n", "iso8608_class", "C", "this file also gives sigma2 = 9e-06"),
    ("alpha: 0.15\niso8608_class: C\nGd_n0: 1.0e-4\n", "Gd_n0", 1e-4, "give exactly one of"),
    ("alpha: 0.15\niso8608_class: Z\n", "iso8608_class", "Z", "must be one of ['A', 'B'"),
    ("alpha: 0.15\nGd_n0: 0.0\n", "Gd_n0", 0.0, "must be > 0 (ISO 8608 displacement PSD at n0 = 0.1 cycles/m, m^3"),
    ("iso8608_class: C\n", "alpha", "<missing>", "required key"),
    ("alpha: 0.15\niso_class: C\n", "iso_class", "C", "did you mean 'iso8608_class'?"),
])
def test_a_bad_road_file_names_the_key_and_value(tmp_path, text, key, value, allowed):
    from halfcar.model.params import load_road

    path = _road_file(tmp_path, text)
    with pytest.raises(InputError) as info:
        load_road(path)
    assert info.value.source == str(path) and info.value.key == key and info.value.value == value, str(info.value)
    assert allowed in info.value.allowed, str(info.value)


def test_road_tables_for_the_report(case, road):
    from halfcar.model.case import frequency_grid
    from halfcar.analysis.road_tables import road_tables

    omega = frequency_grid((0.1, 30.0), 100)
    tables = road_tables(case.replace(road=road, omega=omega), 20.0)
    psd = tables["psd"]
    assert list(psd.columns) == ["f_hz", "omega_rad_s", "paper", "iso8608"]
    assert np.allclose(psd.paper, road_psd(case.replace(road=road).at(20.0), omega))
    table = tables["table"].set_index("quantity").value
    assert table["iso8608_class"] == "A" and table["corner_rad_s"] == pytest.approx(3.0)


def test_the_road_figure_is_drawn_in_named_runs_only(case, road):
    from halfcar.model.case import frequency_grid
    from halfcar.glue.dag import Plan
    from halfcar.presentation.figures import FIGURES
    from halfcar.analysis.road_tables import road_tables

    import yaml
    from conftest import ROOT

    config = yaml.safe_load((ROOT / "workflow/config.yaml").read_text())
    figures = str(ROOT / "workflow/figures.yaml")
    assert "fig_road_psd" not in [f.file for f in Plan(config, figures).figures]
    named = Plan({**config, "run": "rough"}, figures)
    row = named.figure_by_file("fig_road_psd")
    assert named.figure_inputs("fig_road_psd")["road_psd"] == ["data/derived/runs/rough/spectra/road_psd.csv"]
    tables = road_tables(case.replace(road=road, omega=frequency_grid((0.1, 30.0), 100)), 20.0)
    data = {"road_psd": tables["psd"], "road": tables["table"]}
    fig = FIGURES[row.function](data, [], {**row.params, "speed": 20.0})
    ax = fig.axes[0]
    assert len(ax.get_lines()) == 3 and "class A" in ax.get_title()


def test_a_road_mode_is_typed_and_carries_its_order():
    from halfcar.model.road import EXACT, INDEPENDENT, PAPER_PADE_ORDER, RoadMode, pade_road
    from halfcar.model.readings import Readings

    assert pade_road(3) == RoadMode("pade", 3) != pade_road(2) and str(pade_road(3)) == "Padé order 3"
    assert Readings().pade_order == PAPER_PADE_ORDER == 2  # eq 65: the one default
    for bad in (lambda: RoadMode("pade"), lambda: RoadMode("exact", 2), lambda: RoadMode("pade2")):
        with pytest.raises((ValueError, InputError)):
            bad()
    with pytest.raises(InputError):
        pade_road(MAX_PADE_ORDER + 1)
    assert {EXACT, INDEPENDENT, pade_road(2), pade_road(2)} == {EXACT, INDEPENDENT, pade_road(2)}


def test_the_case_road_of_a_kind_follows_the_readings(case):
    from halfcar.model.readings import Readings
    from halfcar.model.road import EXACT, pade_road

    assert case.road_mode("pade") == pade_road(2) and case.road_mode("exact") == EXACT
    assert case.replace(readings=Readings(pade_order=4)).road_mode("pade") == pade_road(4)


@pytest.mark.parametrize("speed", [0.0, -5.0, float("nan"), True, "20"])
def test_an_operating_point_checks_its_speed_once(case, speed):
    with pytest.raises(InputError) as info:
        case.at(speed, "speeds")
    assert info.value.source == "speeds" and info.value.key == "speed"
