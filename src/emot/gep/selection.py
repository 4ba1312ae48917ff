"""Selection: n-tournament and roulette wheel, over normalized fitness (higher is better),
and epsilon-lexicase over each fitness case's own score (lower is better).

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


@numba.njit(cache=True)
def lexicase_kernel(state, cases, eps, n):
    """Epsilon-lexicase (La Cava, Spector & Danai 2016; the semi-dynamic form of La Cava et
    al. 2019): for each draw, the fitness cases in a fresh random order; the pool, at first
    the whole population, keeps those within eps[case] of the pool's best on each case in
    turn, until one is left or the cases run out; then one of the pool, uniformly.
    `cases` [P, S] is lower-is-better with inf for failed individuals (within eps of an inf
    best keeps the whole pool: every one failed there)."""
    m, s = cases.shape
    out = np.empty(n, np.int64)
    order = np.empty(s, np.int64)
    pool = np.empty(m, np.int64)
    for k in range(n):
        for j in range(s):  # Fisher-Yates
            order[j] = j
        for j in range(s - 1, 0, -1):
            r = rand.integers(state, 0, j + 1)
            order[j], order[r] = order[r], order[j]
        size = m
        for i in range(m):
            pool[i] = i
        for j in range(s):
            if size == 1:
                break
            c = order[j]
            best = np.inf
            for i in range(size):
                best = min(best, cases[pool[i], c])
            bound = best + eps[c]
            kept = 0
            for i in range(size):
                if cases[pool[i], c] <= bound:
                    pool[kept] = pool[i]
                    kept += 1
            if kept == 0:  # NaN scores (checked_cases makes them inf): keep the pool
                break
            size = kept
        out[k] = pool[rand.integers(state, 0, size)]
    return out


def case_epsilon(cases: np.ndarray) -> np.ndarray:
    """Each case's epsilon: the median absolute deviation of the population's finite scores
    on it (La Cava et al. 2016), 0 where none is."""
    cases = np.asarray(cases, np.float64)
    eps = np.zeros(cases.shape[1])
    for c in range(cases.shape[1]):
        finite = cases[np.isfinite(cases[:, c]), c]
        if finite.size:
            eps[c] = float(np.median(np.abs(finite - np.median(finite))))
    return eps


def lexicase(rng: np.random.Generator, cases: np.ndarray, n: int) -> np.ndarray:
    """Indices of `n` individuals chosen by epsilon-lexicase over `cases` [P, S] (lower is
    better; non-finite counts as failed)."""
    cases = checked_cases(cases)
    return lexicase_kernel(rand.seed_from(rng), cases, case_epsilon(cases), n)


def checked_cases(cases: np.ndarray, size: int | None = None) -> np.ndarray:
    """`cases` as a C-contiguous float64 [P, S] with non-finite scores (NaN, -inf too) as
    inf: failed, as the aggregate fitness counts them."""
    arr = np.asarray(cases, np.float64)
    if arr.ndim != 2 or arr.shape[1] < 1 or (size is not None and arr.shape[0] != size):
        want = f"({size}, cases)" if size is not None else "(population, cases)"
        raise EmotError(f"per-case fitness has shape {arr.shape}, expected {want}")
    return np.ascontiguousarray(np.where(np.isfinite(arr), arr, np.inf))
