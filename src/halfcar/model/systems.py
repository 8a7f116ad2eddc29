"""The suspension systems (paper section 4, and the exact-delay variants beyond it).

One table, ``systems.yaml`` beside this module, lists every system: its plant,
its wheelbase-preview kind and whether it uses look-ahead preview. How figures
draw a system is presentation (``halfcar/presentation/styles.yaml``). Whether and over which window a system previews the road is decided
here only (:meth:`System.preview_windows`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from .models import PLANTS
from .params import InputError, read_yaml_document
from .road import check_pade_order

WHEELBASE_KINDS = ("none", "pade", "exact")
DEFAULT_TABLE = "systems.yaml"
COLUMNS = ("id", "label", "plant", "wheelbase", "pade_order", "look_ahead")
REQUIRED = ("id", "label", "plant", "wheelbase", "look_ahead")
ID_CHARACTERS = set("abcdefghijklmnopqrstuvwxyz0123456789_")
# What each part of a label (``SA+IC+Cr+LA``, joined by ``+``) stands for; :func:`label_parts` derives a system's
# parts from its columns, so a label that disagrees with its row is caught (tests/test_cli.py).
LABEL_PARTS = {
    "Passive": "the passive car: springs and dampers only (Table 1), the reference of every improvement",
    "SA": "slow-active: an actuator in series with each spring, low-pass filtered at omega_c (eqs 12-28)",
    "FA": "fully active: an actuator force in place of each spring and damper",
    "IC": "integral constraints: the integrals of the suspension deflections in the LQR index (eqs 32-36)",
    "Cr": "wheelbase preview: the rear road is the front one delayed by L / v, through the paper's Padé model (eqs 62-72)",
    "Crx": "wheelbase preview with the exact delay L / v: the rear input previewed over L / v + t_p (beyond the paper)",
    "LA": "look-ahead preview: the road is sensed t_p seconds ahead of the front wheel (eq 83)",
}
PLANT_PARTS = {"passive": "Passive", "slow_active": "SA", "fully_active": "FA"}
WHEELBASE_PARTS = {"none": None, "pade": "Cr", "exact": "Crx"}

# The systems the numerical preflight designs (halfcar.control.preflight), one a family: the look-ahead preview does
# not change the Riccati problem and the wheelbase preview only adds stable exogenous states, so the design without
# preview stands for its family.
PREFLIGHT_SYSTEMS = ("sa_ic", "fa_ic")


@dataclass(frozen=True)
class System:
    """One suspension system: one row of ``systems.yaml`` (``halfcar systems`` lists them).

    Parameters
    ----------
    id : str
        Its name in tables and files (``sa_ic_cr_la``).
    label : str
        How figures and reports call it (``SA+IC+Cr+LA``; :data:`LABEL_PARTS` says what each part means).
    plant : {"passive", "slow_active", "fully_active"}
        The plant (:mod:`halfcar.model.models`).
    wheelbase : {"none", "pade", "exact"}
        Wheelbase preview: none (designed for independent front and rear inputs), the rear input modelled as the
        Padé-delayed front one, or no delay model (the rear white noise previewed over tau + t_p).
    look_ahead : bool
        Whether the road ahead of the front wheel is previewed over t_p, s.
    pade_order : int, optional
        The Padé model's order (``pade`` only; ``None``: the reading in force).
    """

    id: str
    label: str
    plant: str
    wheelbase: str = "none"
    look_ahead: bool = False
    pade_order: int | None = None

    @property
    def controlled(self) -> bool:
        return self.plant != "passive"

    @property
    def family(self) -> str:
        """``sa``, ``fa`` or ``passive``: the Table 6 weights it uses."""
        return {"slow_active": "sa", "fully_active": "fa"}.get(self.plant, "passive")

    @property
    def delay_model(self) -> bool:
        """Whether the design model carries Padé delay states (eq 62-72)."""
        return self.wheelbase == "pade"

    def design_pade_order(self, reading: int) -> int | None:
        """Order of the Padé states in the design model, or ``None`` without them."""
        if not self.delay_model:
            return None
        return self.pade_order if self.pade_order is not None else reading

    def look_ahead_time(self, preview_time: float) -> float:
        """The look-ahead window (s) this system uses when the run previews ``preview_time`` s: that, or 0 s
        for a system without look-ahead preview."""
        return float(preview_time) if self.look_ahead else 0.0

    def preview_windows(self, preview_time: float, delay: float) -> dict[str, float]:
        """Preview window (s) of each previewed white noise of the design model, by disturbance name.

        ``preview_time`` is the look-ahead ``t_p`` (s), ``delay`` the wheelbase
        delay ``tau = L / v`` (s). Look-ahead previews the design's front noise
        over ``t_p``; a design for independent inputs previews the rear one over
        ``t_p`` too (its sensor sees both tracks); with the exact delay the rear
        noise is known from the front road over ``t_p + tau``. A Padé design's
        only disturbance is the front noise (eq 71). Windows of zero are left out.
        """
        windows: dict[str, float] = {}
        tp = self.look_ahead_time(preview_time)
        if tp > 0:
            windows["xi_f"] = tp
            if self.wheelbase == "none":
                windows["xi_r"] = tp
        if self.wheelbase == "exact":
            windows["xi_r"] = tp + float(delay)
        return windows

    def replace(self, **changes) -> "System":
        return replace(self, **changes)


def _row_error(source: str, index: int, row: Mapping, key: str, value: Any, allowed: str) -> InputError:
    name = row.get("id") if isinstance(row, Mapping) and isinstance(row.get("id"), str) else None
    where = f"row {index + 1}" + (f" ({name})" if name else "")
    return InputError(source, f"{where}.{key}", value, allowed)


def parse_table(rows: Any, source: str) -> dict[str, System]:
    """Systems from the rows of a table, checked; an :class:`InputError` names the file, the row and the key."""
    if not isinstance(rows, list) or not rows:
        raise InputError(source, "<file>", type(rows).__name__, "must be a non-empty list of system rows")
    out: dict[str, System] = {}
    for i, row in enumerate(rows):
        if not isinstance(row, Mapping):
            raise _row_error(source, i, {}, "<row>", row, "must be a mapping of column: value")
        for key in row:
            if key not in COLUMNS:
                raise _row_error(source, i, row, str(key), row[key], f"unknown column; columns are {list(COLUMNS)}")
        for key in REQUIRED:
            if key not in row:
                raise _row_error(source, i, row, key, "<missing>", "required column is missing")
        sid = row["id"]
        if not (isinstance(sid, str) and sid and set(sid) <= ID_CHARACTERS):
            raise _row_error(source, i, row, "id", sid, "must be lower-case letters, digits and _ (a file slug)")
        if sid in out:
            raise _row_error(source, i, row, "id", sid, "must be unique (another row has this id)")
        if row["plant"] not in PLANTS:
            raise _row_error(source, i, row, "plant", row["plant"], f"must be one of {list(PLANTS)}")
        if row["wheelbase"] not in WHEELBASE_KINDS:
            raise _row_error(source, i, row, "wheelbase", row["wheelbase"], f"must be one of {list(WHEELBASE_KINDS)}")
        if not isinstance(row["look_ahead"], bool):
            raise _row_error(source, i, row, "look_ahead", row["look_ahead"], "must be true or false")
        order = row.get("pade_order")
        if order is not None:
            if row["wheelbase"] != "pade":
                raise _row_error(source, i, row, "pade_order", order, "applies only to wheelbase: pade")
            try:
                check_pade_order(order)
            except InputError as exc:
                raise _row_error(source, i, row, "pade_order", order, exc.allowed) from None
        if row["plant"] == "passive" and (row["wheelbase"] != "none" or row["look_ahead"]):
            raise _row_error(source, i, row, "wheelbase" if row["wheelbase"] != "none" else "look_ahead",
                             row["wheelbase"] if row["wheelbase"] != "none" else row["look_ahead"],
                             "the passive car has no controller to preview with")
        out[sid] = System(sid, str(row["label"]), row["plant"], row["wheelbase"], row["look_ahead"], order)
    return out


def default_table_path() -> Path:
    """The package's systems table (``src/halfcar/model/systems.yaml``)."""
    return Path(str(resources.files("halfcar.model").joinpath(DEFAULT_TABLE)))


