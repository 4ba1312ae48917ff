"""Small-sample statistics for success counts (10 runs per setting cannot tell 7/10 from
10/10 by eye): Wilson intervals, Fisher's exact test, and a permutation test of equal rates
along a sweep. Plain Python and numpy, so the experiments need no scipy."""

from __future__ import annotations

import math

import numpy as np

Z95 = 1.959963984540054  # the 97.5 % quantile of the standard normal


def wilson(successes: int, runs: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval of a success rate (95 % by default); exact at 0 and n."""
    if runs <= 0:
        raise ValueError("wilson: runs must be positive")
    p = successes / runs
    denom = 1 + z * z / runs
    centre = (p + z * z / (2 * runs)) / denom
    half = z * math.sqrt(p * (1 - p) / runs + z * z / (4 * runs * runs)) / denom
    lo = 0.0 if successes == 0 else centre - half  # exact ends: no rounding past 0 or 1
    hi = 1.0 if successes == runs else centre + half
    return lo, hi


def fisher_exact(k1: int, n1: int, k2: int, n2: int) -> float:
    """Two-sided p of Fisher's exact test that k1/n1 and k2/n2 come from one success rate:
    the probability, given the margins, of a table no more likely than the one observed."""
    total = k1 + k2
    lo, hi = max(0, total - n2), min(n1, total)
    norm = math.comb(n1 + n2, total)
    prob = {k: math.comb(n1, k) * math.comb(n2, total - k) / norm for k in range(lo, hi + 1)}
    observed = prob[k1]
    return min(1.0, sum(q for q in prob.values() if q <= observed * (1 + 1e-9)))


def _chi2(successes: np.ndarray, runs: np.ndarray) -> np.ndarray:
    """Pearson's chi-square of success counts (last axis: the settings) against one pooled
    rate; 0 where every run succeeded or every run failed."""
    pooled = successes.sum(axis=-1, keepdims=True) / runs.sum()
    var = runs * pooled * (1 - pooled)
    dev = (successes - runs * pooled) ** 2
    return np.where(var > 0, dev / np.where(var > 0, var, 1), 0.0).sum(axis=-1)


def equal_rates_p(successes: list[int], runs: list[int], permutations: int = 100_000,
                  seed: int = 0) -> float:
    """p of a permutation test that every setting of a sweep has the same success rate:
    the runs' outcomes are shuffled among the settings (keeping each setting's number of
    runs), and p is the share of shuffles whose chi-square is at least the observed one."""
    k, n = np.asarray(successes), np.asarray(runs)
    if k.size < 2 or (n <= 0).any():
        raise ValueError("equal_rates_p: needs at least two settings, each with runs")
    outcomes = np.repeat([1, 0], [k.sum(), n.sum() - k.sum()])
    starts = np.concatenate([[0], np.cumsum(n)[:-1]])  # the settings' runs are contiguous
    rng = np.random.default_rng(seed)
    observed = _chi2(k.astype(float), n)
    hits = 0
    for start in range(0, permutations, 10_000):  # in blocks: bounded memory
        m = min(10_000, permutations - start)
        shuffled = rng.permuted(np.broadcast_to(outcomes, (m, outcomes.size)), axis=1)
        counts = np.add.reduceat(shuffled, starts, axis=1).astype(float)
        hits += int((_chi2(counts, n) >= observed - 1e-9).sum())
    return hits / permutations
