"""The science behind each pipeline job (halfcar.analysis.replicate, halfcar.analysis.tables, halfcar.control.preflight), tested without the
pipeline: each job-level table against the routines it is made of, or against a physics invariant."""

import numpy as np
import pandas as pd
import pytest

from halfcar.model.case import frequency_grid
from halfcar.model.criteria import CRITERIA
from halfcar.analysis.evaluation import designs_for, evaluate, nominal_results
from halfcar.analysis.moments import actuator_cost, actuator_cost_table, spectral_actuator_cost, wide_point
from halfcar.analysis.montecarlo import MonteCarloSettings
from halfcar.model.params import InputError, read_yaml_document
from halfcar.model.models import check_passive_stable
from halfcar.control.preflight import check_designs, check_rho_r_candidates, preflight
from halfcar.analysis.replicate import (bump_table, bump_tables, design_tables, exact_preview_table, monte_carlo_results,
                               nominal_tables)
from halfcar.model.systems import find
from halfcar.analysis.tables import passive_tables, table5

from conftest import DATA

SPEED, TP = 20.0, 0.2


@pytest.fixture(scope="module")
def coarse(case):
    """The paper's case on a coarse grid: the tables' structure and invariants, not their accuracy."""
    return case.replace(omega=frequency_grid((0.1, 30.0), 400))


@pytest.fixture(scope="module")
def nominal(coarse, systems):
    return nominal_tables(coarse, systems, SPEED, TP, (1, 2))


def test_the_nominal_job_is_its_routines(coarse, systems, nominal):
    assert set(nominal) == {"rms", "psd", "eigenvalues", "design_checks", "exact_preview", "pade_order", "actuator_cost"}
    rms, _ = nominal_results(systems.values(), coarse.at(SPEED), TP)
    pd.testing.assert_frame_equal(nominal["rms"], rms)
    assert set(nominal["design_checks"].system) == {s for s, row in systems.items() if row.controlled}
    assert sorted(set(nominal["pade_order"].pade_order)) == [0, 1, 2]


def test_closed_loop_eigenvalues_are_stable_and_one_per_state(coarse, systems, nominal):
    eigs, checks = nominal["eigenvalues"], nominal["design_checks"].set_index("system")
    assert (eigs.real < 0).all()
    counts = eigs.groupby("system").size()
    designs = designs_for(["sa_ic", "fa_ic_cr_la"], coarse.at(SPEED))
    again, _ = design_tables(designs)
    for sid, d in designs.items():
        assert counts[sid] == len(d.closed_loop_eigenvalues) and checks.loc[sid, "states"] == d.model.n
        mine = again[again.system == sid][["real", "imag"]].to_numpy()
        assert np.allclose(mine, eigs[eigs.system == sid][["real", "imag"]].to_numpy())


def test_zero_look_ahead_equals_no_look_ahead(systems, nominal):
    """In the exact-preview table a look-ahead system at t_p = 0 is the same system without look-ahead
    (the look-ahead does not change the Riccati gains, and a window of zero previews nothing)."""
    ep = nominal["exact_preview"].set_index(["system", "mode", "preview_s"])
    for s in systems.values():
        if s.look_ahead and s.wheelbase in ("pade", "exact"):
            twin = find(systems, plant=s.plant, wheelbase=s.wheelbase, look_ahead=False)
            for mode in ("exact", "pade"):
                a, b = ep.loc[(s.id, mode, 0.0)], ep.loc[(twin.id, mode, 0.0)]
                assert np.allclose(a[list(CRITERIA)].to_numpy(float), b[list(CRITERIA)].to_numpy(float), rtol=1e-9), s.id
            assert (s.id, "exact", TP) in ep.index
        elif s.wheelbase == "none":
            assert s.id not in ep.index.get_level_values(0)


def test_exact_preview_rows_are_evaluations(coarse, systems, nominal):
    designs = designs_for(["fa_ic_crx_la"], coarse.at(SPEED))
    table = exact_preview_table({"fa_ic_crx_la": systems["fa_ic_crx_la"]}, designs, coarse.at(SPEED), TP, nominal["rms"])
    direct = evaluate("fa_ic_crx_la", coarse.at(SPEED), TP, ("exact",), designs["fa_ic_crx_la"])["exact"].rms
    row = table[(table["mode"] == "exact") & (table.preview_s == TP)].iloc[0]
    for c in CRITERIA:
        assert row[c] == pytest.approx(direct[c], rel=1e-12)


