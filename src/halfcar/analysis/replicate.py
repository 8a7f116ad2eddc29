"""The tables of each pipeline step, and every table the claims ledger reads for one car in one process.

The pipeline computes its tables in separate jobs (so they fan out on a
cluster), each job one function here (:func:`nominal_tables`,
:func:`bump_tables`, :func:`monte_carlo_results`; the passive car's are
:func:`halfcar.analysis.tables.passive_tables`), which the workflow's scripts only
call and write. A study of many cars computes the ledger's tables here, car by
car, with the same functions (:func:`ledger_tables`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping, Sequence

import pandas as pd

from ..model.case import Case, OperatingPoint, RunSettings
from ..model.criteria import METRICS
from .evaluation import designs_for, evaluate, nominal_results, preview_sweep, rms_row, speed_sweep
from ..model.models import passive
from ..control.synthesis import Design, design, designs_over_speeds
from ..model.systems import System

if TYPE_CHECKING:
    from ..model.params import Bump
    from .montecarlo import MonteCarloSettings

# Each rule job uses one or two of these entry points: the Monte Carlo, the bump simulation, the Padé-order
# study and the modal tables (scipy.optimize) are imported where they are used.

# The exact-preview table: wheelbase preview by the Padé model against the exact delay, on these roads.
EXACT_PREVIEW_MODES = ("exact", "pade")


class Designs:
    """Designs by (system, speed), each synthesised once; a speed sweep's share one Riccati solution."""

    def __init__(self, case: Case):
        self.case = case
        self.points: dict[float, OperatingPoint] = {}
        self.cache: dict[tuple[str, float], Design] = {}

    def at(self, speed: float) -> OperatingPoint:
        """The case's operating point at ``speed`` (m/s), made once."""
        if float(speed) not in self.points:
            point = self.case.at(speed)
            self.points[point.speed] = point
        return self.points[float(speed)]

    def get(self, system: System, speed: float) -> Design | None:
        if not system.controlled:
            return None
        key = (system.id, float(speed))
        if key not in self.cache:
            self.cache[key] = design(system, self.at(speed))
        return self.cache[key]

    def over_speeds(self, system: System, speeds: Sequence[float]) -> dict[float, Design]:
        missing = [v for v in speeds if (system.id, float(v)) not in self.cache]
        if missing:
            for v, d in designs_over_speeds(system, [self.at(v) for v in missing]).items():
                self.cache[(system.id, v)] = d
        return {float(v): self.cache[(system.id, float(v))] for v in speeds}


def bump_table(case: Case, bump: Bump, settings: RunSettings, systems: Sequence[System],
               designs: Designs | None = None) -> tuple[pd.DataFrame, list]:
    """Peak table (and the responses) of ``systems`` over the bump."""
    from .simulate import bump_response, peak_table

    designs = designs or Designs(case)
    point = designs.at(settings.bump_speed)
    responses = [bump_response(point, bump, settings.bump_duration, designs.get(s, settings.bump_speed),
                               settings.bump_preview_time) for s in systems]
    return pd.DataFrame(peak_table(responses, case.readings.settling_fraction)), responses


def ledger_tables(case: Case, bump: Bump, settings: RunSettings, systems: Mapping[str, System],
                  nominal: Sequence[str], speed_systems: Sequence[str], preview_systems: Sequence[str],
                  bump_systems: Sequence[str]) -> dict:
    """Table 4, Table 5, the RMS and PSD tables at the nominal speed, the sweeps and the bump peaks.

    Nothing is designed twice: the speed sweeps' designs (which include the
    nominal and bump speeds) serve the nominal tables, the preview sweep and
    the bump wherever the system and speed agree.
    """
    from .tables import table4, table5

    designs = Designs(case)
    speed = {}
    for s in speed_systems:
        sys = systems[s]
        speed[s] = speed_sweep(sys, case, settings.speeds, settings.preview_time,
                               designs=designs.over_speeds(sys, settings.speeds) if sys.controlled else None)
    point = designs.at(settings.speed)
    ready = {s: designs.get(systems[s], settings.speed) for s in nominal if systems[s].controlled}
    rms, psd = nominal_results([systems[s] for s in nominal], point, settings.preview_time, ready)
    return {
        "table4": table4(passive(case.vehicle, case.readings.driver_side), case.vehicle),
        "table5": table5(point),
        "rms": rms,
        "psd": psd,
        "speed": speed,
        "preview": pd.concat([preview_sweep(systems[s], point, settings.preview_times, base=ready.get(s))
                              for s in preview_systems], ignore_index=True),
        "bump": bump_table(case, bump, settings, [systems[s] for s in bump_systems], designs)[0],
    }


