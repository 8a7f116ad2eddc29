"""LQR synthesis: Riccati residuals, stability, weights, independent routes."""

from dataclasses import asdict

import numpy as np
import pytest
import scipy.linalg as sla

from halfcar.model.readings import Readings
from support import independent as ind
from support import handmade
from halfcar.control.synthesis import SynthesisError, design, designs_over_speeds, lqr
from halfcar.model.systems import load_systems

CONTROLLED = [sid for sid, s in load_systems().items() if s.controlled]


@pytest.fixture(scope="module")
def designs(case):
    return {s: design(s, case.at(20.0)) for s in CONTROLLED}


@pytest.mark.parametrize("sid", CONTROLLED)
def test_every_design_is_stable_with_small_residual(designs, sid):
    """The Riccati equation and the closed loop, recomputed here from the design's matrices (not its own checks)."""
    d = designs[sid]
    A, B = d.model.A, d.model.B
    assert ind.riccati_residual(A, B, d.Q, d.R, d.N, d.P) < 1e-10
    assert np.allclose(d.K1, np.linalg.solve(d.R, d.N.T + B.T @ d.P))  # eq 79
    lam = np.linalg.eigvals(A - B @ d.K1)
    assert lam.real.max() < 0
    # The road filters' poles (-alpha v) are not the controller's to move: the plant's own poles must be stable too.
    plant = [i for i, name in enumerate(d.model.states) if not name.startswith(("xo", "pade"))]
    assert np.linalg.eigvals((A - B @ d.K1)[np.ix_(plant, plant)]).real.max() < 0
    assert np.linalg.eigvalsh(d.P)[0] >= -1e-9 * np.linalg.eigvalsh(d.P)[-1]


@pytest.mark.parametrize("sid", ["sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr"])
def test_designs_shared_over_speeds_equal_fresh_ones(case, sid):
    """designs_over_speeds (one Riccati solution, a Sylvester and a Lyapunov equation per speed) against design()."""
    speeds = [5.0, 20.0, 30.0]
    shared = designs_over_speeds(sid, [case.at(v) for v in speeds])
    for v in speeds:
        fresh = design(sid, case.at(v))
        for name in ("K1", "P", "Ac"):
            a, b = getattr(shared[v], name), getattr(fresh, name)
            assert np.allclose(a, b, rtol=1e-9, atol=1e-10 * np.abs(b).max()), (sid, v, name)


@pytest.mark.parametrize("sid", ["sa_ic", "sa_ic_cr", "fa_ic", "fa_ic_cr"])
def test_matches_the_transformed_problem(designs, sid):
    """Eq 81-82: the cross term removed by A_n = A - B R^-1 N', Q_n = Q - N R^-1 N'."""
    d = designs[sid]
    A, B = d.model.A, d.model.B
    Rinv = np.linalg.inv(d.R)
    An = A - B @ Rinv @ d.N.T
    Qn = d.Q - d.N @ Rinv @ d.N.T
    P = sla.solve_continuous_are(An, B, 0.5 * (Qn + Qn.T), d.R)
    assert np.allclose(P, d.P, rtol=1e-7, atol=1e-9 * np.abs(d.P).max())
    K = Rinv @ (d.N.T + B.T @ P)  # eq 79
    assert np.allclose(K, d.K1, rtol=1e-7, atol=1e-9 * np.abs(d.K1).max())


@pytest.mark.parametrize("sid", ["sa_ic", "fa_ic_cr"])
def test_matches_python_control(designs, sid):
    control = pytest.importorskip("control")
    d = designs[sid]
    K, S, E = control.lqr(d.model.A, d.model.B, d.Q, d.R, d.N)
    assert np.allclose(np.asarray(K), d.K1, rtol=1e-6, atol=1e-8 * np.abs(d.K1).max())
    from scipy.optimize import linear_sum_assignment

    E, ours = np.asarray(E), d.closed_loop_eigenvalues
    dist = np.abs(E[:, None] - ours[None, :])
    rows, cols = linear_sum_assignment(dist)
    assert (dist[rows, cols] / np.abs(ours[cols])).max() < 1e-6


def test_cost_weights_come_from_named_signals(designs, weights):
    """Q has exactly the tyre-deflection weight on the wheel state x1 (no other term touches x1^2)."""
    d = designs["fa_ic"]
    i = d.model.index("x1")
    # FTD = x1 - xo1 weighted by rho2; FSD = x + a theta - x1 by rho3; rho1 = 0 for the fully active car
    assert d.Q[i, i] == pytest.approx(weights["fully_active"].rho2 + weights["fully_active"].rho3)
    assert d.R[0, 0] == pytest.approx(weights["fully_active"].rhoR)


