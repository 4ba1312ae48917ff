"""`emot regress` beside geppy (vectorized over the cases, as its own examples write it) and
gplearn, on the same budget: population x generations, F = {+, -, *, /}, every generation
run (no early stop). The peers run on one core each; emot on one core, then on all
(`--threads`: its runs side by side, the same results).

Problems: Ferreira's SR (a^4 + a^3 + a^2 + a, her 10 cases; population 30, 50 generations,
head 6, 3 genes), Koza's quartic (the same function on 20 cases drawn in [-1, 1]), Ferreira's
SI (5n^4 + 4n^3 + 3n^2 + 2n + 1, 10 cases; population 50, 100 generations, head 6, 7 genes,
relative error) and the quartic on 1,000 cases (population 500, 50 generations).

Figures per tool and problem:
- whole: wall seconds of the whole command, process start included, for all runs (a peer
  run for fewer runs, --peer-runs: its fixed cost once plus its runs' time scaled);
- steady: individual evaluations (one individual on all cases, operators and selection
  included) per second inside the process, start-up excluded;
- GPop/s: node evaluations (expressed nodes x cases) per second, the unit of the fastest GP
  engines (emot's nodes are counted exactly on the same populations by the stepwise oracle).

The peers go into a throwaway virtual environment (benchmarks/.bench-venv-peers) on first
use. Run: .venv/bin/python benchmarks/regress_peers.py [--runs 100] [--problems SR,quartic]
The header line gives numba's floor: what any numba program's command costs here before it
does any work (Python, numpy, numba, one cached kernel loaded).
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from emot.gep.algorithm import Engine, GepConfig
from emot.gep.genome import GenomeSpec
from emot.gep.karva import compile_population
from emot.gep.regression import RegressionProblem, raw_fitness, run_regression, run_regressions
from emot.threads import default_threads

HERE = Path(__file__).resolve().parent
DATA = HERE.parent / "tests" / "data"
VENV = HERE / ".bench-venv-peers"
EMOT = Path(sys.executable).with_name("emot")
REPEATS = 5  # emot's figures: the median of this many

PROBLEMS = {
    "SR": dict(cases=10, population=30, generations=50, head=6, genes=3, relative=False,
               range=100.0, precision=0.01, mutation=0.051, one_point=0.2, two_point=0.5),
    "quartic": dict(cases=20, population=30, generations=50, head=6, genes=3,
                    relative=False, range=100.0, precision=0.01, mutation=0.051,
                    one_point=0.2, two_point=0.5),
    "SI": dict(cases=10, population=50, generations=100, head=6, genes=7, relative=True,
               range=20.0, precision=0.0, mutation=0.022, one_point=0.7, two_point=0.1),
    "1000 cases": dict(cases=1000, population=500, generations=50, head=6, genes=3,
                       relative=False, range=100.0, precision=0.01, mutation=0.051,
                       one_point=0.2, two_point=0.5),
}

PEERS = r'''
import json, operator, random, sys, time
import numpy as np
tool, path, runs, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
p = json.loads(sys.argv[5])
data = np.loadtxt(path, delimiter=",", skiprows=1)
A, Y = data[:, 0], data[:, 1]

def ferreira(pred):
    with np.errstate(all="ignore"):
        e = np.abs(pred - Y)
        if p["relative"]:
            e = 100 * e / np.abs(Y)
        e = np.where(e <= p["precision"], 0.0, e)
        return float(np.sum(np.where(e <= p["range"], p["range"] - e, 0.0)))

if tool == "geppy":
    import geppy as gep
    from deap import base, creator, tools

    def protected_div(x, y):  # vectorized, as geppy's numpy examples write it
        with np.errstate(all="ignore"):
            return np.where(np.abs(y) > 1e-9, x / np.where(np.abs(y) > 1e-9, y, 1.0), 1.0)

    pset = gep.PrimitiveSet("Main", input_names=["a"])
    for f in (operator.add, operator.sub, operator.mul, protected_div):
        pset.add_function(f, 2)
    creator.create("FitnessMax", base.Fitness, weights=(1,))
    creator.create("Individual", gep.Chromosome, fitness=creator.FitnessMax)
    tb = gep.Toolbox()
    tb.register("gene_gen", gep.Gene, pset=pset, head_length=p["head"])
    def link_add(*genes):  # geppy calls the linker once on all genes
        total = genes[0]
        for g in genes[1:]:
            total = total + g
        return total

    tb.register("individual", creator.Individual, gene_gen=tb.gene_gen, n_genes=p["genes"],
                linker=link_add)
    tb.register("population", tools.initRepeat, list, tb.individual)
    tb.register("compile", gep.compile_, pset=pset)
    nodes = [0]

    def evaluate(ind):
        nodes[0] += sum(len(g.kexpression) for g in ind) * len(A)
        pred = np.broadcast_to(np.asarray(tb.compile(ind)(A), dtype=float), A.shape)
        return (ferreira(pred),)

    tb.register("evaluate", evaluate)
    tb.register("select", tools.selRoulette)
    tb.register("mut_uniform", gep.mutate_uniform, pset=pset, ind_pb=p["mutation"], pb=1)
    tb.register("mut_is_transpose", gep.is_transpose, pb=0.1)
    tb.register("mut_ris_transpose", gep.ris_transpose, pb=0.1)
    tb.register("mut_gene_transpose", gep.gene_transpose, pb=0.1)
    tb.register("cx_1p", gep.crossover_one_point, pb=p["one_point"])
    tb.register("cx_2p", gep.crossover_two_point, pb=p["two_point"])
    tb.register("cx_gene", gep.crossover_gene, pb=0.1)
    evals, elapsed = 0, 0.0
    for r in range(runs):
        random.seed(seed + r)
        pop = tb.population(n=p["population"])
        start = time.perf_counter()
        pop, log = gep.gep_simple(pop, tb, n_generations=p["generations"], n_elites=1,
                                  verbose=False)
        elapsed += time.perf_counter() - start
        evals += sum(rec["nevals"] for rec in log)
    nodes = nodes[0]
else:  # gplearn, its own estimator on the same budget
    from gplearn.genetic import SymbolicRegressor
    evals, elapsed, nodes = 0, 0.0, 0
    for r in range(runs):
        est = SymbolicRegressor(population_size=p["population"],
                                generations=p["generations"] + 1,
                                function_set=("add", "sub", "mul", "div"),
                                stopping_criteria=-1.0, low_memory=False, n_jobs=1,
                                random_state=seed + r)
        start = time.perf_counter()
        est.fit(A.reshape(-1, 1), Y)
        elapsed += time.perf_counter() - start
        evals += sum(len(g) for g in est._programs)
        nodes += sum(q.length_ for g in est._programs for q in g if q is not None) * len(A)
print(json.dumps({"evaluations": evals, "seconds": elapsed, "nodes": nodes}))
'''


def data_file(name: str, folder: Path) -> Path:
    """The problem's cases as a CSV (a, y)."""
    if name == "SR":
        return DATA / "ferreira2001-sr.csv"
    if name == "SI":
        return DATA / "ferreira2001-si.csv"
    n = PROBLEMS[name]["cases"]
    a = np.random.default_rng(1992).uniform(-1, 1, n)  # Koza's quartic, a fixed draw
    path = folder / f"{name.replace(' ', '_')}.csv"
    np.savetxt(path, np.column_stack([a, a**4 + a**3 + a**2 + a]), delimiter=",",
               header="a,y", comments="", fmt="%.17g")
    return path


