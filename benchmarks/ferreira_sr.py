"""Ferreira 2001, Table 2, first column (SR), with emot and, side by side, geppy.

Target a^4 + a^3 + a^2 + a on her 10 fitness cases; F = {+, -, *, /}, T = {a}; population 30,
50 generations, head 6, 3 genes linked by +, mutation 0.051, one-point 0.2, two-point 0.5,
gene recombination 0.1, IS 0.1 and RIS 0.1 (lengths 1,2,3), gene transposition 0.1, selection
range 100, precision 0.01, roulette with elitism.

1. emot, 100 runs stopping at the first perfect solution: success rate (paper: 1.00).
2. Throughput: emot and geppy each run the same settings for the full 50 generations; the
   figure is individual evaluations (one individual on all 10 cases) per second of the whole
   run, operators and selection included. geppy is installed into a throwaway virtual
   environment (benchmarks/.bench-venv-geppy) on first use. geppy's IS and RIS draw their own
   lengths (it has no length parameter); everything else matches.

Run: .venv/bin/python benchmarks/ferreira_sr.py [--runs 100] [--throughput-runs 20]
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from emot.gep.algorithm import Engine, GepConfig
from emot.gep.genome import GenomeSpec
from emot.gep.regression import RegressionProblem, run_regression

HERE = Path(__file__).resolve().parent
DATA = HERE.parent / "tests" / "data" / "ferreira2001-sr.csv"
VENV = HERE / ".bench-venv-geppy"

GEPPY_SCRIPT = r'''
import json, operator, random, sys, time
import numpy as np
import geppy as gep
from deap import base, creator, tools

runs, seed = int(sys.argv[1]), int(sys.argv[2])
data = np.loadtxt(sys.argv[3], delimiter=",", skiprows=1)
A, Y = data[:, 0], data[:, 1]

def protected_div(x, y):
    return x / y if abs(y) > 1e-9 else 1.0

pset = gep.PrimitiveSet("Main", input_names=["a"])
for f in (operator.add, operator.sub, operator.mul, protected_div):
    pset.add_function(f, 2)
creator.create("FitnessMax", base.Fitness, weights=(1,))
creator.create("Individual", gep.Chromosome, fitness=creator.FitnessMax)
tb = gep.Toolbox()
tb.register("gene_gen", gep.Gene, pset=pset, head_length=6)
def link_add(*genes):  # geppy calls the linker once on all genes
    total = genes[0]
    for g in genes[1:]:
        total = total + g
    return total

tb.register("individual", creator.Individual, gene_gen=tb.gene_gen, n_genes=3,
            linker=link_add)
tb.register("population", tools.initRepeat, list, tb.individual)
tb.register("compile", gep.compile_, pset=pset)

def evaluate(ind):
    f = tb.compile(ind)
    total = 0.0
    for a, y in zip(A, Y):
        try:
            e = abs(f(a) - y)
        except (OverflowError, ZeroDivisionError):
            continue
        e = 0.0 if e <= 0.01 else e
        if e <= 100:
            total += 100 - e
    return (total,)

tb.register("evaluate", evaluate)
tb.register("select", tools.selRoulette)
tb.register("mut_uniform", gep.mutate_uniform, pset=pset, ind_pb=0.051, pb=1)
tb.register("mut_is_transpose", gep.is_transpose, pb=0.1)
tb.register("mut_ris_transpose", gep.ris_transpose, pb=0.1)
tb.register("mut_gene_transpose", gep.gene_transpose, pb=0.1)
tb.register("cx_1p", gep.crossover_one_point, pb=0.2)
tb.register("cx_2p", gep.crossover_two_point, pb=0.5)
tb.register("cx_gene", gep.crossover_gene, pb=0.1)

evals, successes, elapsed = 0, 0, 0.0
for r in range(runs):
    random.seed(seed + r)
    pop = tb.population(n=30)
    start = time.perf_counter()
    pop, log = gep.gep_simple(pop, tb, n_generations=50, n_elites=1, verbose=False)
    elapsed += time.perf_counter() - start
    evals += sum(rec["nevals"] for rec in log)
    successes += max(ind.fitness.values[0] for ind in pop) >= 1000 - 1e-6
print(json.dumps({"evaluations": evals, "seconds": elapsed, "successes": successes,
                  "runs": runs}))
'''


def emot_engine() -> tuple[Engine, RegressionProblem]:
    data = np.loadtxt(DATA, delimiter=",", skiprows=1)
    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a",), head=6, n_genes=3)
    config = GepConfig(population_size=30, selection="roulette", mutation=0.051,
                       is_transposition=0.1, ris_transposition=0.1,
                       transposition_lengths=(1, 2, 3), gene_transposition=0.1,
                       one_point=0.2, two_point=0.5, gene_recombination=0.1)
    problem = RegressionProblem(data[:, :1], data[:, 1], selection_range=100, precision=0.01)
    return Engine(spec, config), problem


def success_rate(runs: int, seed: int) -> dict:
    engine, problem = emot_engine()
    results = [run_regression(np.random.default_rng(s), engine, problem, 50)
               for s in np.random.SeedSequence(seed).spawn(runs)]
    wins = [r.success_generation for r in results if r.success_generation is not None]
    return {"runs": runs, "successes": len(wins), "success_rate": len(wins) / runs,
            "median_success_generation": statistics.median(wins) if wins else None}


def emot_throughput(runs: int, seed: int) -> dict:
    engine, problem = emot_engine()
    run_regression(np.random.default_rng(0), engine, problem, 2)  # compile the kernels
    evals, start = 0, time.perf_counter()
    for s in np.random.SeedSequence(seed).spawn(runs):
        evals += run_regression(np.random.default_rng(s), engine, problem, 50,
                                stop_on_success=False).evaluations
    return {"evaluations": evals, "seconds": time.perf_counter() - start}


def geppy_throughput(runs: int, seed: int) -> dict:
    python = VENV / "bin" / "python"
    if not python.exists():
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "-q", "geppy==0.1.3",
                        "deap>=1.4", "numpy"], check=True)
    script = VENV / "geppy_sr.py"
    script.write_text(GEPPY_SCRIPT)
    out = subprocess.run([str(python), str(script), str(runs), str(seed), str(DATA)],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--throughput-runs", type=int, default=20)
    parser.add_argument("--seed", type=int, default=2001)
    parser.add_argument("--skip-geppy", action="store_true")
    args = parser.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, "
          f"{platform.python_implementation()} {platform.python_version()}")
    sr = success_rate(args.runs, args.seed)
    print(f"emot SR success: {sr['successes']}/{sr['runs']} = {sr['success_rate']:.2f} "
          f"(paper 1.00), median generation {sr['median_success_generation']}")
    ours = emot_throughput(args.throughput_runs, args.seed)
    ours_eps = ours["evaluations"] / ours["seconds"]
    print(f"emot:  {ours['evaluations']} evaluations in {ours['seconds']:.2f} s = "
          f"{ours_eps:,.0f} evaluations/s")
    if args.skip_geppy:
        return
    theirs = geppy_throughput(args.throughput_runs, args.seed)
    theirs_eps = theirs["evaluations"] / theirs["seconds"]
    print(f"geppy: {theirs['evaluations']} evaluations in {theirs['seconds']:.2f} s = "
          f"{theirs_eps:,.0f} evaluations/s (successes {theirs['successes']}/"
          f"{theirs['runs']} after 50 generations)")
    print(f"ratio emot / geppy: {ours_eps / theirs_eps:.1f}x")


if __name__ == "__main__":
    main()
