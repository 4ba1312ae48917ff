"""The experiments' success-count statistics against textbook values and exact counts."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import pytest

_PATH = Path(__file__).resolve().parents[1] / "experiments" / "paper" / "significance.py"
_SPEC = importlib.util.spec_from_file_location("paper_significance", _PATH)
significance = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(significance)


def test_wilson_interval_textbook_values() -> None:
    # 7 of 10 by hand: centre (0.7 + z²/20) / (1 + z²/10) = 0.6445, half-width 0.2477
    assert significance.wilson(7, 10) == pytest.approx((0.39678, 0.89221), abs=1e-5)
    assert significance.wilson(10, 10) == (pytest.approx(0.72247, abs=1e-5), 1.0)
    assert significance.wilson(0, 10) == (0.0, pytest.approx(0.27753, abs=1e-5))
    with pytest.raises(ValueError):
        significance.wilson(0, 0)


def test_fisher_exact_by_hand() -> None:
    # 7/10 against 10/10: the tables with 7 or 10 successes in the first row are the least
    # likely, each C(10,7)/C(20,3) = 120/1140
    assert significance.fisher_exact(7, 10, 10, 10) == pytest.approx(240 / 1140)
    assert significance.fisher_exact(5, 10, 5, 10) == pytest.approx(1.0)
    assert significance.fisher_exact(0, 10, 10, 10) == pytest.approx(2 / math.comb(20, 10))


def test_equal_rates_permutation_test() -> None:
    assert significance.equal_rates_p([5, 5], [10, 10]) == 1.0
    # exact p for 0/10 against 10/10 is 2 / C(20, 10) = 1.1e-5: Monte Carlo sees ~0
    assert significance.equal_rates_p([0, 10], [10, 10], permutations=20_000) < 1e-3
    # two settings: the permutation test is Fisher's exact test (chi-square is monotone in
    # |k1 - expected|, and the hypergeometric is symmetric here)
    p = significance.equal_rates_p([7, 10], [10, 10], permutations=200_000, seed=1)
    assert p == pytest.approx(significance.fisher_exact(7, 10, 10, 10), abs=0.005)
    # unequal numbers of runs are kept per setting; same seed, same p
    a = significance.equal_rates_p([1, 2, 7], [3, 3, 10], permutations=20_000, seed=3)
    assert a == significance.equal_rates_p([1, 2, 7], [3, 3, 10], permutations=20_000, seed=3)
    assert 0 < a <= 1
    with pytest.raises(ValueError):
        significance.equal_rates_p([3], [10])
