"""Selection: n-tournament and roulette wheel, over normalized fitness (higher is better).

Elitism is the caller's: `algorithm.tell` clones the best into the next generation unchanged
and fills the rest with these. The kernels draw from a `rand` state; the public functions seed
one from the caller's Generator.
"""

from __future__ import annotations

import numba
import numpy as np

from emot.errors import EmotError
from emot.gep import rand


@numba.njit(cache=True)
def tournament_kernel(state, weights, n, size):
    """Contestants drawn uniformly with replacement (as DEAP's selTournament); the highest
    weight wins; a tie goes to the one drawn first."""
    m = weights.shape[0]
    out = np.empty(n, np.int64)
    for k in range(n):
        best = rand.integers(state, 0, m)
        for _ in range(size - 1):
            c = rand.integers(state, 0, m)
            if weights[c] > weights[best]:
                best = c
        out[k] = best
    return out


@numba.njit(cache=True)
def roulette_kernel(state, weights, n):
    """Each draw picks individual i with probability weights[i] / sum(weights)."""
    m = weights.shape[0]
    edges = np.cumsum(weights)
    total = edges[-1]
    out = np.empty(n, np.int64)
    for k in range(n):
        if not total > 0:
            out[k] = rand.integers(state, 0, m)
            continue
        spin = rand.random(state) * total
        lo, hi = 0, m - 1  # first edge > spin
        while lo < hi:
            mid = (lo + hi) // 2
            if edges[mid] > spin:
                hi = mid
            else:
                lo = mid + 1
        out[k] = lo
    return out


def tournament(rng: np.random.Generator, weights: np.ndarray, n: int, size: int) -> np.ndarray:
    """Indices of `n` winners of tournaments of `size` contestants each."""
    m = weights.shape[0]
    if not 1 <= size <= m:
        raise EmotError(f"tournament size {size} must be within 1..{m} (the population)")
    return tournament_kernel(rand.seed_from(rng), np.asarray(weights, np.float64), n, size)


def roulette(rng: np.random.Generator, weights: np.ndarray, n: int) -> np.ndarray:
    """Indices of `n` individuals drawn with probability proportional to `weights`."""
    return roulette_kernel(rand.seed_from(rng), np.asarray(weights, np.float64), n)
