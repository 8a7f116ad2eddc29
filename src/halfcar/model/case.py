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
    """The evaluation grid: log-spaced angular frequencies covering a band.

    Parameters
    ----------
    band_hz : tuple of float
        The band's edges (f1, f2), Hz, 0 < f1 < f2.
    n_freq : int
        The number of points, at least 16.

    Returns
    -------
    numpy.ndarray
        (n_freq,) angular frequencies, rad/s, from 2 pi f1 to 2 pi f2.
    """
    f1, f2 = float(band_hz[0]), float(band_hz[1])
    if not (0 < f1 < f2):
        raise InputError("band_hz", "band_hz", [f1, f2], "must satisfy 0 < f1 < f2 (Hz)")
    if int(n_freq) < 16:
        raise InputError("n_freq", "n_freq", n_freq, "must be at least 16 points")
    return 2.0 * np.pi * np.geomspace(f1, f2, int(n_freq))


@dataclass(frozen=True, eq=False)
class Case:
    """A study case: everything an evaluation needs besides the system, the speed and the preview time.

    Immutable: :meth:`replace` and :meth:`with_weight` make changed copies; :meth:`at` meets it with a speed.

    Parameters
    ----------
    vehicle : Vehicle
        The car (Table 1, SI units).
    road : Road
        The road (Table 2: alpha in 1/m, sigma2 in m^2).
    weights : WeightTable or dict of str to Weights
        The LQR weights of both families (Table 6) and any system's own (the weights file's ``systems`` section,
        :meth:`weights_of`); a plain ``{"slow_active": Weights, "fully_active": Weights}`` becomes a
        :class:`halfcar.model.params.WeightTable`.
    readings : Readings, optional
        The reading of each ambiguous passage of the paper (the documented defaults).
    omega : numpy.ndarray, optional
        (F,) evaluation grid, rad/s; RMS values integrate over it, so its ends are the band of section 4.1
        (0.1-30 Hz, F = 4000 log-spaced points, by default: :func:`frequency_grid`).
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
        """A case from the data files and a grid.

        Parameters
        ----------
        vehicle, road, weights : str or pathlib.Path
            Files with the keys of ``data/paper/vehicle.yaml``, ``road.yaml`` and ``weights.yaml``
            (:func:`load_vehicle`, :func:`load_road`, :func:`load_weights`).
        readings : Readings, optional
            The readings of the paper's ambiguous passages.
        band_hz : tuple of float, optional
            The RMS band, Hz.
        n_freq : int, optional
            Points of the log-spaced grid over the band.

        Returns
        -------
        Case

        Raises
        ------
        InputError
            A bad value in one of the files, naming the file, the key and the value.
        """
        return cls(load_vehicle(vehicle), load_road(road), load_weights(weights), readings, frequency_grid(band_hz, n_freq))

    def replace(self, **changes) -> "Case":
        """A copy with ``changes``.

        Parameters
        ----------
        **changes
            New values of ``vehicle``, ``road``, ``weights``, ``readings`` or ``omega``.

        Returns
        -------
        Case
        """
        return replace(self, **changes)

    def with_weight(self, family: str, **changes) -> "Case":
        """A copy in which one family's weights take ``changes`` (a system's own values, :attr:`WeightTable.systems`,
        still win).

        Parameters
        ----------
        family : {"slow_active", "fully_active"}
            The family of designs.
        **changes
            New values of ``rho1`` ... ``rhoR`` (:class:`Weights`).

        Returns
        -------
        Case
        """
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
        """This case at a speed: the one place a speed is checked.

        Parameters
        ----------
        speed : float
            The vehicle's speed, m/s; any finite speed > 0 (:func:`halfcar.model.params.speed_caveat` says why one
            outside the paper's 5-30 m/s is doubtful).
        source : str, optional
            What the error names as the speed's source (a file, an option).

        Returns
        -------
        OperatingPoint

        Raises
        ------
        InputError
            A speed that is not a finite number > 0.
        """
        return OperatingPoint(self, check_speed(speed, source))

    def road_mode(self, kind: str) -> RoadMode:
        """The road of a kind under this case's readings.

        Parameters
        ----------
        kind : {"independent", "exact", "pade"}
            Independent front and rear inputs, the rear input the front one delayed by exactly L / v, or through
            a Padé model of the delay (of the reading ``pade_order``).

        Returns
        -------
        RoadMode
        """
        return pade_road(self.readings.pade_order) if kind == "pade" else RoadMode(kind)


@dataclass(frozen=True, eq=False)
class OperatingPoint:
    """A case at a speed, made by :meth:`Case.at`, which checks the speed once; everything below the evaluation
    takes a point and trusts it.

    Parameters
    ----------
    case : Case
        The case.
    speed : float
        The speed, m/s.
    """

    case: Case
    speed: float

    @property
    def delay(self) -> float:
        """The wheelbase delay tau = L / v of eqs 62-65, s."""
        return self.case.vehicle.wheelbase / self.speed

    @property
    def road_pole(self) -> float:
        """alpha v, the corner of the road's shaping filter (eq 39), rad/s."""
        return self.case.road.alpha * self.speed

    @property
    def intensity(self) -> float:
        """W = 2 alpha v sigma2, the intensity of the filter's white noise (eq 40), m^2/s."""
        return 2.0 * self.road_pole * self.case.road.sigma2

    @property
    def white_noise_psd(self) -> float:
        """S_Q = W / pi, the one-sided PSD of the white noise (eq 89), m^2/s^2 per rad/s."""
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
