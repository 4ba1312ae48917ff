"""Selection: n-tournament and roulette wheel, over normalized fitness (higher is better).

Elitism is the caller's: `algorithm.tell` clones the best into the next generation unchanged
and fills the rest with these functions.
"""

from __future__ import annotations

import numpy as np


def tournament(rng: np.random.Generator, weights: np.ndarray, n: int, size: int) -> np.ndarray:
    """Indices of `n` winners of tournaments of `size` contestants each.

    Contestants are drawn uniformly with replacement (as DEAP's selTournament); the one with
    the highest weight wins; a tie goes to the one drawn first.
    """
    m = weights.shape[0]
    if not 1 <= size <= m:
        raise ValueError(f"tournament size {size} must be within 1..{m} (the population)")
    contestants = rng.integers(0, m, (n, size))
    best = np.argmax(weights[contestants], axis=1)
    return contestants[np.arange(n), best]


def roulette(rng: np.random.Generator, weights: np.ndarray, n: int) -> np.ndarray:
    """Indices of `n` individuals drawn with probability proportional to `weights`."""
    w = np.asarray(weights, dtype=np.float64)
    total = w.sum()
    if not total > 0:
        return rng.integers(0, w.shape[0], n)
    edges = np.cumsum(w / total)
    edges[-1] = 1.0
    return np.searchsorted(edges, rng.random(n), side="right")
