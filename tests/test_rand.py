"""The kernels' SplitMix64 stream against a plain-Python SplitMix64, and its distributions."""

import numpy as np
import pytest

from emot.gep import rand

MASK = 2**64 - 1


def splitmix64(seed, n):
    out, s = [], seed
    for _ in range(n):
        s = (s + 0x9E3779B97F4A7C15) & MASK
        z = s
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        out.append(z ^ (z >> 31))
    return out


def test_stream_matches_the_published_algorithm():
    state = np.array([1234567], dtype=np.uint64)
    got = [int(rand.next_u64(state)) for _ in range(5)]
    assert got == splitmix64(1234567, 5)


def test_seeding_is_deterministic_and_consumes_the_generator():
    a, b = np.random.default_rng(3), np.random.default_rng(3)
    assert rand.seed_from(a)[0] == rand.seed_from(b)[0]
    assert rand.seed_from(a)[0] != rand.seed_from(np.random.default_rng(4))[0]


def test_distributions():
    state = np.array([42], dtype=np.uint64)
    u = np.array([rand.random(state) for _ in range(20000)])
    assert u.min() >= 0 and u.max() < 1 and u.mean() == pytest.approx(0.5, abs=0.01)
    k = np.array([rand.integers(state, 3, 7) for _ in range(20000)])
    assert set(k) == {3, 4, 5, 6}
    g = np.array([rand.geometric(state, 0.2) for _ in range(20000)])
    assert g.min() >= 1 and g.mean() == pytest.approx(5.0, rel=0.05)
    z = np.array([rand.normal(state, 1.0, 2.0) for _ in range(20000)])
    assert z.mean() == pytest.approx(1.0, abs=0.05) and z.std() == pytest.approx(2.0, rel=0.03)
