"""Fitness transforms (EMOT eqs. 3-4) and Ferreira's fitness for fitness cases.

Standardized fitness: lower is better, 0 is ideal. Adjusted: 1 / (1 + standardized), in (0, 1].
Normalized: adjusted (or any non-negative "higher is better" fitness) divided by its sum over
the population, so that it sums to 1; it is what selection reads.
"""

from __future__ import annotations

import numba
import numpy as np


def adjusted(standardized: np.ndarray) -> np.ndarray:
    """EMOT eq. (3): 1 / (1 + f_std); non-finite or negative input counts as worst (0)."""
    std = np.asarray(standardized, dtype=np.float64)
    out = np.zeros_like(std)
    ok = np.isfinite(std) & (std >= 0)
    out[ok] = 1.0 / (1.0 + std[ok])
    return out


def normalized(fitness: np.ndarray) -> np.ndarray:
    """EMOT eq. (4): f / sum(f) over the population; uniform when all are zero."""
    f = np.asarray(fitness, dtype=np.float64)
    total = f.sum()
    if not total > 0:
        return np.full(f.shape, 1.0 / f.size)
    return f / total


def ferreira_fitness(predictions: np.ndarray, target: np.ndarray, selection_range: float,
                     precision: float, relative: bool = False) -> np.ndarray:
    """Ferreira 2001 eq. (3.1a/b): f = sum_j (M - E_j) over cases, per individual.

    E_j is |C_j - T_j| (or, relative, 100 |C_j - T_j| / |T_j|, in percent); an error at or
    below `precision` counts as 0; a case whose error exceeds M (or is not finite) adds 0.
    `predictions` is `[P, N]`, `target` is `[N]`; the result is `[P]`, at most N * M.
    """
    pred = np.ascontiguousarray(predictions, dtype=np.float64)
    out = np.empty(pred.shape[0])
    _ferreira(pred, np.ascontiguousarray(target, dtype=np.float64), float(selection_range),
              float(precision), bool(relative), out)
    return out


@numba.njit(cache=True)
def _ferreira(pred, target, selection_range, precision, relative, out):
    for p in range(pred.shape[0]):
        out[p] = ferreira_one(pred[p], target, selection_range, precision, relative)


@numba.njit(cache=True)
def ferreira_one(pred, target, selection_range, precision, relative):
    """eq. (3.1a/b) for one individual's predictions `[N]`."""
    total = 0.0
    for j in range(pred.shape[0]):
        error = abs(pred[j] - target[j])
        if relative:
            error = 100.0 * error / abs(target[j]) if target[j] != 0 else np.inf
        if error <= precision:
            error = 0.0
        if error <= selection_range:  # False for NaN
            total += selection_range - error
    return total