def design_tables(designs: Mapping[str, Design]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Each design's closed-loop eigenvalues (``system, index, real`` 1/s, ``imag`` rad/s; sorted by real part)
    and its checks (``system, states`` and the Riccati residual, stability margin ... of :class:`Design`)."""
    eigs, checks = [], []
    for sid, d in designs.items():
        for k, lam in enumerate(sorted(d.closed_loop_eigenvalues, key=lambda z: (z.real, z.imag))):
            eigs.append({"system": sid, "index": k, "real": lam.real, "imag": lam.imag})
        checks.append({"system": sid, "states": d.model.n, **{k: float(v) for k, v in d.checks.items()}})
    return pd.DataFrame(eigs), pd.DataFrame(checks)


def exact_preview_table(systems: Mapping[str, System], designs: Mapping[str, Design], point: OperatingPoint,
                        preview_time: float, rms: pd.DataFrame) -> pd.DataFrame:
    """The systems with wheelbase preview (Padé or exact delay) at ``point`` on the exact-delay and the
    Padé road, without look-ahead and, for look-ahead systems, at ``preview_time`` (s): rows of ``rms_v<speed>.csv``,
    improvements over the passive car of ``rms`` in the same mode."""
    passive_rms = rms[rms.system == "passive"].set_index("mode")
    rows = []
    for s in systems.values():
        if s.wheelbase not in ("pade", "exact"):
            continue
        for tp in dict.fromkeys((0.0, s.look_ahead_time(preview_time))):
            res = evaluate(s, point, tp, EXACT_PREVIEW_MODES, designs[s.id])
            for mode in EXACT_PREVIEW_MODES:
                rows.append(rms_row(s, mode, tp, res[mode].rms, {c: passive_rms.loc[mode, c] for c in METRICS}))
    return pd.DataFrame(rows)


def nominal_tables(case: Case, systems: Mapping[str, System], speed: float, preview_time: float,
                   pade_orders: Sequence[int]) -> dict[str, pd.DataFrame]:
    """Every system at the nominal ``speed`` (m/s), look-ahead over ``preview_time`` (s): ``rms`` and ``psd`` in the
    three evaluation modes, the designs' ``eigenvalues`` and ``design_checks``, the ``exact_preview`` table, the
    Padé-order study over ``pade_orders`` (``pade_order``) and what the actuators cost (``actuator_cost``)."""
    from .moments import actuator_cost_table
    from .wheelbase import pade_order_table

    point = case.at(speed)
    designs = designs_for(systems.values(), point)
    rms, psd = nominal_results(systems.values(), point, preview_time, designs)
    eigs, checks = design_tables(designs)
    return {"rms": rms, "psd": psd, "eigenvalues": eigs, "design_checks": checks,
            "exact_preview": exact_preview_table(systems, designs, point, preview_time, rms),
            "pade_order": pade_order_table(point, systems, pade_orders),
            "actuator_cost": actuator_cost_table(point, designs, preview_time)}


def bump_tables(case: Case, bump: Bump, systems: Sequence[System], speed: float, duration: float,
                preview_time: float) -> dict[str, pd.DataFrame]:
    """The sine bump at ``speed`` (m/s) for ``duration`` (s), look-ahead over ``preview_time`` (s): every system's
    time histories (``histories``), the peak table (``peaks``) and the RK4 check (``integrator``)."""
    from .simulate import bump_response, integrator_check, peak_table

    point = case.at(speed)
    designs = designs_for(systems, point)
    responses, frames, checks = [], [], []
    for s in systems:
        d = designs.get(s.id)
        resp = bump_response(point, bump, duration, d, preview_time)
        checks += integrator_check(point, bump, d, preview_time)
        responses.append(resp)
        frames.append(pd.DataFrame({"system": s.id, "t_s": resp.time, "road_front": resp.road_front,
                                    "road_rear": resp.road_rear, **resp.outputs}))
    return {"histories": pd.concat(frames, ignore_index=True),
            "peaks": pd.DataFrame(peak_table(responses, case.readings.settling_fraction)),
            "integrator": pd.DataFrame(checks)}


def monte_carlo_results(case: Case, systems: Mapping[str, System], speed: float, preview_time: float, rms: pd.DataFrame,
                        settings: MonteCarloSettings, progress=None) -> dict[str, pd.DataFrame]:
    """The time-domain Monte Carlo of every system at ``speed`` (m/s) against the exact-road RMS of ``rms``
    (``rms_v<speed>.csv``), each route's difference from the design's own road (mode ``paper``) beside it: the
    tables of :func:`halfcar.analysis.montecarlo.monte_carlo_tables`."""
    from .montecarlo import monte_carlo_tables

    by_mode = {mode: rms[rms["mode"] == mode].set_index("system").to_dict("index") for mode in ("exact", "paper")}
    point = case.at(speed)
    return monte_carlo_tables(point, systems, designs_for(systems.values(), point), by_mode["exact"], preview_time,
                              settings, progress, by_mode["paper"])
