"""Today's comfort standard: the frequency weighting Wk of ISO 2631-1:1997 (vertical, seated).

Beyond the paper. The paper perceives the driver's acceleration through the filter of Muller et al. (1979,
eq 58, the HPA); ISO 2631-1:1997 weights vertical seat acceleration with Wk, defined in its Annex A as a
product of rational factors in ``p = j omega`` (the parameters of its table of the principal weightings, typed
into ``data/standards/iso2631_wk.yaml`` with their source):

    Wk(p) = Hh(p) Hl(p) Ht(p) Hs(p)
    Hh = 1 / (1 + sqrt(2) w1 / p + (w1 / p)^2)                    band limiting, high pass at f1 (Butterworth)
    Hl = 1 / (1 + sqrt(2) p / w2 + (p / w2)^2)                    band limiting, low pass at f2 (Butterworth)
    Ht = (1 + p / w3) / (1 + p / (Q4 w4) + (p / w4)^2)            acceleration-velocity transition
    Hs = (1 + p / (Q5 w5) + (p / w5)^2) / (1 + p / (Q6 w6) + (p / w6)^2) (w5 / w6)^2   upward step

with ``w_i = 2 pi f_i`` (the Butterworth factors use the file's Q1, Q2 = 1/sqrt(2)). The weighted seat
acceleration is a *reported metric*, ``WK`` of :mod:`halfcar.model.criteria`: the frequency engine multiplies the
response of ``a_d`` by ``Wk(j omega)`` (no states are added), so its RMS is
``sqrt(integral |Wk|^2 S_ad d omega)`` over the analysis band, in m/s^2.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from .params import read_yaml

WK_TABLE = Path(__file__).resolve().parents[3] / "data" / "standards" / "iso2631_wk.yaml"


@lru_cache(maxsize=4)
def parameters(path: str | Path = WK_TABLE) -> dict:
    """The Wk parameters of ``data/standards/iso2631_wk.yaml`` (frequencies in Hz), checked against its schema."""
    return read_yaml(path, "iso2631_wk")


def _factors(p: np.ndarray, c: dict) -> list[np.ndarray]:
    w = {k: 2.0 * np.pi * c[f"f{k}_hz"] for k in (1, 2, 3, 4, 5, 6)}
    high = 1.0 / (1.0 + w[1] / (c["Q1"] * p) + (w[1] / p) ** 2)
    low = 1.0 / (1.0 + p / (c["Q2"] * w[2]) + (p / w[2]) ** 2)
    transition = (1.0 + p / w[3]) / (1.0 + p / (c["Q4"] * w[4]) + (p / w[4]) ** 2)
    step = (1.0 + p / (c["Q5"] * w[5]) + (p / w[5]) ** 2) / (1.0 + p / (c["Q6"] * w[6]) + (p / w[6]) ** 2) * (w[5] / w[6]) ** 2
    return [high, low, transition, step]


def wk(omega, path: str | Path = WK_TABLE) -> np.ndarray:
    """The complex weighting ``Wk(j omega)`` at angular frequencies ``omega`` (rad/s, > 0)."""
    omega = np.asarray(omega, dtype=float)
    if np.any(omega <= 0):
        raise ValueError("the Wk weighting is evaluated at positive frequencies only (its high pass has a zero at 0)")
    out = np.ones(omega.shape, dtype=complex)
    for factor in _factors(1j * omega, parameters(path)):
        out *= factor
    return out


def weight(frequency_hz, path: str | Path = WK_TABLE) -> np.ndarray:
    """``|Wk(j 2 pi f)|`` at frequencies ``f`` (Hz): the weighting factor of the standard's Table 3."""
    return np.abs(wk(2.0 * np.pi * np.asarray(frequency_hz, dtype=float), path))


def third_octave_centres_hz(path: str | Path = WK_TABLE) -> np.ndarray:
    """The nominal one-third-octave centre frequencies (Hz) of Table 3 that the file lists (0.5-80 Hz)."""
    return np.asarray(parameters(path)["table3"]["frequency_hz"], dtype=float)


def weighting_table(path: str | Path = WK_TABLE):
    """``frequency_hz, weight``: ``|Wk|`` at the nominal one-third-octave centres (``report/tables/iso2631_wk.csv``)."""
    import pandas as pd

    f = third_octave_centres_hz(path)
    return pd.DataFrame({"frequency_hz": f, "weight": weight(f, path)})


# Frequency weightings of reported metrics, by the name :class:`halfcar.model.criteria.Criterion` gives.
WEIGHTINGS = {"iso2631_wk": wk}
