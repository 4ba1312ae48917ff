"""A whole regression run as one compiled call against one Python step per generation (the
old loop, kept as `run_regression_stepwise`, the oracle): Ferreira's SR settings, 100 runs
of 50 generations each, alternated three times in one process.

    .venv/bin/python benchmarks/regress_run.py
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from emot.gep.algorithm import Engine, GepConfig
from emot.gep.genome import GenomeSpec
from emot.gep.regression import RegressionProblem, run_regression, run_regression_stepwise

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "ferreira2001-sr.csv"


def main() -> None:
    data = np.loadtxt(DATA, delimiter=",", skiprows=1)
    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a",), head=6, n_genes=3)
    engine = Engine(spec, GepConfig(population_size=30, selection="roulette", mutation=0.051,
                                    transposition_lengths=(1, 2, 3), gene_transposition=0.1))
    problem = RegressionProblem(data[:, :1], data[:, 1])
    for f in (run_regression, run_regression_stepwise):
        f(np.random.default_rng(0), engine, problem, 3)  # load the kernels
    rates = {run_regression: [], run_regression_stepwise: []}
    for _ in range(3):
        for f in (run_regression_stepwise, run_regression):
            start, evals = time.perf_counter(), 0
            for s in range(100):
                evals += f(np.random.default_rng(s), engine, problem, 50,
                           stop_on_success=False).evaluations
            rates[f].append(evals / (time.perf_counter() - start))
    for f, r in rates.items():
        print(f"{f.__name__}: {statistics.median(r):,.0f} evaluations/s (median of 3)")
    ratios = [a / b for a, b in zip(rates[run_regression], rates[run_regression_stepwise],
                                    strict=True)]
    print(f"compiled / stepwise: {statistics.median(ratios):.2f}x")


if __name__ == "__main__":
    main()