def test_feedforward_gain_is_eq80(designs, weights):
    """K2 = R^-1 B' (eq 80), with R the single slow-active input weight rho_R on each actuator."""
    d = designs["sa_ic_cr_la"]
    assert np.allclose(d.K2, d.model.B.T / weights["slow_active"].rhoR)


def test_unstabilisable_problem_is_refused():
    A = np.array([[1.0, 0.0], [0.0, -1.0]])
    B = np.array([[0.0], [1.0]])
    with pytest.raises(SynthesisError, match="stabilisable"):
        lqr(A, B, np.eye(2), np.eye(1), np.zeros((2, 1)), context="toy")


# Worst disagreement of a gain column (max over both inputs, relative to the column's largest entry; the HPA filter
# columns q1, q2 left out, see below): measured 6.5e-13 (sa_ic) and 6.4e-12 (sa_ic_cr) at the paper's car, at most
# 3.9e-11 over 200 random cars (factors 0.6-1.4, 5-30 m/s). Bound 5e-11. The q columns are rounding: at most 3.7e-14 of
# the largest gain measured; bound 1e-12.
GAIN_TOLERANCE = 5e-11
VANISHING_GAIN = 1e-12


@pytest.mark.parametrize("sid", ["sa_ic", "sa_ic_cr"])
def test_weighting_raw_a_d_gives_the_hand_typed_a_d_design(case, sid):
    """Readings(weighted_acceleration="a_d"): the gains equal independent.py's LQR on its hand-typed slow-active model
    with rho1 on the raw a_d = x'' - d theta'' (the heave and pitch rows of eqs 12-13; no direct u term for this car)
    instead of the HPA, K1's columns moved onto independent.py's state order by name. The HPA filter then enters
    neither the cost nor the plant, so its gains vanish; and the HPA design differs from the a_d one by far more than
    the tolerance, so the comparison tells the readings apart."""
    c = case.replace(readings=Readings(weighted_acceleration="a_d"))
    ours = design(sid, c.at(20.0))
    p, w = asdict(c.vehicle), handmade.weights_dict(c.weights["slow_active"])
    loop = handmade.models(sid, p, c.road.alpha, 20.0)
    A, B, _, rows = loop.design
    cx, cu = handmade.slow_active_ad_row(p)
    assert not np.any(cu)
    rows_ad = dict(rows, HPA=np.concatenate([cx, np.zeros(len(rows["HPA"]) - cx.size)]))  # rho1 weights this row
    theirs, _ = ind.lqr_design(A, B, rows_ad, w)
    hpa, _ = ind.lqr_design(A, B, rows, w)
    K1 = ours.K1[:, handmade.reorder(ours.model.states, loop.names)]
    q = np.isin(loop.names, ["q1", "q2"])

    def column_error(a, b):
        return (np.abs(a - b).max(axis=0) / np.abs(b).max(axis=0))[~q].max()

    assert column_error(K1, theirs) < GAIN_TOLERANCE
    assert np.abs(K1[:, q]).max() < VANISHING_GAIN * np.abs(theirs).max()
    assert column_error(hpa, theirs) > 1e6 * GAIN_TOLERANCE


def test_exact_delay_design_is_the_ic_design(designs):
    """No delay model: the feedback of the exact-delay wheelbase preview is the IC design's (the law is all feed-forward)."""
    for family in ("sa", "fa"):
        ic, crx, crx_la = designs[f"{family}_ic"], designs[f"{family}_ic_crx"], designs[f"{family}_ic_crx_la"]
        assert np.array_equal(ic.K1, crx.K1) and np.array_equal(ic.P, crx_la.P)


# --- a system's own weights (the weights file's optional ``systems`` section) --------------------------------------

OWN = "systems:\n  sa_ic_cr:\n    rhoR: 1.0\n    source: {rhoR: a test}\n  fa_ic_crx: {rho2: 1.0e+5}\n"


def _own_weights(tmp_path, text=OWN):
    from conftest import DATA
    from halfcar.model.params import load_weights

    path = tmp_path / "weights.yaml"
    path.write_text((DATA / "weights.yaml").read_text() + text)
    return load_weights(path), path


