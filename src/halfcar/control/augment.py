"""Augmented models: road filter, HPA filter, integral states, Padé delay.

Two models are built from the same blocks:

* the **design model** of eqs 59-61 (no wheelbase preview, disturbances
  ``xi_f, xi_r`` independent) or eqs 71-72 (wheelbase preview: the rear
  white noise is the Padé-delayed front one, single disturbance ``xi_f``);
* the **truth model** used to evaluate a design on any road: the same states,
  but the rear road filter is always driven by its own input ``xi_r``; the
  Padé states, when present, are the controller's internal delay model driven
  by ``xi_f`` only. Feeding ``xi_r = G(s) xi_f`` with ``G`` the Padé form gives
  back the design model exactly; ``G = exp(-s tau)`` is the exact delay.

State order follows eq 60 and 72: plant, road ``xo1, xo2`` (m), HPA filter
``q1, q2``, integrals ``p1, p2`` (m s), Padé ``pade1 .. padeN``.
"""

from __future__ import annotations

from functools import lru_cache

from ..model.case import OperatingPoint
from ..model.linear import Lin, StateSpace, assemble
from ..model.models import plant as build_plant
from ..model.road import pade_block
from ..model.systems import System

L = Lin.of

ROAD_STATES = ("xo1", "xo2")
HPA_STATES = ("q1", "q2")
INTEGRAL_STATES = ("p1", "p2")
PADE_PREFIX = "pade"

# Eq 58 (Muller et al., 1979): vertical human-perception shaping filter,
# a_p = h_q^T q with q' = A_q q + g_q a_d; transfer (50 s + 500) / (s^2 + 50 s + 1200).
HPA_FILTER = {"a21": -1200.0, "a22": -50.0, "h1": 500.0, "h2": 50.0}
INTEGRANDS = {"suspension_deflection": ("FSD", "RSD"), "actuator_stroke": ("act_stroke1", "act_stroke2")}


def hpa_block(a_d: Lin, f: dict = HPA_FILTER) -> tuple[dict[str, Lin], Lin]:
    """Rates of the HPA filter states driven by ``a_d``, and the HPA signal (m/s^2)."""
    rates = {"q1": L("q2"), "q2": L("q1", f["a21"]) + L("q2", f["a22"]) + a_d}
    return rates, L("q1", f["h1"]) + L("q2", f["h2"])


def road_block(road_pole: float, front: Lin, rear: Lin) -> dict[str, Lin]:
    """Shaping filters of eq 39/42 for the front and rear road displacement, pole ``-alpha v`` (``road_pole`` in rad/s)."""
    return {"xo1": L("xo1", -road_pole) + front, "xo2": L("xo2", -road_pole) + rear}


def augmented(plant_kind: str, point: OperatingPoint, *, pade_order: int | None = None, truth: bool = False) -> StateSpace:
    """The augmented model of a plant of ``point``'s case (its vehicle, road and readings) at ``point``'s speed.

    ``pade_order``: include Padé wheelbase-delay states of that order (eq 62-72).
    ``truth``: build the evaluation model (rear road input kept as its own
    disturbance ``xi_r``) rather than the design model. The passive plant gets
    no integral states (it has no controller to use them).

    A model depends on the vehicle, the readings, the road pole and the delay only, and a sweep or a search asks
    for the same one many times: it is built once (:func:`_augmented`) and its matrices are read-only.
    """
    c = point.case
    return _augmented(plant_kind, c.vehicle, c.readings, point.road_pole, point.delay, pade_order, truth)


@lru_cache(maxsize=1024)
def _augmented(plant_kind: str, vehicle, readings, road_pole: float, delay: float, pade_order: int | None,
               truth: bool) -> StateSpace:
    base = build_plant(plant_kind, vehicle, readings.driver_side)
    rates = dict(base.rates)
    signals = dict(base.signals)
    states = list(base.states) + list(ROAD_STATES) + list(HPA_STATES)
    disturbances = ["xi_f", "xi_r"]

    rear = L("xi_r")
    pade_states: tuple[str, ...] = ()
    if pade_order is not None:
        pade_rates, delayed, pade_states = pade_block(delay, pade_order, L("xi_f"), PADE_PREFIX)
        rates.update(pade_rates)
        if not truth:
            rear = delayed
            disturbances = ["xi_f"]
    rates.update(road_block(road_pole, L("xi_f"), rear))

    hpa_rates, hpa_signal = hpa_block(signals["a_d"])
    rates.update(hpa_rates)
    signals["HPA"] = hpa_signal

    if base.inputs:
        for p, name in zip(INTEGRAL_STATES, INTEGRANDS[readings.integral_signal]):
            rates[p] = signals[name]
            signals[p] = L(p)
        states += list(INTEGRAL_STATES)
    states += list(pade_states)
    return assemble(rates, states, base.inputs, disturbances, signals).frozen()


def design_model(system: System, point: OperatingPoint) -> StateSpace:
    """The design model of ``system`` at ``point`` (eq 59-61, or eq 71-72 with Padé delay states)."""
    return augmented(system.plant, point, pade_order=system.design_pade_order(point.case.readings.pade_order))


def truth_model(system: System | None, point: OperatingPoint) -> StateSpace:
    """The evaluation model of ``system`` (``None``: the passive car) at ``point``: the design model's states, both
    road noises as inputs."""
    if system is None or not system.controlled:
        return augmented("passive", point, truth=True)
    return augmented(system.plant, point, pade_order=system.design_pade_order(point.case.readings.pade_order), truth=True)
