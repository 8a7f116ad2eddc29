"""The performance criteria of the paper (section 3.1, Table 5), the reported metrics, and their units.

Two lists, kept apart: :data:`CRITERIA` are the paper's five criteria (FTD, RTD, FSD, RSD, HPA), the ones
its claims are about (the ledger reads these and only these, and ``data/paper/claims.yaml`` may name no
other); :data:`METRICS` is everything the tables report: the five and, beyond the paper, ``WK``, the seat
acceleration weighted by ISO 2631-1's Wk (:mod:`halfcar.model.iso2631`). A new reported metric is a row of
:data:`METRIC_TABLE`; it changes no claim's evidence.

Each row is a named signal of the models (:mod:`halfcar.model.models`, :mod:`halfcar.control.augment`), or, with
``weighting``, a model ``signal`` seen through a frequency weighting (applied to its frequency response, no
states added); this table says how it is reported. Internally every signal is in SI units (m, m/s^2); the
paper reports accelerations in g, so a row carries the factor from its SI value to its reporting unit. The
actuator signals (beyond the paper) are in :mod:`halfcar.analysis.moments`.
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
    signal: str | None = None  # with a weighting: the model signal it weights (else the name is the signal)
    weighting: str | None = None  # a frequency weighting of halfcar.model.iso2631.WEIGHTINGS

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
CRITERIA = tuple(c.name for c in TABLE)  # the paper's five: what the claims read
# Everything the tables report: the paper's five and, beyond the paper, today's comfort standard.
METRIC_TABLE = TABLE + (
    Criterion("WK", "ISO 2631-1 Wk-weighted seat acceleration", "Wk seat accel.", "m/s^2", 1.0, "a_d", "iso2631_wk"),
)
METRICS = tuple(c.name for c in METRIC_TABLE)
BY_NAME = {c.name: c for c in METRIC_TABLE}


def model_signal(name: str) -> str:
    """The model signal behind a reported name (``WK``: ``a_d``; a criterion or any model signal: itself)."""
    row = BY_NAME.get(name)
    return row.signal if row is not None and row.signal else name


def weighting(name: str) -> str | None:
    """The frequency weighting a reported name applies to its model signal, or ``None``."""
    row = BY_NAME.get(name)
    return row.weighting if row is not None else None


def criterion(name: str) -> Criterion:
    """The table row of ``name`` (``KeyError`` naming the known criteria otherwise)."""
    try:
        return BY_NAME[name]
    except KeyError:
        raise KeyError(f"unknown criterion {name!r}; known are {list(METRICS)}") from None


def scale(name: str) -> float:
    """Factor from the SI value of signal ``name`` to its reporting unit (1 for signals not in the table)."""
    return BY_NAME[name].scale if name in BY_NAME else 1.0


def unit(name: str) -> str:
    """Reporting unit of ``name``."""
    return criterion(name).unit
