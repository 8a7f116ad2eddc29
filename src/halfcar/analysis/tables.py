"""Tables 4 and 5 of the paper and the comparison against its values (the road's tables: :mod:`.road_tables`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..model.case import Case, OperatingPoint
from ..model.criteria import CRITERIA, unit
from ..model.linear import StateSpace
from ..model.modal import modes
from .moments import covariance_rms
from ..model.params import Vehicle
from .psd import psd_frame, spectra

# The kinds of road (halfcar.model.road.ROAD_KINDS) of each table; a Padé road is of the reading's order.
TABLE5_ROAD = "exact"
CROSS_CHECK_ROADS = ("exact", "pade", "independent")
PASSIVE_PSD_ROADS = ("exact", "pade", "independent")
# The covariance cross-check integrates the PSD over this band (Hz) on this many points: wide and fine enough
# for the integral to meet the full-band covariance.
WIDE_BAND_HZ = (1e-4, 1e4)
CROSS_CHECK_POINTS = 40000


def table4(model: StateSpace, vehicle: Vehicle) -> pd.DataFrame:
    """Passive modes (columns mode, wn_rad_s, zeta, real, imag), named by mode shape."""
    rows = [{"mode": md.name, "wn_rad_s": md.wn_rad_s, "zeta": md.zeta, "real": md.eigenvalue.real, "imag": md.eigenvalue.imag}
            for md in modes(model, vehicle)]
    return pd.DataFrame(rows)


def mode_shapes(model: StateSpace, vehicle: Vehicle) -> pd.DataFrame:
    """Kinetic-energy share of each degree of freedom in each mode (the evidence for the names)."""
    return pd.DataFrame([{"mode": md.name, "wn_rad_s": md.wn_rad_s, **{f"share_{k}": v for k, v in md.energy_share.items()}}
                         for md in modes(model, vehicle)])


def table5(point: OperatingPoint) -> pd.DataFrame:
    """Passive RMS over the band on the exact-delay road at ``point`` (columns criterion, unit, rms)."""
    rms = spectra(point, point.case.road_mode(TABLE5_ROAD)).rms
    return pd.DataFrame([{"criterion": c, "unit": unit(c), "rms": rms[c]} for c in CRITERIA])


def passive_cross_check(point: OperatingPoint, wide_omega: np.ndarray) -> pd.DataFrame:
    """Band RMS, wide-band PSD integral and the exact covariance RMS of the passive car at ``point`` on each road
    (the PSD integral on ``wide_omega``, rad/s)."""
    rows = []
    roads = {kind: point.case.road_mode(kind) for kind in CROSS_CHECK_ROADS}
    wide = point.case.replace(omega=wide_omega).at(point.speed)
    band = spectra(point, tuple(roads.values()))
    broad = spectra(wide, tuple(roads.values()), convergence_tol=None)
    for kind, road in roads.items():
        exact = covariance_rms(point, road)
        for c in CRITERIA:
            rows.append({"road": kind, "criterion": c, "unit": unit(c), "band_rms": band[road].rms[c],
                         "wide_band_rms": broad[road].rms[c], "covariance_rms": exact[c],
                         "wide_vs_covariance_rel": broad[road].rms[c] / exact[c] - 1.0})
    return pd.DataFrame(rows)


def compare_table4(table: pd.DataFrame, reference: dict) -> pd.DataFrame:
    """Our modes beside the paper's, matched by mode shape, with relative errors."""
    ours = table.set_index("mode")
    rows = []
    for ref in reference["modes"]:
        o = ours.loc[ref["mode"]]
        rows.append({
            "paper_label": ref["paper_label"], "mode_by_shape": ref["mode"],
            "wn_paper": ref["wn_rad_s"], "wn_ours": o["wn_rad_s"], "wn_err_pct": 100 * (o["wn_rad_s"] / ref["wn_rad_s"] - 1),
            "zeta_paper": ref["zeta"], "zeta_ours": o["zeta"], "zeta_err_pct": 100 * (o["zeta"] / ref["zeta"] - 1),
        })
    return pd.DataFrame(rows)


def compare_table5(table: pd.DataFrame, reference: dict) -> pd.DataFrame:
    ours = table.set_index("criterion")["rms"]
    rows = []
    for crit, ref in reference["rms"].items():
        rows.append({"criterion": crit, "unit": ref["unit"], "paper": ref["value"], "ours": ours[crit],
                     "err_pct": 100 * (ours[crit] / ref["value"] - 1)})
    return pd.DataFrame(rows)


def passive_tables(case: Case, speed: float, reference: dict) -> dict[str, pd.DataFrame]:
    """The passive car at ``speed`` (m/s): Table 4 (``table4``) with its mode shapes (``shapes``), Table 5
    (``table5``), both beside the paper's ``reference`` values (``table4_compare``, ``table5_compare``), the PSDs
    on the exact-delay, Padé and independent roads (``psd``) and the covariance cross-check (``cross_check``)."""
    from ..model.case import frequency_grid
    from ..model.models import passive

    point = case.at(speed)
    model = passive(case.vehicle, case.readings.driver_side)
    t4, t5 = table4(model, case.vehicle), table5(point)
    roads = spectra(point, tuple(case.road_mode(kind) for kind in PASSIVE_PSD_ROADS))
    return {"table4": t4, "shapes": mode_shapes(model, case.vehicle), "table4_compare": compare_table4(t4, reference["table4"]),
            "table5": t5, "table5_compare": compare_table5(t5, reference["table5"]),
            "psd": pd.concat([psd_frame(s, mode=road.kind) for road, s in roads.items()], ignore_index=True),
            "cross_check": passive_cross_check(point, frequency_grid(WIDE_BAND_HZ, CROSS_CHECK_POINTS))}

