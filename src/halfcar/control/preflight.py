"""The numerical checks before any design job: a car and weights the designs can be built for.

The passive car must be stable (else its PSDs are unbounded); each family's
weights must give a stabilising LQR design at every speed the run designs at,
and so must the smallest and largest slow-active rho_R candidates. A failure is
an :class:`halfcar.model.params.InputError` on the data file (or config key) to
blame, never a failed design deep inside a job. The pipeline runs these checks
as its first job, which every design job waits for.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Iterable, Mapping, Sequence

from ..model.case import Case
from ..model.models import check_passive_stable
from ..model.params import InputError
from ..model.systems import PREFLIGHT_SYSTEMS, get
from .synthesis import SynthesisError, design



def compact(values: Mapping[str, float]) -> dict:
    """Values rounded to 6 significant digits, for a message."""
    return {k: float(f"{v:.6g}") for k, v in values.items()}


def check_designs(case: Case, speeds: Iterable[float], weights_source: str) -> list[dict]:
    """Design each family's system without preview (:data:`halfcar.model.systems.PREFLIGHT_SYSTEMS`) at each of
    ``speeds`` (m/s); the checks of each design (rows ``system, speed`` and
    :attr:`halfcar.control.synthesis.Design.checks`), or an :class:`InputError` on the weights file naming the
    family whose weights give no usable design. (A system with weights of its own is checked where it is designed:
    :func:`halfcar.control.synthesis.design` names ``systems.<id>`` of the weights file.)"""
    checked = []
    points = [case.at(v, "speeds") for v in sorted(set(map(float, speeds)))]
    for sid in PREFLIGHT_SYSTEMS:
        system = get(sid)
        for point in points:
            try:
                d = design(system, point)
            except SynthesisError as exc:
                raise InputError(weights_source, system.plant, compact(asdict(case.weights_of(system))),
                                 f"these weights give no usable LQR design for this vehicle ({exc}); rho4 and rhoR "
                                 "must be > 0 and the weights must penalise every unstable or integrating state") from None
            checked.append({"system": sid, "speed": point.speed, **d.checks})
    return checked


def check_rho_r_candidates(case: Case, speed: float, candidates: Sequence[float], source: str) -> None:
    """The smallest and the largest slow-active rho_R candidate (m^-2) must give a usable design at ``speed`` (m/s);
    an :class:`InputError` on ``source``'s ``rho_r_candidates[i]`` otherwise."""
    candidates = list(candidates)
    for i in sorted({candidates.index(min(candidates)), candidates.index(max(candidates))}):
        try:
            design("sa_ic", case.with_weight("slow_active", rhoR=float(candidates[i])).at(speed))
        except SynthesisError as exc:
            raise InputError(source, f"rho_r_candidates[{i}]", candidates[i], f"gives no usable slow-active design ({exc})") from None


def preflight(case: Case, files: Mapping[str, str], speed: float, design_speeds: Iterable[float],
              rho_r_candidates: Sequence[float], config_source: str = "workflow/config.yaml") -> dict:
    """All the checks for ``case`` (read from ``files``: vehicle, weights): the passive car's stability, the
    designs at ``design_speeds`` (m/s) and the rho_R candidates at ``speed``. Returns what was checked."""
    worst = check_passive_stable(case.vehicle, files["vehicle"], case.readings.driver_side)
    checked = check_designs(case, design_speeds, files["weights"])
    check_rho_r_candidates(case, speed, rho_r_candidates, config_source)
    return {"passive_max_real": worst, "designs": checked}
