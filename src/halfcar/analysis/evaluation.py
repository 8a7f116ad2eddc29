"""Evaluation of systems on roads: the three evaluation modes, RMS tables and sweeps.

Evaluation modes (each maps a system to the road it is evaluated on):

* ``paper``: each design on its own design road, as eqs 84-88 do: designs
  without wheelbase preview on independent front and rear inputs, Padé designs
  on the Padé road of their own order, exact-delay designs on the exact road;
  the passive reference on the paper's Padé road.
* ``pade``: every system, the passive car included, on one Padé-correlated
  road (the paper's second-order delay model; the reading ``pade_order``).
* ``exact``: every system on one road whose rear input is the front input
  delayed by exactly ``L / v``.

``paper`` against ``pade`` isolates the mixed-road effect of the paper's
comparisons; ``pade`` against ``exact`` the Padé-phase effect.
"""

from __future__ import annotations

from typing import Iterable

import pandas as pd

from ..model.case import Case, OperatingPoint, frequency_grid
from ..model.criteria import METRICS
from ..model.params import check_preview_time
from .psd import Spectra, psd_frame, spectra
from ..model.road import EVALUATION_MODES, EXACT, INDEPENDENT, RoadMode, pade_road
from ..control.synthesis import Design, design, designs_over_speeds
from ..model.systems import System, get



# What road each evaluation mode means (the module docstring says why there are three).
MODE_MEANINGS = {
    "paper": "each design on its own design road, as the paper's eqs 84-88: designs without wheelbase preview on "
             "independent front and rear inputs, Padé (Cr) designs on the Padé road of their order, exact-delay (Crx) "
             "designs on the exact road; the passive car on the paper's Padé road",
    "pade": "every system, the passive car included, on one road whose rear input is the front input through the "
            "paper's second-order Padé delay",
    "exact": "every system on one road whose rear input is the front input delayed by exactly L / v",
}


def road_mode(system: System, evaluation: str, pade_order: int) -> RoadMode:
    """The road ``system`` is evaluated on in ``evaluation``, ``pade_order`` being the reading in force."""
    if evaluation == "exact":
        return EXACT
    if evaluation == "pade":
        return pade_road(pade_order)
    if evaluation != "paper":
        raise ValueError(f"evaluation mode {evaluation!r} is not one of {EVALUATION_MODES}")
    if not system.controlled:
        return pade_road(pade_order)
    if system.wheelbase == "pade":
        return pade_road(system.design_pade_order(pade_order))
    return EXACT if system.wheelbase == "exact" else INDEPENDENT


def evaluate(system: System | str, point: OperatingPoint, preview_time: float = 0.0,
             modes: tuple[str, ...] = EVALUATION_MODES, the_design: Design | None = None,
             outputs: tuple[str, ...] = METRICS) -> dict[str, Spectra]:
    """PSDs and RMS of a system at an operating point in each evaluation mode; one response serves all modes.

    Parameters
    ----------
    system : System or str
        The system, or its id (``"sa_ic_cr_la"``); ``"passive"`` is the passive car.
    point : OperatingPoint
        The case at a speed.
    preview_time : float, optional
        The look-ahead window t_p, s (for look-ahead systems; ignored by the others).
    modes : tuple of str, optional
        Evaluation modes among ``paper`` (each design on its own design road), ``pade`` (one Padé-correlated
        road) and ``exact`` (the rear input the front one delayed by exactly L / v).
    the_design : Design, optional
        A ready design (else one is synthesised).
    outputs : tuple of str, optional
        The reported metrics (:data:`halfcar.model.criteria.METRICS`: the paper's five criteria and WK) or any
        model signals.

    Returns
    -------
    dict of str to Spectra
        The spectra in each mode.
    """
    sys = get(system)
    if sys.controlled and the_design is None:
        the_design = design(sys, point)
    roads = {m: road_mode(sys, m, point.case.readings.pade_order) for m in modes}
    by_road = spectra(point, tuple(dict.fromkeys(roads.values())), the_design if sys.controlled else None,
                      preview_time, outputs)
    return {m: by_road[r] for m, r in roads.items()}


def improvement_pct(rms: dict, reference: dict) -> dict:
    """The improvement of each RMS over a reference, in %: positive when the RMS is lower (better).

    Parameters
    ----------
    rms, reference : dict of str to float
        RMS by output (``Spectra.rms``), in the same units.

    Returns
    -------
    dict of str to float
        ``100 (1 - rms / reference)`` for each output of ``rms`` that ``reference`` has.
    """
    return {k: 100.0 * (1.0 - rms[k] / reference[k]) for k in rms if k in reference}


def rms_row(system: System, mode: str, preview_s: float, rms: dict, passive: dict) -> dict:
    """One row of ``rms_v<speed>.csv``: RMS of every metric of ``rms`` and improvement over passive in the same mode."""
    impr = improvement_pct(rms, passive)
    return {"system": system.id, "mode": mode, "preview_s": preview_s,
            **{k: rms[k] for k in rms}, **{f"{k}_impr_pct": impr[k] for k in rms}}