@lru_cache(maxsize=8)
def _load(path: str) -> dict[str, System]:
    return parse_table(read_yaml_document(path, "systems table"), path)


def load_systems(path: str | Path | None = None) -> dict[str, System]:
    """The systems table, checked.

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A table in the form of ``src/halfcar/model/systems.yaml`` (the default).

    Returns
    -------
    dict of str to System
        The systems by id, in the table's order.

    Raises
    ------
    InputError
        A bad row, naming the file, the row and the column.
    """
    return dict(_load(str(path or default_table_path())))


def get(system: System | str, table: Mapping[str, System] | None = None) -> System:
    """A :class:`System` by id (from ``table`` or the package's), or ``system`` itself."""
    if isinstance(system, System):
        return system
    table = table if table is not None else load_systems()
    try:
        return table[system]
    except KeyError:
        raise KeyError(f"unknown system {system!r}; known are {sorted(table)}") from None


def label_parts(system: System) -> list[str]:
    """The parts of ``system``'s label (keys of :data:`LABEL_PARTS`) that its columns call for, in label order:
    ``["SA", "IC", "Cr", "LA"]`` for a slow-active design with integral constraints, Padé wheelbase preview and
    look-ahead preview. Every controlled design of the table carries the integral constraints."""
    if not system.controlled:
        return [PLANT_PARTS[system.plant]]
    parts = [PLANT_PARTS[system.plant], "IC", WHEELBASE_PARTS[system.wheelbase], "LA" if system.look_ahead else None]
    return [p for p in parts if p is not None]


def by_name(name: str, table: Mapping[str, System]) -> System | None:
    """The system of ``table`` called ``name``: its id (``sa_ic``) or its label, in any case (``SA+IC``, ``sa+ic``),
    or ``None``."""
    if name in table:
        return table[name]
    wanted = str(name).strip().lower()
    return next((s for s in table.values() if wanted in (s.label.lower(), s.id)), None)


def find(table: Mapping[str, System], **columns: Any) -> System | None:
    """The first system of ``table`` (in its order) whose ``columns`` (plant, wheelbase, look_ahead) have the given
    values, or ``None``: the design of a family without preview is ``find(table, plant=p, wheelbase="none",
    look_ahead=False)``."""
    return next((s for s in table.values() if all(getattr(s, k) == v for k, v in columns.items())), None)