def test_a_system_s_own_weights_win_over_its_family_s_and_no_other_system_s(case, tmp_path):
    """sa_ic_cr with its own rho_R designs exactly as the whole family would with that rho_R (the same K, bit for bit,
    a second route), the other slow-active systems keep Table 6's; a change of the family's values still reaches
    the weights the system does not set itself."""
    table, path = _own_weights(tmp_path)
    mine = case.replace(weights=table)
    assert table.of(load_systems()["sa_ic_cr"]).rhoR == 1.0 and table.systems["sa_ic_cr"] == {"rhoR": 1.0}
    assert table.of(load_systems()["sa_ic"]) == case.weights["slow_active"] and table.source == str(path)
    own = design("sa_ic_cr", mine.at(20.0))
    family = design("sa_ic_cr", case.with_weight("slow_active", rhoR=1.0).at(20.0))
    assert np.array_equal(own.K1, family.K1) and not np.allclose(own.K1, design("sa_ic_cr", case.at(20.0)).K1)
    assert np.array_equal(design("sa_ic", mine.at(20.0)).K1, design("sa_ic", case.at(20.0)).K1)
    moved = mine.with_weight("slow_active", rho2=2.0 * case.weights["slow_active"].rho2, rhoR=5.0)
    assert moved.weights_of(load_systems()["sa_ic_cr"]).rhoR == 1.0  # its own value wins
    assert moved.weights_of(load_systems()["sa_ic_cr"]).rho2 == 2.0 * case.weights["slow_active"].rho2
    fa = mine.weights_of(load_systems()["fa_ic_crx"])
    assert fa.rho2 == 1.0e5 and fa.rhoR == case.weights["fully_active"].rhoR


def test_a_rule_s_params_hold_the_weights_of_its_systems_only(case, tmp_path):
    """WeightTable.document: the families of the systems given and their own values, in the file's form; read back
    (halfcar.model.params.weights_from_mapping) it designs the same."""
    from halfcar.model.params import weights_from_mapping

    table, path = _own_weights(tmp_path)
    systems = load_systems()
    bump = table.document([systems[s] for s in ("passive", "sa_ic", "sa_ic_cr_la")])
    assert set(bump) == {"slow_active"} and bump["slow_active"] == asdict(case.weights["slow_active"])
    nominal = table.document(systems.values())
    assert set(nominal) == {"slow_active", "fully_active", "systems"}
    assert nominal["systems"] == {"sa_ic_cr": {"rhoR": 1.0}, "fa_ic_crx": {"rho2": 1.0e5}}
    back = weights_from_mapping(nominal, str(path))
    assert back == table and np.array_equal(design("sa_ic_cr", case.replace(weights=back).at(20.0)).K1,
                                            design("sa_ic_cr", case.replace(weights=table).at(20.0)).K1)


@pytest.mark.parametrize("text,key,allowed", [
    ("systems:\n  sa_ix: {rhoR: 1.0}\n", "systems.sa_ix", "controlled system of the systems table"),
    ("systems:\n  passive: {rhoR: 1.0}\n", "systems.passive", "controlled system"),
    ("systems:\n  sa_ic_cr: {rhoR: 0.0}\n", "systems.sa_ic_cr.rhoR", "> 0"),
    ("systems:\n  sa_ic_cr: {rho5: 1.0}\n", "systems.sa_ic_cr.rho5", "unknown key"),
    ("systems:\n  sa_ic_cr: {}\n", "systems.sa_ic_cr", "non-empty"),
])
def test_bad_own_weights_name_the_file_the_system_and_the_key(tmp_path, text, key, allowed):
    from halfcar.model.params import InputError

    with pytest.raises(InputError) as info:
        _own_weights(tmp_path, text)
    assert info.value.key == key and allowed in info.value.allowed and info.value.source.endswith("weights.yaml"), info.value


def test_own_weights_with_no_usable_design_are_bad_input_naming_the_system(case, tmp_path):
    """The preflight checks the families; a system's own weights are checked where it is designed: one InputError on
    the weights file's systems.<id>, by either design route."""
    from halfcar.model.params import InputError

    table, _ = _own_weights(tmp_path, "systems:\n  sa_ic_cr: {rhoR: 1.0e-30}\n")
    mine = case.replace(weights=table)
    for attempt in (lambda: design("sa_ic_cr", mine.at(20.0)), lambda: designs_over_speeds("sa_ic_cr", [mine.at(10.0), mine.at(20.0)])):
        with pytest.raises(InputError) as info:
            attempt()
        assert info.value.key == "systems.sa_ic_cr" and info.value.value == {"rhoR": 1.0e-30}
        assert "no usable LQR design" in str(info.value)
    design("sa_ic", mine.at(20.0))  # the family's own systems are untouched
    # values set in code (a weights study's member), not the file's: a failure is no input error of the file
    member = case.with_own_weights("sa_ic_cr", rhoR=1.0e-30)
    with pytest.raises(SynthesisError) as raised:
        design("sa_ic_cr", member.at(20.0))
    assert not isinstance(raised.value, InputError)
    with pytest.raises(SynthesisError):
        design("sa_ic_cr", mine.with_own_weights("sa_ic_cr", rhoR=1.0e-30).at(20.0))
