"""A small explicit random stream for the operator kernels: SplitMix64 on a uint64[1] state.

numba can take an `np.random.Generator` directly, but each call then costs ~20 us of argument
unboxing (measured), more than a whole generation of Ferreira's SR benchmark. So each kernel
call takes a state seeded by one draw from the caller's Generator (`seed_from`), and draws
from it here. Determinism is unchanged: the same Generator gives the same stream.
"""

from __future__ import annotations

import math

import numba
import numpy as np

_GAMMA = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_S30, _S27, _S31, _S11 = np.uint64(30), np.uint64(27), np.uint64(31), np.uint64(11)
_TO_UNIT = 1.0 / 9007199254740992.0  # 2**-53


def seed_from(rng: np.random.Generator) -> np.ndarray:
    """A fresh kernel state drawn from the caller's Generator (one draw)."""
    return np.array([rng.bit_generator.random_raw()], dtype=np.uint64)


@numba.njit(cache=True)
def next_u64(state):
    state[0] += _GAMMA
    z = state[0]
    z = (z ^ (z >> _S30)) * _M1
    z = (z ^ (z >> _S27)) * _M2
    return z ^ (z >> _S31)


@numba.njit(cache=True)
def random(state):
    """Uniform in [0, 1) with 53 random bits."""
    return float(next_u64(state) >> _S11) * _TO_UNIT


@numba.njit(cache=True)
def integers(state, lo, hi):
    """Uniform integer in lo..hi-1 (hi > lo)."""
    return lo + np.int64(random(state) * (hi - lo))


@numba.njit(cache=True)
def uniform(state, lo, hi):
    return lo + (hi - lo) * random(state)


@numba.njit(cache=True)
def geometric(state, p):
    """Trials up to and including the first success, each succeeding with p (>= 1)."""
    if p >= 1.0:
        return 1
    return 1 + np.int64(math.log1p(-random(state)) / math.log1p(-p))  # >= 0: truncation is floor


@numba.njit(cache=True)
def normal(state, mean, sd):
    """Box-Muller."""
    u1, u2 = random(state), random(state)
    return mean + sd * math.sqrt(-2.0 * math.log1p(-u1)) * math.cos(2.0 * math.pi * u2)
