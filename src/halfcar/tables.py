"""Tables 4 and 5 of the paper and the comparison against its values."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .case import Case
from .criteria import CRITERIA, unit
from .linear import StateSpace
from .modal import modes
from .moments import covariance_rms
from .params import Vehicle
from .psd import spectra

TABLE5_ROAD = "exact"
CROSS_CHECK_ROADS = ("exact", "pade", "independent")


def table4(model: StateSpace, vehicle: Vehicle) -> pd.DataFrame:
    """Passive modes (columns mode, wn_rad_s, zeta, real, imag), named by mode shape."""
    rows = [{"mode": md.name, "wn_rad_s": md.wn_rad_s, "zeta": md.zeta, "real": md.eigenvalue.real, "imag": md.eigenvalue.imag}
            for md in modes(model, vehicle)]
    return pd.DataFrame(rows)


def mode_shapes(model: StateSpace, vehicle: Vehicle) -> pd.DataFrame:
    """Kinetic-energy share of each degree of freedom in each mode (the evidence for the names)."""
    return pd.DataFrame([{"mode": md.name, "wn_rad_s": md.wn_rad_s, **{f"share_{k}": v for k, v in md.energy_share.items()}}
                         for md in modes(model, vehicle)])


def table5(case: Case, speed: float) -> pd.DataFrame:
    """Passive RMS over the band on the exact-delay road (columns criterion, unit, rms)."""
    rms = spectra(case, speed, TABLE5_ROAD).rms
    return pd.DataFrame([{"criterion": c, "unit": unit(c), "rms": rms[c]} for c in CRITERIA])


def passive_cross_check(case: Case, speed: float, wide_omega: np.ndarray) -> pd.DataFrame:
    """Band RMS, wide-band PSD integral and the exact covariance RMS of the passive car on each road."""
    rows = []
    wide = case.replace(omega=wide_omega)
    band = spectra(case, speed, CROSS_CHECK_ROADS)
    broad = spectra(wide, speed, CROSS_CHECK_ROADS, convergence_tol=None)
    for road in CROSS_CHECK_ROADS:
        exact = covariance_rms(case, speed, road)
        for c in CRITERIA:
            rows.append({"road": road, "criterion": c, "unit": unit(c), "band_rms": band[road].rms[c],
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
