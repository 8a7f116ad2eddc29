"""The plants and the augmented models: structure and physics."""

import numpy as np
import pytest

from halfcar.control.augment import design_model
from halfcar.model.linear import Lin, assemble
from halfcar.model.models import fully_active, passive, slow_active


def steady_state(model, inputs=None, road=(1.0, 1.0)):
    """x with A x + B u + D w = 0."""
    u = np.zeros(len(model.inputs)) if inputs is None else np.asarray(inputs, float)
    rhs = model.B @ u + model.D @ np.asarray(road, float)
    return np.linalg.solve(model.A, -rhs)


def test_state_names_follow_eq29(vehicle):
    assert slow_active(vehicle).states == ("theta", "theta_dot", "x", "x_dot", "x1", "x1_dot", "x2", "x2_dot",
                                           "x3", "x3_dot", "x4", "x4_dot", "lpf1", "lpf1_dot", "lpf2", "lpf2_dot")
    assert passive(vehicle).n == 8 and fully_active(vehicle).n == 8


@pytest.mark.parametrize("builder", [passive, slow_active])
def test_constant_road_rise_lifts_every_body_equally(vehicle, builder):
    model = builder(vehicle)
    x = steady_state(model, road=(0.01, 0.01))
    for s in ("x", "x1", "x2"):
        assert x[model.index(s)] == pytest.approx(0.01, rel=1e-12)
    assert x[model.index("theta")] == pytest.approx(0.0, abs=1e-14)
    if builder is slow_active:
        assert x[model.index("x3")] == pytest.approx(0.01, rel=1e-12)


def test_passive_eigenvalues_are_the_hand_typed_model_s(vehicle):
    """The passive model's 8 eigenvalues against tests/support/independent.py's hand-typed matrix of eqs 2-11: four
    stable oscillatory pairs, equal to 1e-13 relative (measured 7e-16 at the paper's car)."""
    from dataclasses import asdict

    from support import independent as ind

    ours, theirs = ind.matched_eigenvalues(passive(vehicle).A, ind.rigid(asdict(vehicle))[0])
    assert np.max(np.abs(ours - theirs) / np.abs(theirs)) < 1e-13
    assert np.all(ours.real < 0) and np.sum(ours.imag > 0) == 4


def test_slow_active_with_zero_demand_is_passive_plus_filter_poles(vehicle):
    from scipy.optimize import linear_sum_assignment

    sa = np.linalg.eigvals(slow_active(vehicle).A)
    wc, z = vehicle.omega_c, vehicle.zeta_c
    filt = np.roots([1.0, 2 * z * wc, wc**2])
    expected = np.concatenate([np.linalg.eigvals(passive(vehicle).A), np.tile(filt, 4)])
    dist = np.abs(sa[:, None] - expected[None, :])
    rows, cols = linear_sum_assignment(dist)
    # the filter poles are repeated (two filters per wheel), so allow the
    # sqrt(eps) perturbation a double root suffers
    assert dist[rows, cols].max() < 1e-5 * wc


def test_slow_active_static_gain_demand_to_stroke_is_one(vehicle):
    model = slow_active(vehicle)
    for demand, stroke in (("u1", "act_stroke1"), ("u2", "act_stroke2")):
        u = np.array([1.0 if name == demand else 0.0 for name in model.inputs])
        x = steady_state(model, inputs=u, road=(0.0, 0.0))
        cx, _, _ = model.output(stroke)
        assert cx @ x == pytest.approx(1.0, rel=1e-12)


def test_fully_active_force_balance(vehicle):
    """No springs or dampers: heave and pitch have no stiffness; the forces enter as in eqs 2-5."""
    model = fully_active(vehicle)
    lam = np.linalg.eigvals(model.A)
    assert np.sum(np.abs(lam) < 1e-9) == 4  # rigid body heave and pitch without springs
    B = model.B[:, model.inputs.index("u1")]
    assert B[model.index("x_dot")] == pytest.approx(-1 / vehicle.m)
    assert B[model.index("theta_dot")] == pytest.approx(-vehicle.a / vehicle.I)
    assert B[model.index("x1_dot")] == pytest.approx(1 / vehicle.m1)


@pytest.mark.parametrize("sid,n", [("sa_ic", 22), ("sa_ic_cr", 24), ("sa_ic_crx", 22), ("fa_ic", 14), ("fa_ic_cr", 16),
                                   ("fa_ic_crx_la", 14)])
def test_design_model_dimensions(case, systems, sid, n):
    """Eq 59-61 (22 and 14 states) and eq 71-72 (two Padé states more); the exact-delay design needs no delay states."""
    model = design_model(systems[sid], case.at(20.0))
    assert model.n == n
    assert model.disturbances == (("xi_f",) if systems[sid].wheelbase == "pade" else ("xi_f", "xi_r"))


@pytest.mark.parametrize("order", range(1, 7))
def test_pade_orders_add_their_states(case, systems, order):
    model = design_model(systems["sa_ic_cr"].replace(pade_order=order), case.at(20.0))
    assert model.n == 22 + order
    assert model.states[-order:] == tuple(f"pade{k}" for k in range(1, order + 1))


def test_actuator_power_convention(vehicle):
    """Push force times extension rate: a fully active actuator acting as a damper (u = c * stroke rate, a tension
    that grows with extension) absorbs power, and the slow-active actuator carries the spring force."""
    fa = fully_active(vehicle)
    force = fa.output("act_force1")[1]
    rate = fa.output("act_rate1")[0]
    assert force[fa.inputs.index("u1")] == -1.0  # the push is minus the tension u1
    xa_dot = fa.index("x_dot"), fa.index("theta_dot"), fa.index("x1_dot")
    assert rate[xa_dot[0]] == 1.0 and rate[xa_dot[1]] == pytest.approx(vehicle.a) and rate[xa_dot[2]] == -1.0
    sa = slow_active(vehicle)
    f = sa.output("act_force2")[0]
    assert f[sa.index("x2")] == pytest.approx(vehicle.k2) and f[sa.index("x4")] == pytest.approx(-vehicle.k2)


def test_driver_acceleration_readings(vehicle):
    model = passive(vehicle)
    heave, pitch = model.A[model.index("x_dot")], model.A[model.index("theta_dot")]
    rear, front = passive(vehicle, "rear"), passive(vehicle, "front")
    assert np.allclose(rear.output("a_d")[0], heave - vehicle.d * pitch)
    assert np.allclose(front.output("a_d")[0], heave + vehicle.d * pitch)


def test_outputs_by_name_refuse_unknown_names(vehicle):
    with pytest.raises(KeyError, match="unknown"):
        passive(vehicle).output(Lin.of("q1"))


def test_assemble_rejects_unknown_names():
    with pytest.raises(KeyError, match="unknown"):
        assemble({"x": Lin.of("y")}, ["x"], [], [])
