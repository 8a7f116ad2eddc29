"""Property tests on random, physically valid vehicles (hypothesis).

Each parameter of ``data/paper/vehicle.yaml`` is scaled independently by a
factor in [0.6, 1.4] (masses, inertia, stiffnesses, dampers, geometry, the
actuator filter), and the invariants below must hold for every such car:

* the passive car is asymptotically stable;
* the Riccati solution of every design is symmetric positive semidefinite and
  its closed loop is stable;
* RMS values are positive and finite (on the pipeline's grid, so the spectra
  guards, including the convergence check, pass too);
* on its own design model (the "paper" evaluation road of
  :func:`halfcar.evaluation.road_mode`), look-ahead preview never increases
  the cost ``J = E[x'Qx + u'Ru + 2x'Nu]`` the controller minimises. ``J`` is
  integrated from the PSDs of the weighted signals and the inputs on a band
  wide enough to converge, and ``J(0)`` is checked against its closed form
  ``W tr(D' P D)`` so that the monotonicity is not tested on a wrong ``J``.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.integrate import simpson

from halfcar.augment import augmented
from halfcar.evaluation import road_mode
from halfcar.linear import Lin
from halfcar.models import passive
from halfcar.params import Vehicle
from halfcar.road import white_noise_intensity, white_noise_psd
from halfcar.frequency import CRITERIA, closed_loop, frequency_grid, psd_from_response, spectra
from halfcar.synthesis import design, riccati_residual, weighted_signals
from halfcar.systems import get

from conftest import DATA

import yaml

NOMINAL = yaml.safe_load((DATA / "vehicle.yaml").read_text())
SETTINGS = settings(max_examples=20, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])

# The pipeline's grid (0.1-30 Hz, 4000 points) and a wide one for the cost J.
PIPELINE_GRID = frequency_grid((0.1, 30.0), 4000)
COST_GRID = frequency_grid((1e-4, 1e4), 8000)


def _vehicle(factors: dict) -> Vehicle:
    values = {k: v * factors[k] for k, v in NOMINAL.items()}
    values["zeta_c"] = min(values["zeta_c"], 1.0)  # a damping ratio stays in (0, 1]
    return Vehicle(**values)


vehicles = st.fixed_dictionaries({k: st.floats(0.6, 1.4) for k in NOMINAL}).map(_vehicle)
speeds = st.floats(5.0, 30.0)


@SETTINGS
@given(car=vehicles)
def test_passive_car_is_stable(car):
    lam = np.linalg.eigvals(passive(car).A)
    assert lam.real.max() < 0


@SETTINGS
@given(car=vehicles, speed=speeds, sid=st.sampled_from(["sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr"]))
def test_riccati_solution_is_symmetric_positive_semidefinite(car, road, weights, speed, sid):
    d = design(sid, car, road, weights, speed)
    P = d.P
    scale = np.abs(P).max()
    assert np.all(np.isfinite(P))
    assert np.allclose(P, P.T, rtol=0, atol=1e-12 * scale)
    assert np.linalg.eigvalsh(0.5 * (P + P.T))[0] >= -1e-9 * scale
    assert riccati_residual(d.model.A, d.model.B, d.Q, d.R, d.N, P) < 1e-8
    assert np.linalg.eigvals(d.Ac).real.max() < 0


@SETTINGS
@given(car=vehicles, speed=speeds, sid=st.sampled_from(["passive", "sa_ic", "sa_ic_cr_la", "fa_ic", "fa_ic_cr_la"]),
       evaluation=st.sampled_from(["paper", "exact"]))
def test_rms_values_are_positive_and_finite(car, road, weights, speed, sid, evaluation):
    system = get(sid)
    d = design(sid, car, road, weights, speed, 0.2) if system.controlled else None
    s = spectra(car, road, speed, PIPELINE_GRID, road_mode(system, evaluation), d)
    values = np.array([s.rms[c] for c in CRITERIA])
    assert np.all(np.isfinite(values)) and np.all(values > 0)
    assert np.all(np.isfinite(s.psd)) and np.all(s.psd >= 0)


def design_model_cost(d, car, road, speed: float, preview_time: float, family_weights, omega=COST_GRID) -> float:
    """``J`` of eq 74 on the design's own road, from the PSDs of the weighted signals and of the inputs.

    ``J = sum_i rho_i E[y_i^2] + rho_R E[u'u]`` equals ``E[x'Qx + u'Ru + 2x'Nu]``
    because ``Q, N`` and the non-``rho_R`` part of ``R`` are built from the
    weighted signals ``y_i = c_x x + c_u u`` (:func:`halfcar.synthesis.cost_matrices`).
    """
    terms = weighted_signals(family_weights, d.readings)
    truth = augmented(d.system.plant, car, road, speed, cr=d.system.cr, truth=True, readings=d.readings)
    truth = dataclasses.replace(truth, signals={**truth.signals, **{u: Lin.of(u) for u in truth.inputs}})
    names = tuple(n for n, _ in terms) + tuple(truth.inputs)
    loop = closed_loop(truth, names, d, preview_time)
    S = psd_from_response(loop.response(omega), white_noise_psd(road, speed), road_mode(d.system, "paper"),
                          car.delay(speed), omega)
    mean_square = simpson(S, x=omega, axis=0)
    rho = np.array([w for _, w in terms] + [family_weights.rhoR] * len(truth.inputs))
    return float(rho @ mean_square)


@SETTINGS
@given(car=vehicles, speed=speeds, preview_time=st.floats(0.01, 0.6), sid=st.sampled_from(["sa_ic_la", "fa_ic_la"]))
def test_preview_never_increases_the_design_cost(car, road, weights, speed, preview_time, sid):
    d = design(sid, car, road, weights, speed, preview_time)
    w = weights[d.system.plant]
    j0 = design_model_cost(d, car, road, speed, 0.0, w)
    # The optimal cost without preview: J = W tr(D' P D) for white noise of intensity W.
    closed_form = white_noise_intensity(road, speed) * float(np.trace(d.model.D.T @ d.P @ d.model.D))
    assert j0 == pytest.approx(closed_form, rel=1e-3)
    jp = design_model_cost(d, car, road, speed, preview_time, w)
    assert np.isfinite(jp) and jp > 0
    assert jp <= j0 * (1 + 1e-9)


def test_nominal_preview_cost_drops_measurably(vehicle, road, weights):
    """The property above is not vacuous: at the paper's values, 0.2 s of preview lowers J by several per cent."""
    for sid in ("sa_ic_la", "fa_ic_la"):
        d = design(sid, vehicle, road, weights, 20.0, 0.2)
        w = weights[d.system.plant]
        assert design_model_cost(d, vehicle, road, 20.0, 0.2, w) < 0.95 * design_model_cost(d, vehicle, road, 20.0, 0.0, w)
