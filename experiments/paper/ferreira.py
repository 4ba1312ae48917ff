"""Ferreira 2001, Table 2: SR, SI and SI* (sequence induction with random constants), 100 runs
each with her settings (shared/reference/gep-reference.md), success rates beside hers.

Run: .venv/bin/python experiments/paper/ferreira.py [--runs 100] [--quick]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from emot.gep.algorithm import Engine, GepConfig
from emot.gep.genome import GenomeSpec
from emot.gep.regression import RegressionProblem, run_regression

DATA = Path(__file__).resolve().parents[2] / "tests" / "data"

EXPERIMENTS = {
    "SR": dict(paper=1.00, data="ferreira2001-sr.csv", generations=50,
               spec=dict(functions=("add", "sub", "mul", "div"), head=6, n_genes=3),
               gep=dict(population_size=30, mutation=0.051, one_point=0.2, two_point=0.5,
                        gene_recombination=0.1, is_transposition=0.1, ris_transposition=0.1,
                        transposition_lengths=(1, 2, 3), gene_transposition=0.1),
               fitness=dict(selection_range=100.0, precision=0.01, relative=False)),
    "SI": dict(paper=0.83, data="ferreira2001-si.csv", generations=100,
               spec=dict(functions=("add", "sub", "mul", "div"), head=6, n_genes=7),
               gep=dict(population_size=50, mutation=0.022, one_point=0.7, two_point=0.1,
                        gene_recombination=0.1, is_transposition=0.1, ris_transposition=0.1,
                        transposition_lengths=(1, 2, 3), gene_transposition=0.1),
               fitness=dict(selection_range=20.0, precision=0.0, relative=True)),
    # 8 genes of 23 = head 7 + tail 8 + Dc 8: her chromosome length 184 includes the Dc
    "SI*": dict(paper=0.31, data="ferreira2001-si.csv", generations=100,
                spec=dict(functions=("add", "sub", "mul"), head=7, n_genes=8, n_constants=10,
                          constant_range=(0, 3), integer_constants=True),
                gep=dict(population_size=50, mutation=0.011, one_point=0.5, two_point=0.2,
                         gene_recombination=0.1, is_transposition=0.1, ris_transposition=0.1,
                         transposition_lengths=(1,), gene_transposition=0.1,
                         dc_mutation=0.011, dc_transposition=0.1, constant_mutation=0.01,
                         constant_tuning=0.0),
                fitness=dict(selection_range=20.0, precision=0.0, relative=True)),
}


def run(name: str, runs: int, seed: int) -> dict:
    e = EXPERIMENTS[name]
    data = np.loadtxt(DATA / e["data"], delimiter=",", skiprows=1)
    spec = GenomeSpec(terminals=("a",), **e["spec"])
    engine = Engine(spec, GepConfig(selection="roulette", **e["gep"]))
    problem = RegressionProblem(data[:, :1], data[:, 1], **e["fitness"])
    start = time.perf_counter()
    results = [run_regression(np.random.default_rng(s), engine, problem, e["generations"])
               for s in np.random.SeedSequence(seed).spawn(runs)]
    wins = sum(r.success_generation is not None for r in results)
    return {"name": name, "runs": runs, "successes": wins, "rate": wins / runs,
            "paper": e["paper"], "seconds": time.perf_counter() - start}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--quick", action="store_true", help="10 runs each")
    parser.add_argument("--seed", type=int, default=2001)
    args = parser.parse_args()
    runs = 10 if args.quick else args.runs
    print("| setting | runs | success rate (emot) | paper | wall |")
    print("|---|---|---|---|---|")
    for name in EXPERIMENTS:
        r = run(name, runs, args.seed)
        print(f"| {name} | {r['runs']} | {r['rate']:.2f} ({r['successes']}) | "
              f"{r['paper']:.2f} | {r['seconds']:.1f} s |")


if __name__ == "__main__":
    main()
