"""A study case (everything an evaluation needs besides the system, the speed and the preview time), the operating
point where it meets a speed, and the run settings of section 4."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Mapping

import numpy as np

from .params import InputError, Road, Vehicle, Weights, WeightTable, check_speed, load_road, load_vehicle, load_weights
from .readings import Readings
from .road import RoadMode, pade_road

DEFAULT_BAND_HZ = (0.1, 30.0)
DEFAULT_N_FREQ = 4000


def frequency_grid(band_hz: tuple[float, float] = DEFAULT_BAND_HZ, n_freq: int = DEFAULT_N_FREQ) -> np.ndarray:
    """Log-spaced angular frequencies (rad/s) covering ``band_hz`` (Hz) with ``n_freq`` points."""
    f1, f2 = float(band_hz[0]), float(band_hz[1])
    if not (0 < f1 < f2):
        raise InputError("band_hz", "band_hz", [f1, f2], "must satisfy 0 < f1 < f2 (Hz)")
    if int(n_freq) < 16:
        raise InputError("n_freq", "n_freq", n_freq, "must be at least 16 points")
    return 2.0 * np.pi * np.geomspace(f1, f2, int(n_freq))


@dataclass(frozen=True, eq=False)
class Case:
    """The car (Table 1), road (Table 2), weights (Table 6, both families), readings and frequency grid.

    vehicle: :class:`halfcar.Vehicle` (SI units). road: :class:`halfcar.Road` (alpha 1/m, sigma2 m^2).
    weights: a :class:`halfcar.model.params.WeightTable` (a plain ``{"slow_active": Weights, "fully_active":
    Weights}`` becomes one), each family's and any system's own (:meth:`weights_of`). readings: :class:`halfcar.Readings`,
    the reading of each ambiguous passage. omega: (F,) evaluation grid, rad/s; RMS values integrate over
    it, so its ends are the band of section 4.1 (0.1-30 Hz, F = 4000 log-spaced points, by default).
    """

    vehicle: Vehicle
    road: Road
    weights: Mapping[str, Weights]
    readings: Readings = Readings()
    omega: np.ndarray = field(default_factory=frequency_grid)

    def __post_init__(self):
        if not isinstance(self.weights, WeightTable):
            object.__setattr__(self, "weights", WeightTable(dict(self.weights)))

    @classmethod
    def from_files(cls, vehicle: str | Path, road: str | Path, weights: str | Path, readings: Readings = Readings(),
                   band_hz: tuple[float, float] = DEFAULT_BAND_HZ, n_freq: int = DEFAULT_N_FREQ) -> "Case":
        """A case from the data files (``data/paper/*.yaml`` keys) and a grid."""
        return cls(load_vehicle(vehicle), load_road(road), load_weights(weights), readings, frequency_grid(band_hz, n_freq))

    def replace(self, **changes) -> "Case":
        """A copy with ``changes`` (``vehicle``, ``road``, ``weights``, ``readings`` or ``omega``)."""
        return replace(self, **changes)

    def with_weight(self, family: str, **changes) -> "Case":
        """A copy whose ``family`` weights (``slow_active`` or ``fully_active``) take ``changes`` (a system's own
        values, :attr:`WeightTable.systems`, still win)."""
        return replace(self, weights=self.weights.with_family(family, **changes))

    def with_own_weights(self, system_id: str, **values) -> "Case":
        """A copy in which system ``system_id`` is designed with ``values`` (any of rho1..rhoR) over its family's."""
        return replace(self, weights=self.weights.with_system(system_id, **values))

    def weights_of(self, system) -> Weights:
        """The weights ``system`` (a :class:`halfcar.model.systems.System`) is designed with: its family's, with
        its own values of the weights file's ``systems`` section."""
        return self.weights.of(system)

    @property
    def band_hz(self) -> tuple[float, float]:
        return float(self.omega[0] / (2 * np.pi)), float(self.omega[-1] / (2 * np.pi))

    def at(self, speed: float, source: str = "speed") -> "OperatingPoint":
        """This case at ``speed`` (m/s): the one place a speed is checked (an :class:`InputError` on ``source``)."""
        return OperatingPoint(self, check_speed(speed, source))

    def road_mode(self, kind: str) -> RoadMode:
        """The road of ``kind`` (``independent``, ``exact`` or ``pade``) under this case's readings: a Padé road has
        the order of the reading ``pade_order``."""
        return pade_road(self.readings.pade_order) if kind == "pade" else RoadMode(kind)


@dataclass(frozen=True, eq=False)
class OperatingPoint:
    """A case at a speed, made by :meth:`Case.at`, which checks the speed once; everything below the evaluation
    takes a point and trusts it.

    case: the :class:`Case`; speed: m/s. Derived from them: ``delay`` tau = L / v (s, the wheelbase delay of eqs
    62-65), ``road_pole`` alpha v (rad/s, the corner of the road's shaping filter, eq 39), ``intensity``
    W = 2 alpha v sigma2 of the filter's white noise (m^2/s, eq 40) and its one-sided PSD ``white_noise_psd``
    S_Q = W / pi (m^2/s^2 per rad/s, eq 89).
    """

    case: Case
    speed: float

    @property
    def delay(self) -> float:
        return self.case.vehicle.wheelbase / self.speed

    @property
    def road_pole(self) -> float:
        return self.case.road.alpha * self.speed

    @property
    def intensity(self) -> float:
        return 2.0 * self.road_pole * self.case.road.sigma2

    @property
    def white_noise_psd(self) -> float:
        return self.intensity / np.pi

    def preview_windows(self, system, preview_time: float) -> dict[str, float]:
        """The preview window (s) of each previewed white noise of ``system``'s design at this point, the run
        previewing ``preview_time`` (s): :meth:`halfcar.model.systems.System.preview_windows` with this point's delay."""
        return system.preview_windows(preview_time, self.delay)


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
