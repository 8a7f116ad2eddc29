"""The performance criteria of the paper (section 3.1, Table 5) and their units: one table.

Each criterion is a named signal of the models (:mod:`halfcar.models`,
:mod:`halfcar.augment`); this table says how it is reported. Internally every
signal is in SI units (m, m/s^2); the paper reports accelerations in g, so a
criterion carries the factor from its SI value to its reporting unit. The
actuator signals (beyond the paper) are in :mod:`halfcar.moments`.
"""

from __future__ import annotations

from dataclasses import dataclass

GRAVITY = 9.81  # m/s^2 per g, as the paper reports accelerations in g


@dataclass(frozen=True)
class Criterion:
    """A reported signal: ``name`` of the model signal, its reporting ``unit`` and the factor from SI to it."""

    name: str
    label: str
    short: str
    unit: str
    scale: float = 1.0

    @property
    def psd_unit(self) -> str:
        """Unit of its one-sided PSD in rad/s, e.g. ``m^2/(rad/s)``."""
        return f"{self.unit}^2/(rad/s)"


TABLE = (
    Criterion("FTD", "front tyre deflection", "front tyre defl.", "m"),
    Criterion("RTD", "rear tyre deflection", "rear tyre defl.", "m"),
    Criterion("FSD", "front suspension deflection", "front susp. defl.", "m"),
    Criterion("RSD", "rear suspension deflection", "rear susp. defl.", "m"),
    Criterion("HPA", "human perceived acceleration", "HPA", "g", 1.0 / GRAVITY),
)
CRITERIA = tuple(c.name for c in TABLE)
BY_NAME = {c.name: c for c in TABLE}


def criterion(name: str) -> Criterion:
    """The table row of ``name`` (``KeyError`` naming the known criteria otherwise)."""
    try:
        return BY_NAME[name]
    except KeyError:
        raise KeyError(f"unknown criterion {name!r}; known are {list(CRITERIA)}") from None


def scale(name: str) -> float:
    """Factor from the SI value of signal ``name`` to its reporting unit (1 for signals not in the table)."""
    return BY_NAME[name].scale if name in BY_NAME else 1.0


def unit(name: str) -> str:
    """Reporting unit of ``name``."""
    return criterion(name).unit
