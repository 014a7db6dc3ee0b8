"""The study's statistics, after rliable (Agarwal et al. 2021): interquartile mean, stratified
bootstrap confidence intervals, steps to a threshold and late drop."""

import math
import warnings

import numpy as np


def iqm(x):
    """Mean of the middle 50%: floor(n/4) values cut from each end of the sorted sample (scipy's
    trim_mean(x, 0.25), which rliable uses); the plain mean below 4 values."""
    x = np.sort(np.asarray(x, dtype=float))
    if x.size == 0:
        return math.nan
    k = int(0.25 * x.size)
    return float(np.mean(x[k:x.size - k]))


def stratified_bootstrap_ci(groups, statistic=iqm, reps=2000, confidence=0.95, seed=0):
    """Percentile CI of statistic(all values) when each group (a task's seeds) is resampled with
    replacement within itself; a single group is the ordinary bootstrap. Seeded: the same inputs
    give the same interval."""
    groups = [np.asarray(g, dtype=float) for g in groups if len(g) > 0]
    if not groups:
        return math.nan, math.nan
    rng = np.random.default_rng(seed)
    values = np.empty(reps)
    for r in range(reps):
        values[r] = statistic(np.concatenate([g[rng.integers(0, g.size, g.size)] for g in groups]))
    alpha = (1 - confidence) / 2
    return float(np.quantile(values, alpha)), float(np.quantile(values, 1 - alpha))


def normalize(returns, random, expert):
    return (np.asarray(returns, dtype=float) - random) / (expert - random)


def steps_to_threshold(steps, curve, threshold=0.9):
    """The first env-step count at which the curve reaches the threshold, or None."""
    for s, c in zip(steps, curve):
        if np.isfinite(c) and c >= threshold:
            return float(s)
    return None


def late_drop(curve, window=10):
    """Best minus final of the curve's moving average over `window` rows (the last `window` rows
    are the final value), so that one noisy row is neither the best nor the end. NaNs (before any
    episode ended) are left out."""
    c = np.asarray(curve, dtype=float)
    c = c[np.isfinite(c)]
    if c.size == 0:
        return math.nan
    w = min(window, c.size)
    smooth = np.convolve(c, np.ones(w) / w, mode="valid")
    return float(smooth.max() - smooth[-1])


def mean_ci_band(curves, reps=1000, confidence=0.95, seed=0):
    """Mean over rows (seeds) of equal-length curves and a percentile bootstrap band of it; NaN
    where no seed has a value yet (a run's first iterations before an episode ended)."""
    curves = np.asarray(curves, dtype=float)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns give NaN, as wanted
        m = np.nanmean(curves, axis=0)
        if curves.shape[0] < 2:
            return m, m, m
        rng = np.random.default_rng(seed)
        idx = rng.integers(0, curves.shape[0], (reps, curves.shape[0]))
        boot = np.nanmean(curves[idx], axis=1)
        alpha = (1 - confidence) / 2
        return m, np.nanquantile(boot, alpha, axis=0), np.nanquantile(boot, 1 - alpha, axis=0)
