"""Every table the claims ledger reads, for one car, in one process.

The pipeline computes these tables in separate jobs (so they fan out on a
cluster); a study of many cars computes them here, car by car, with the same
functions.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import pandas as pd

from .case import Case
from .evaluation import nominal_results, preview_sweep, speed_sweep
from .models import passive
from .params import Bump
from .simulate import bump_response, peak_table
from .synthesis import Design, design, designs_over_speeds
from .systems import System
from .tables import table4, table5


@dataclass(frozen=True)
class RunSettings:
    """The run settings of section 4 (m/s, s); the values are the run's config (workflow/config.yaml)."""

    speed: float
    preview_time: float
    speeds: tuple[float, ...]
    preview_times: tuple[float, ...]
    bump_speed: float
    bump_preview_time: float
    bump_duration: float

    @classmethod
    def from_config(cls, config) -> "RunSettings":
        """From a mapping with the config's keys (the config itself, or a rule's params)."""
        return cls(float(config["speed"]), float(config["preview_time"]), tuple(map(float, config["speeds"])),
                   tuple(map(float, config["preview_times"])), float(config["bump_speed"]),
                   float(config["bump_preview_time"]), float(config["bump_duration"]))


class Designs:
    """Designs by (system, speed), each synthesised once; a speed sweep's share one Riccati solution."""

    def __init__(self, case: Case):
        self.case = case
        self.cache: dict[tuple[str, float], Design] = {}

    def get(self, system: System, speed: float) -> Design | None:
        if not system.controlled:
            return None
        key = (system.id, float(speed))
        if key not in self.cache:
            self.cache[key] = design(system, self.case, speed)
        return self.cache[key]

    def over_speeds(self, system: System, speeds: Sequence[float]) -> dict[float, Design]:
        missing = [v for v in speeds if (system.id, float(v)) not in self.cache]
        if missing:
            for v, d in designs_over_speeds(system, self.case, missing).items():
                self.cache[(system.id, v)] = d
        return {float(v): self.cache[(system.id, float(v))] for v in speeds}


def bump_table(case: Case, bump: Bump, settings: RunSettings, systems: Sequence[System],
               designs: Designs | None = None) -> tuple[pd.DataFrame, list]:
    """Peak table (and the responses) of ``systems`` over the bump."""
    designs = designs or Designs(case)
    responses = [bump_response(case, bump, settings.bump_speed, settings.bump_duration, designs.get(s, settings.bump_speed),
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
    designs = Designs(case)
    speed = {}
    for s in speed_systems:
        sys = systems[s]
        speed[s] = speed_sweep(sys, case, settings.speeds, settings.preview_time,
                               designs=designs.over_speeds(sys, settings.speeds) if sys.controlled else None)
    ready = {s: designs.get(systems[s], settings.speed) for s in nominal if systems[s].controlled}
    rms, psd = nominal_results([systems[s] for s in nominal], case, settings.speed, settings.preview_time, ready)
    return {
        "table4": table4(passive(case.vehicle, case.readings.driver_side), case.vehicle),
        "table5": table5(case, settings.speed),
        "rms": rms,
        "psd": psd,
        "speed": speed,
        "preview": pd.concat([preview_sweep(systems[s], case, settings.speed, settings.preview_times, base=ready.get(s))
                              for s in preview_systems], ignore_index=True),
        "bump": bump_table(case, bump, settings, [systems[s] for s in bump_systems], designs)[0],
    }
