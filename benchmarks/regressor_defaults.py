"""How GepRegressor's defaults were chosen: random polynomials of degree 1-4 (coefficients
in halves, -3 to 3) on 20 cases in [-2, 2]; a fit counts when R² >= 0.9999.

    .venv/bin/python benchmarks/regressor_defaults.py [--seeds 101-130] [--grid]

Settings are chosen on tuning seeds (101-130) and reported on 1-30.
"""

from __future__ import annotations

import argparse
import itertools
import time

import numpy as np

from emot.gep.estimator import GepRegressor


def problem(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    degree = int(rng.integers(1, 5))
    coef = rng.integers(-6, 7, degree + 1) / 2
    coef[-1] = rng.choice([-3, -2, -1, -0.5, 0.5, 1, 2, 3])  # the leading one is not 0
    X = rng.uniform(-2, 2, (20, 1))
    y = sum(c * X[:, 0] ** k for k, c in enumerate(coef))
    return X, y


def solved(seeds: list[int], **params) -> tuple[int, float]:
    wins, start = 0, time.process_time()
    for s in seeds:
        X, y = problem(s)
        model = GepRegressor(random_state=s, **params).fit(X, y)
        wins += model.score(X, y) >= 0.9999
    return wins, (time.process_time() - start) / len(seeds)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", default="1-30")
    p.add_argument("--grid", action="store_true")
    a = p.parse_args()
    lo, hi = (int(v) for v in a.seeds.split("-"))
    seeds = list(range(lo, hi + 1))
    grid = ([{}] if not a.grid else
            [dict(population_size=pop, generations=gen, constants=c, head=h)
             for pop, gen, c, h in itertools.product((100, 300), (1000,), (0, 10), (7, 10))])
    print("| settings | solved | CPU-s per fit |\n|---|---|---|")
    for params in grid:
        wins, cpu = solved(seeds, **params)
        print(f"| {params or 'defaults'} | {wins}/{len(seeds)} | {cpu:.2f} |", flush=True)


if __name__ == "__main__":
    main()
