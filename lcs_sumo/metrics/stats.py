"""Seed statistics and bootstrap confidence intervals over routes (deterministic)."""

from __future__ import annotations

import numpy as np

from lcs_sumo.core.errors import MetricInputError

N_RESAMPLES = 2000
CI_LEVEL = 0.95
BOOTSTRAP_SEED = 0


def mean_std(values) -> tuple[float, float]:
    """Mean and sample std (ddof=1) over seeds, nan-skipping; std 0 for a single value."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return float("nan"), float("nan")
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else 0.0


def bootstrap_ci(values, n_resamples: int = N_RESAMPLES, level: float = CI_LEVEL,
                 seed: int = BOOTSTRAP_SEED) -> tuple[float, float]:
    """Percentile CI of the mean, resampling the given per-route values with replacement.

    A fixed ``numpy.random.Generator`` seed makes the interval reproducible. Nan values are an
    error: the caller decides what a missing route counts (0 for DS and SR).
    """
    v = np.asarray(values, dtype=float).ravel()
    if v.size == 0:
        return float("nan"), float("nan")
    if not np.isfinite(v).all():
        raise MetricInputError(f"expected finite per-route values, got {int((~np.isfinite(v)).sum())} non-finite")
    if not 0 < level < 1:
        raise MetricInputError(f"expected a CI level in (0, 1), got {level}")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, v.size, size=(n_resamples, v.size))
    means = v[idx].mean(axis=1)
    alpha = (1.0 - level) / 2.0
    lo, hi = np.quantile(means, [alpha, 1.0 - alpha])
    return float(lo), float(hi)


def bootstrap_ratio_ci(num, den, n_resamples: int = N_RESAMPLES, level: float = CI_LEVEL,
                       seed: int = BOOTSTRAP_SEED) -> tuple[float, float]:
    """Percentile CI of sum(num) / sum(den), resampling the aligned per-route pairs (a pooled
    rate, e.g. adherence = executed events / events); nan when there is no denominator."""
    num = np.asarray(num, dtype=float).ravel()
    den = np.asarray(den, dtype=float).ravel()
    if num.shape != den.shape:
        raise MetricInputError(f"expected aligned arrays, got {num.size} and {den.size}")
    if den.sum() == 0:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, den.size, size=(n_resamples, den.size))
    with np.errstate(invalid="ignore", divide="ignore"):
        ratios = num[idx].sum(axis=1) / den[idx].sum(axis=1)
    alpha = (1.0 - level) / 2.0
    lo, hi = np.nanquantile(ratios, [alpha, 1.0 - alpha])
    return float(lo), float(hi)


def paired_difference(a, b, n_resamples: int = N_RESAMPLES, level: float = CI_LEVEL,
                      seed: int = BOOTSTRAP_SEED) -> dict[str, float]:
    """Mean of a - b over the same routes (aligned arrays) and its bootstrap CI."""
    a = np.asarray(a, dtype=float).ravel()
    b = np.asarray(b, dtype=float).ravel()
    if a.shape != b.shape:
        raise MetricInputError(f"expected paired arrays of equal length, got {a.size} and {b.size}")
    d = a - b
    lo, hi = bootstrap_ci(d, n_resamples, level, seed)
    return {"diff": float(d.mean()) if d.size else float("nan"), "ci_lo": lo, "ci_hi": hi,
            "n_routes": int(d.size)}
