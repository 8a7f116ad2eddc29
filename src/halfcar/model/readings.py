"""Readings of the paper's ambiguous passages (the ambiguity register, ``data/paper/ambiguities.yaml``).

Each field is one choice the paper leaves open; the defaults are the readings
this replication uses, chosen on the evidence written into the ambiguity
register (``report/tables/ambiguities.csv``). The pipeline's config may
override any of them (``readings:`` in ``workflow/config.yaml``) to measure the
alternative.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any, Mapping

from .models import DRIVER_SIDES
from .params import InputError, is_number, unknown_key
from .road import PAPER_PADE_ORDER, check_pade_order

WEIGHTED_ACCELERATIONS = ("hpa", "a_d")
INTEGRAL_SIGNALS = ("suspension_deflection", "actuator_stroke")
PREVIEW_KERNELS = ("closed_loop_transpose", "as_printed")


@dataclass(frozen=True)
class Readings:
    """The chosen reading of each ambiguity.

    driver_side: where the seat is relative to the CG (issue 2, eq 56).
    weighted_acceleration: what rho1 weights, the human-perceived
        acceleration ``HPA`` or the raw ``a_d`` of eq 73 (issue 3).
    integral_signal: what the integral states of eq 32 integrate (issue 6).
    preview_kernel: ``e^{A_c^T s}`` of eq 83 or the ``e^{A_c s}`` printed in
        eqs 85 and 88 (issue 4).
    pade_order: order of the wheelbase-delay model in the design (issue 5).
    settling_fraction: a bump response has settled once it stays below this
        fraction of its own peak ("better damped", section 4.2; entry A12).
    """

    driver_side: str = "rear"
    weighted_acceleration: str = "hpa"
    integral_signal: str = "suspension_deflection"
    preview_kernel: str = "closed_loop_transpose"
    pade_order: int = PAPER_PADE_ORDER
    settling_fraction: float = 0.05

    def __post_init__(self):
        allowed = {
            "driver_side": DRIVER_SIDES,
            "weighted_acceleration": WEIGHTED_ACCELERATIONS,
            "integral_signal": INTEGRAL_SIGNALS,
            "preview_kernel": PREVIEW_KERNELS,
        }
        for key, options in allowed.items():
            value = getattr(self, key)
            if value not in options:
                raise InputError("readings", key, value, f"must be one of {list(options)}")
        try:
            check_pade_order(self.pade_order)
        except InputError as exc:
            raise InputError("readings", "pade_order", self.pade_order, exc.allowed) from None
        if not (is_number(self.settling_fraction) and 0 < self.settling_fraction < 1):
            raise InputError("readings", "settling_fraction", self.settling_fraction, "must be a number in (0, 1) (of the peak)")

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any] | None, source: str = "readings") -> "Readings":
        """Readings from overrides ``{name: value}`` (missing names keep their defaults); unknown names are refused."""
        data = dict(data or {})
        known = {f.name for f in fields(cls)}
        for key in data:
            if key not in known:
                raise InputError(source, f"readings.{key}", data[key], unknown_key(key, known, "reading"))
        return cls(**data)

    def replace(self, **changes) -> "Readings":
        """A copy with ``changes`` (checked)."""
        return Readings(**{**asdict(self), **changes})

    def as_dict(self) -> dict[str, Any]:
        """The readings as a plain mapping (JSON-ready)."""
        return asdict(self)


# How a report names each reading (the register's words, never the field's value; $...$ is mathematics).
READING_TEXT = {
    "driver_side": {"rear": "seat behind the CG", "front": "seat in front of the CG",
                    "eq56_literal": "eq 56 as printed (pitch plus d times heave)"},
    "weighted_acceleration": {"hpa": "$\\rho_1$ on the human-perceived acceleration",
                              "a_d": "$\\rho_1$ on the raw driver acceleration (eq 73)"},
    "integral_signal": {"suspension_deflection": "integrals of the suspension deflections",
                        "actuator_stroke": "integrals of the actuator strokes"},
    "preview_kernel": {"closed_loop_transpose": "preview kernel of eq 83", "as_printed": "preview kernel as printed in eqs 85 and 88"},
}


def reading_text(field: str, value: Any) -> str:
    """The words for reading ``field`` = ``value`` (a report shows these, not the field's name)."""
    if field == "pade_order":
        return f"Padé delay model of order {value}"
    if field == "settling_fraction":
        return f"settled within {100 * float(value):g} % of the peak"
    return READING_TEXT.get(field, {}).get(value, f"{field} {value}")