def engine(p: dict) -> Engine:
    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a",), head=p["head"], n_genes=p["genes"])
    return Engine(spec, GepConfig(
        population_size=p["population"], selection="roulette", mutation=p["mutation"],
        dc_mutation=p["mutation"], is_transposition=0.1, ris_transposition=0.1,
        transposition_lengths=(1, 2, 3), gene_transposition=0.1, one_point=p["one_point"],
        two_point=p["two_point"], gene_recombination=0.1))


def problem(p: dict, path: Path) -> RegressionProblem:
    d = np.loadtxt(path, delimiter=",", skiprows=1)
    return RegressionProblem(d[:, :1], d[:, 1], p["range"], p["precision"], p["relative"])


def emot_command(p: dict, path: Path, runs: int, threads: int) -> list[str]:
    """`emot regress` on the problem with the peers' budget (every generation run)."""
    return [str(EMOT), "regress", str(path), "--target", "y", "--runs", str(runs),
            "--threads", str(threads),
            "--population", str(p["population"]), "--generations", str(p["generations"]),
            "--head", str(p["head"]), "--genes", str(p["genes"]), "--mutation",
            str(p["mutation"]), "--one-point", str(p["one_point"]), "--two-point",
            str(p["two_point"]), "--selection-range", str(p["range"]), "--precision",
            str(p["precision"]), "--fitness", "relative" if p["relative"] else "absolute",
            "--all-generations", "--json"]


