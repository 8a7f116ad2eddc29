"""Confidence intervals of the Monte Carlo: a mean from independent samples, and a binomial proportion.

Quantiles come from :mod:`scipy.special` (``stdtrit``, ``ndtri``): importing
``scipy.stats`` would cost the job more than the whole simulation.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import ndtri, stdtrit


def t_interval(samples, confidence: float) -> tuple[float, float, float]:
    """Mean of independent ``samples`` and its two-sided Student-t interval at ``confidence`` (in (0, 1))."""
    x = np.asarray(samples, dtype=float).ravel()
    if x.size < 2:
        raise ValueError(f"a t-interval needs at least two samples, got {x.size}")
    mean = float(x.mean())
    half = float(stdtrit(x.size - 1, 0.5 + confidence / 2.0) * x.std(ddof=1) / math.sqrt(x.size))
    return mean, mean - half, mean + half


def wilson_interval(successes: int, trials: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion ``successes / trials`` at ``confidence``.

    Unlike the normal (Wald) interval it stays inside [0, 1] and keeps its
    coverage near a proportion of 0 or 1, where a coverage count sits.
    """
    if trials <= 0 or not 0 <= successes <= trials:
        raise ValueError(f"need 0 <= successes <= trials and trials > 0, got {successes} of {trials}")
    z = float(ndtri(0.5 + confidence / 2.0))
    p = successes / trials
    denominator = 1.0 + z * z / trials
    centre = (p + z * z / (2.0 * trials)) / denominator
    half = z * math.sqrt(p * (1.0 - p) / trials + z * z / (4.0 * trials * trials)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)