def test_the_actuator_table_agrees_with_the_cross_spectra_route(coarse, systems):
    point = coarse.at(SPEED)
    designs = designs_for(["sa_ic_cr_la"], point)
    table = actuator_cost_table(point, designs, TP)
    cov = actuator_cost(point, designs["sa_ic_cr_la"], TP)
    spectral = spectral_actuator_cost(wide_point(point), designs["sa_ic_cr_la"], TP)
    assert list(table.actuator) == [row["actuator"] for row in cov] == [row["actuator"] for row in spectral]
    for row, c, s in zip(table.itertuples(), cov, spectral):
        assert row.power_mean_W == c["power_mean_W"]
        assert s["force_rms_N"] == pytest.approx(row.force_rms_N, rel=1e-4)  # full band on the wide grid
        assert s["power_rms_W"] == pytest.approx(row.power_rms_W, rel=1e-4)


def test_the_bump_job_is_its_routines(coarse, bump, systems):
    shown = [systems[s] for s in ("passive", "sa_ic_cr_la")]
    tables = bump_tables(coarse, bump, shown, 10.0, 4.0, 0.3)
    peaks, _ = bump_table(coarse, bump, _settings(10.0, 4.0, 0.3), shown)
    pd.testing.assert_frame_equal(tables["peaks"], peaks)
    assert list(tables["histories"].system.unique()) == ["passive", "sa_ic_cr_la"]
    assert set(tables["integrator"].system) == {"passive", "sa_ic_cr_la"} and (tables["integrator"].max_abs_diff_rel < 1e-4).all()


def _settings(speed, duration, tp):
    from halfcar.model.case import RunSettings

    return RunSettings(20.0, 0.2, (20.0,), (0.2,), speed, tp, duration)


def test_the_monte_carlo_is_judged_against_the_rms_table_it_is_given(coarse, systems):
    """The frequency-domain values come from the RMS table passed in: doubled, no pooled interval holds them."""
    shown = {"passive": systems["passive"]}
    rms, _ = nominal_results(shown.values(), coarse.at(SPEED), TP)
    settings = MonteCarloSettings(replicates=8, max_replicates=8, record_s=10.0)
    honest = monte_carlo_results(coarse, shown, SPEED, TP, rms, settings)["table"].set_index("criterion")
    doubled = rms.assign(**{c: 2 * rms[c] for c in CRITERIA})
    wrong = monte_carlo_results(coarse, shown, SPEED, TP, doubled, settings)["table"].set_index("criterion")
    exact = rms[rms["mode"] == "exact"].iloc[0]
    for c in CRITERIA:
        assert honest.loc[c, "rms_frequency"] == exact[c] and wrong.loc[c, "rms_frequency"] == 2 * exact[c]
        assert honest.loc[c, "rms_time"] == wrong.loc[c, "rms_time"]  # the simulation itself does not read the table
        assert not wrong.loc[c, "ci_low"] <= 2 * exact[c] <= wrong.loc[c, "ci_high"]


def test_the_passive_job_is_its_routines(coarse):
    reference = read_yaml_document(DATA / "reference.yaml", "reference")
    tables = passive_tables(coarse, SPEED, reference)
    pd.testing.assert_frame_equal(tables["table5"], table5(coarse.at(SPEED)))
    assert set(tables["psd"]["mode"]) == {"exact", "pade", "independent"}
    # the covariance cross-check: the PSD integral over the wide band meets the full-band covariance
    assert (tables["cross_check"].filter(like="rel").abs().to_numpy() < 1e-3).all()


def test_the_preflight_passes_the_paper_and_names_what_fails(case):
    files = {"vehicle": "vehicle.yaml", "weights": "weights.yaml"}
    checked = preflight(case, files, SPEED, (10.0, 20.0), (1e-4, 30.0))
    assert checked["passive_max_real"] < 0 and {(d["system"], d["speed"]) for d in checked["designs"]} == {
        (s, v) for s in ("sa_ic", "fa_ic") for v in (10.0, 20.0)}
    with pytest.raises(InputError) as info:
        check_designs(case.with_weight("slow_active", rhoR=1e-30), (20.0,), "stiff.yaml")
    assert info.value.source == "stiff.yaml" and info.value.key == "slow_active"
    with pytest.raises(InputError) as info:
        check_rho_r_candidates(case, SPEED, [1.0, 1e-30, 3.0], "config.yaml")
    assert info.value.key == "rho_r_candidates[1]" and info.value.value == 1e-30
    assert check_passive_stable(case.vehicle, "vehicle.yaml") == checked["passive_max_real"]