def emot_whole(p: dict, path: Path, runs: int, threads: int) -> float:
    cmd = emot_command(p, path, runs, threads)
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def emot_steady(p: dict, path: Path, runs: int, threads: int) -> dict:
    eng, prob = engine(p), problem(p, path)
    run_regression(np.random.default_rng(0), eng, prob, 2)  # load the kernels
    seeds = np.random.SeedSequence(0).spawn(runs)
    times = []
    for _ in range(REPEATS):  # the median: this machine is shared and noisy
        start = time.perf_counter()
        evals = sum(r.evaluations for r in run_regressions(seeds, eng, prob, p["generations"],
                                                           False, threads))
        times.append(time.perf_counter() - start)
    seconds = statistics.median(times)
    return {"evaluations": evals, "seconds": seconds,
            "nodes": _emot_nodes(eng, prob, p["generations"], seeds[: max(1, runs // 10)])
            * runs / max(1, runs // 10)}


def _emot_nodes(eng: Engine, prob: RegressionProblem, generations: int, seeds) -> int:
    """Expressed nodes x cases over every evaluated individual: the stepwise loop on the
    same seeds evaluates the same populations as run_regression (tested)."""
    total = 0
    for s in seeds:
        rng = np.random.default_rng(s)
        state = eng.init(rng)
        for g in range(generations + 1):
            pop = eng.ask(state)
            fit = raw_fitness(eng, pop, prob)
            total += int(compile_population(eng.spec, pop).size.sum()) * prob.cases.shape[0]
            if g < generations:
                state = eng.tell(rng, state, prob.max_fitness - fit, weights=fit)
    return total


def peer(tool: str, p: dict, path: Path, runs: int) -> dict:
    python = VENV / "bin" / "python"
    if not python.exists():
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "-q", "geppy==0.1.3",
                        "deap>=1.4", "gplearn==0.4.3", "scikit-learn>=1.6", "numpy"],
                       check=True)
    script = VENV / "peers_regress.py"
    script.write_text(PEERS)
    start = time.perf_counter()
    out = subprocess.run([str(python), str(script), tool, str(path), str(runs), "0",
                          json.dumps(p)], check=True, capture_output=True, text=True).stdout
    result = json.loads(out.strip().splitlines()[-1])
    result["whole"] = time.perf_counter() - start
    return result


def scaled_whole(r: dict, scale: float) -> float:
    """A peer's whole command for `scale` times the runs it made: its fixed cost (process
    start, imports, data) once, its runs' time scaled."""
    return r["whole"] - r["seconds"] + r["seconds"] * scale


FLOOR = """
import numba
@numba.njit(cache=True)
def f(x):
    return x + 1
f(1)
"""


def numba_floor() -> float:
    """The least any numba program's command costs here: Python, numpy and numba started and
    one cached kernel loaded and called (the second of two runs, so from the cache)."""
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "floor.py"
        script.write_text(FLOOR)
        times = []
        for _ in range(4):
            start = time.perf_counter()
            subprocess.run([sys.executable, str(script)], check=True)
            times.append(time.perf_counter() - start)
    return min(times[1:])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--problems", default=",".join(PROBLEMS))
    ap.add_argument("--peer-runs", type=int, default=None,
                    help="runs for the peers (default: --runs); their figures are per run")
    a = ap.parse_args()
    cores = default_threads()
    print(f"machine: {platform.machine()}, {platform.python_implementation()} "
          f"{platform.python_version()}, {cores} cores; {a.runs} runs per tool and problem; "
          f"numba floor (start, imports, one cached kernel): {numba_floor():.2f} s\n")
    print("| problem | tool | whole command, s | steady evaluations/s | GPop/s | "
          "emot ÷ tool, whole | emot ÷ tool, steady |\n|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in a.problems.split(","):
            p, path = PROBLEMS[name], data_file(name, Path(tmp))
            runs = a.runs if name != "1000 cases" else max(1, a.runs // 10)
            peer_runs = a.peer_runs or runs
            ours = {}
            emot_whole(p, path, 1, 1)  # numba compiles once per install and edit: not timed
            for threads in sorted({1, cores}):
                whole = emot_whole(p, path, runs, threads)
                steady = emot_steady(p, path, runs, threads)
                eps = steady["evaluations"] / steady["seconds"]
                ours[threads] = (whole, eps)
                print(f"| {name} | emot, {threads} core{'s' if threads > 1 else ''} | "
                      f"{whole:.2f} | {eps:,.0f} | "
                      f"{steady['nodes'] / steady['seconds'] / 1e9:.3f} | | |", flush=True)
            for tool in ("geppy", "gplearn"):
                r = peer(tool, p, path, peer_runs)
                t_whole, t_eps = scaled_whole(r, runs / peer_runs), r["evaluations"] / r["seconds"]
                ratios = " / ".join(f"{t_whole / ours[t][0]:.0f}×" for t in sorted(ours))
                steady_ratios = " / ".join(f"{ours[t][1] / t_eps:.0f}×" for t in sorted(ours))
                print(f"| {name} | {tool} | {t_whole:.2f} | {t_eps:,.0f} | "
                      f"{r['nodes'] / r['seconds'] / 1e9:.4f} | {ratios} | {steady_ratios} |",
                      flush=True)


if __name__ == "__main__":
    main()
