"""ISO 2631-1:1997 Wk: the realised weighting against the standard's Table 3 and an independent realisation, and
the WK metric against an independent computation of the weighted seat acceleration."""

from __future__ import annotations

from dataclasses import asdict

import numpy as np
import pytest
import scipy.signal as ss
import yaml

from support import independent as ind
from conftest import ROOT
from halfcar.model.criteria import CRITERIA, METRICS
from halfcar.model.iso2631 import third_octave_centres_hz, weight, weighting_table, wk
from halfcar.analysis.psd import spectra
from halfcar.model.road import EXACT

STANDARD = yaml.safe_load((ROOT / "data/standards/iso2631_wk.yaml").read_text())
SPEED = 20.0


def polynomial_wk():
    """Wk as one rational function in s, its numerator and denominator multiplied out from the factors of Annex A
    (written here from the file's parameters, not through halfcar.model.iso2631), for scipy.signal.freqs."""
    c = STANDARD
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * c[f"f{k}_hz"] for k in (1, 2, 3, 4, 5, 6))
    r2 = np.sqrt(2.0)
    factors = [
        ([1.0, 0.0, 0.0], [1.0, r2 * w1, w1**2]),  # high pass: s^2 / (s^2 + sqrt2 w1 s + w1^2)
        ([w2**2], [1.0, r2 * w2, w2**2]),  # low pass: w2^2 / (s^2 + sqrt2 w2 s + w2^2)
        ([w4**2 / w3, w4**2], [1.0, w4 / c["Q4"], w4**2]),  # (1 + s/w3) w4^2 / (s^2 + w4 s / Q4 + w4^2)
        ([1.0, w5 / c["Q5"], w5**2], [1.0, w6 / c["Q6"], w6**2]),  # (s^2 + w5 s/Q5 + w5^2) / (s^2 + ...): the step,
    ]  # whose (w5/w6)^2 and the w6^2/w5^2 of multiplying out cancel
    num, den = np.array([1.0]), np.array([1.0])
    for n, d in factors:
        num, den = np.polymul(num, n), np.polymul(den, d)
    return num, den


def test_wk_matches_the_standards_table_3():
    """|Wk| at the nominal one-third-octave centres 0.5-80 Hz against Table 3's factors (typed x 1000): measured at
    most 0.28 % apart (80 Hz); the factors' rounding to 3-4 digits is up to 0.12 % of them. At the exact base-10
    centres 10^(x/10) instead the gap reaches 1.4 % (80 Hz): the standard tabulates at the nominal frequencies."""
    f = np.array(STANDARD["table3"]["frequency_hz"])
    table = np.array(STANDARD["table3"]["wk_x1000"]) / 1000.0
    assert f[0] == 0.5 and f[-1] == 80.0 and len(f) == 23  # every one-third-octave band from 0.5 to 80 Hz
    assert np.abs(weight(f) / table - 1).max() < 0.005
    assert np.allclose(third_octave_centres_hz(), f)


def test_wk_is_the_rational_function_of_annex_a():
    """The factor-by-factor evaluation against the multiplied-out polynomials through scipy.signal.freqs (1e-10)."""
    num, den = polynomial_wk()
    w = 2 * np.pi * np.geomspace(0.01, 1000.0, 400)
    _, h = ss.freqs(num, den, worN=w)
    assert np.allclose(wk(w), h, rtol=1e-10, atol=0)
    assert np.all(np.real(np.roots(den)) < 0)  # a stable filter
    plateau = weight(np.geomspace(5.0, 8.0, 20))
    assert plateau.min() > 1.0 and plateau.max() < 1.06  # the standard's gain near 1 in the 5-8 Hz band
    assert weight([1.0])[0] == pytest.approx(0.5, abs=0.02)  # the upward step: half below 2 Hz


def test_the_weighting_table_is_the_filter_at_the_nominal_centres():
    t = weighting_table()
    assert list(t.columns) == ["frequency_hz", "weight"]
    num, den = polynomial_wk()
    _, h = ss.freqs(num, den, worN=2 * np.pi * t.frequency_hz.to_numpy())
    assert np.allclose(t.weight, np.abs(h), rtol=1e-10)


def test_wk_metric_against_an_independent_weighted_seat_acceleration(vehicle, road, case):
    """WK of the passive car on the exact road: the hand-typed model's a_d PSD (tests/support/independent.py) times |Wk|^2 from
    the polynomials, Simpson in rad/s on the same grid, against halfcar's WK (measured 3e-15; tolerance 1e-9)."""
    p = asdict(vehicle)
    A, B, D, rows = ind.augmented(p, road.alpha, SPEED)
    ad = A[11].copy()  # the HPA filter's q2 row is a_d plus the filter's own terms (eq 58)
    ad[10] += 1200.0
    ad[11] += 50.0
    f_hz = case.omega / (2 * np.pi)
    S = ind.closed_loop_psd(A, B, D, np.zeros((2, A.shape[0])), {"a_d": ad}, road="exact", tau=vehicle.wheelbase / SPEED,
                            alpha=road.alpha, sigma2=road.sigma2, v=SPEED, f_hz=f_hz)["a_d"]
    num, den = polynomial_wk()
    _, h = ss.freqs(num, den, worN=case.omega)
    theirs = ind.rms(f_hz, S * np.abs(h) ** 2)
    ours = spectra(case.at(SPEED), EXACT)
    assert ours.outputs == METRICS and ours.outputs[: len(CRITERIA)] == CRITERIA
    assert ours.rms["WK"] == pytest.approx(theirs, rel=1e-9)
    raw = ind.rms(f_hz, S)  # the unweighted seat acceleration: Wk takes off a share, the HPA filter another
    assert 0.5 * raw < ours.rms["WK"] < raw


def test_adding_wk_changes_none_of_the_five(case):
    """The five criteria are the same numbers with or without WK among the outputs, to rounding: the output count
    changes the shapes BLAS multiplies, and with them its kernels' summation order on some processors (bit for bit
    on an Intel Xeon; 1e-16 in an RMS and 5.4e-14 in a PSD on an AMD EPYC, 2026-12-23)."""
    five = spectra(case.at(SPEED), EXACT, outputs=CRITERIA)
    six = spectra(case.at(SPEED), EXACT)
    for c in CRITERIA:
        assert five.rms[c] == pytest.approx(six.rms[c], rel=1e-13, abs=0.0)
    np.testing.assert_allclose(five.psd, six.psd[:, : len(CRITERIA)], rtol=1e-12, atol=0.0)
