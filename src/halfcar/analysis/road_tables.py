"""The road of a run: its displacement PSD in both forms (paper filter, ISO 8608 line) and what it is.

Apart from :mod:`.tables`: the road job of a named run needs no model, no spectra and no modal analysis.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..model.case import Case, OperatingPoint
from ..model.params import Road, iso8608_class_of
from ..model.road import road_psds


def road_psd_table(point: OperatingPoint, omega: np.ndarray) -> pd.DataFrame:
    """The road's displacement PSD at ``point`` on ``omega`` (rad/s) in both forms (:func:`halfcar.model.road.road_psds`):
    columns f_hz, omega_rad_s, paper, iso8608 (one-sided, m^2 s/rad)."""
    psds = road_psds(point, omega)
    return pd.DataFrame({"f_hz": omega / (2.0 * np.pi), "omega_rad_s": omega, **psds})


def road_table(point: OperatingPoint) -> pd.DataFrame:
    """What the road of ``point``'s case is (columns quantity, value, unit): alpha, sigma2, the ISO 8608 Gd(n0) the
    filter approaches and its class, the filter's corner at the point's speed, and how the road was given."""
    road, corner = point.case.road, point.road_pole
    rows = [("alpha", road.alpha, "1/m"), ("sigma2", road.sigma2, "m^2"), ("Gd_n0", road.Gd_n0, "m^3"),
            ("iso8608_class", iso8608_class_of(road.Gd_n0), "-"), ("corner_rad_s", corner, "rad/s"),
            ("corner_hz", corner / (2.0 * np.pi), "Hz"), ("origin", road.origin or "-", "-")]
    return pd.DataFrame([{"quantity": q, "value": v, "unit": u} for q, v, u in rows])


def road_tables(case: Case, speed: float) -> dict[str, pd.DataFrame]:
    """The road of ``case`` at ``speed`` (m/s): its displacement PSD in both forms on the case's grid (``psd``) and
    what it is (``table``)."""
    point = case.at(speed)
    return {"psd": road_psd_table(point, case.omega), "table": road_table(point)}


def road_effect(case: Case, reference: Road, speed: float) -> pd.DataFrame:
    """The road's own effect on ``case``'s passive car at ``speed`` (m/s): its Table 5 (the RMS over the band on the
    exact-delay road) on the ``reference`` road and on the case's road, columns criterion, unit, reference_road,
    this_road (RMS in the unit), ratio (this / reference) and improvement_pct (100 (1 - ratio): positive when this
    road gives the lower RMS). The model is linear in the road, so a road that differs only in sigma2 scales every
    RMS by the same sqrt(sigma2 / sigma2_reference)."""
    from .tables import table5  # the spectra: only this table of the module needs them

    ours, theirs = (table5(c.at(speed)).set_index("criterion") for c in (case, case.replace(road=reference)))
    ratio = ours["rms"] / theirs["rms"]
    return pd.DataFrame({"criterion": ours.index, "unit": ours["unit"].to_numpy(), "reference_road": theirs["rms"].to_numpy(),
                         "this_road": ours["rms"].to_numpy(), "ratio": ratio.to_numpy(),
                         "improvement_pct": (100.0 * (1.0 - ratio)).to_numpy()})