def nominal_results(systems: Iterable[System | str], point: OperatingPoint, preview_time: float,
                    designs: dict[str, Design] | None = None,
                    modes: tuple[str, ...] = EVALUATION_MODES,
                    metrics: tuple[str, ...] = METRICS) -> tuple[pd.DataFrame, pd.DataFrame]:
    """``rms_v<speed>.csv`` (system, mode, preview_s, metrics, improvements) and the long PSD table.

    ``designs`` supplies ready designs by system id; missing ones are
    synthesised. Look-ahead systems use ``preview_time`` (s). ``metrics``: the
    reported metrics (columns), :data:`halfcar.model.criteria.METRICS` by default.
    """
    systems = [get(s) for s in systems]
    designs = dict(designs or {})
    passive = evaluate(get("passive"), point, modes=modes, outputs=metrics)
    rows, frames = [], []
    results = {}
    for sys in systems:
        if sys.controlled and sys.id not in designs:
            designs[sys.id] = design(sys, point)
        results[sys.id] = passive if not sys.controlled else evaluate(sys, point, preview_time, modes, designs.get(sys.id),
                                                                      metrics)
    for mode in modes:
        for sys in systems:
            s = results[sys.id][mode]
            rows.append(rms_row(sys, mode, sys.look_ahead_time(preview_time), s.rms, passive[mode].rms))
            frames.append(psd_frame(s, system=sys.id, mode=mode))
    return pd.DataFrame(rows), pd.concat(frames, ignore_index=True)


def speed_sweep(system: System | str, case: Case, speeds: Iterable[float], preview_time: float = 0.0,
                modes: tuple[str, ...] = EVALUATION_MODES, designs: dict[float, Design] | None = None,
                metrics: tuple[str, ...] = METRICS) -> pd.DataFrame:
    """RMS of the ``metrics`` of one system at each speed (m/s) in each mode; the designs share one Riccati
    solution (:func:`halfcar.control.synthesis.designs_over_speeds`) unless ``designs`` gives them by speed."""
    sys = get(system)
    points = [case.at(v, "speeds") for v in speeds]
    if sys.controlled and designs is None:
        designs = designs_over_speeds(sys, points)
    rows = []
    for point in points:
        d = designs[point.speed] if sys.controlled else None
        for mode, s in evaluate(sys, point, preview_time, modes, d, metrics).items():
            rows.append({"system": sys.id, "speed": point.speed, "mode": mode, **s.rms})
    return pd.DataFrame(rows)


def preview_sweep(system: System | str, point: OperatingPoint, preview_times: Iterable[float],
                  modes: tuple[str, ...] = EVALUATION_MODES, base: Design | None = None,
                  metrics: tuple[str, ...] = METRICS) -> pd.DataFrame:
    """RMS of the ``metrics`` of a look-ahead system against preview time (s): one design (``base``, or
    synthesised), the window changes."""
    sys = get(system)
    if not sys.look_ahead:
        raise ValueError(f"{sys.id} has no look-ahead preview to sweep")
    base = base or design(sys, point)
    rows = []
    for tp in preview_times:
        tp = check_preview_time(tp, "preview_times")
        for mode, s in evaluate(sys, point, tp, modes, base, metrics).items():
            rows.append({"system": sys.id, "preview_s": tp, "mode": mode, **s.rms})
    return pd.DataFrame(rows)


def designs_for(systems: Iterable[System | str], point: OperatingPoint) -> dict[str, Design]:
    """Designs of the controlled ``systems`` at ``point``, by id."""
    return {s.id: design(s, point) for s in map(get, systems) if s.controlled}


def grid_convergence(systems: Iterable[System | str], case: Case, speed: float, preview_time: float, n_coarse: int,
                     n_fine: int, band_hz: tuple[float, float]) -> pd.DataFrame:
    """How far the RMS on an ``n_coarse``-point frequency grid is from the ``n_fine``-point one, per system, mode and
    criterion: ``system, mode, criterion, rms_fine, rms_coarse, rel_diff`` (the designs do not depend on the grid)."""
    systems = [get(s) for s in systems]
    designs = designs_for(systems, case.at(speed))
    fine, coarse = (nominal_results(systems, case.replace(omega=frequency_grid(band_hz, n)).at(speed), preview_time, designs)[0]
                    for n in (n_fine, n_coarse))
    rows = []
    for (f, c) in zip(fine.itertuples(index=False), coarse.itertuples(index=False)):
        for crit in METRICS:
            a, b = getattr(f, crit), getattr(c, crit)
            rows.append({"system": f.system, "mode": f.mode, "criterion": crit, "rms_fine": a, "rms_coarse": b,
                         "rel_diff": b / a - 1.0})
    return pd.DataFrame(rows)
