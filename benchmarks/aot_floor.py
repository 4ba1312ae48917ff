"""Would kernels compiled ahead of time get `emot regress` under numba's start-up floor? (#17)

`emot regress` cannot be 100x geppy through the CLI while every command pays numba's
floor (importing numba and loading a cached kernel: 0.67-0.97 s here, against the 0.24 s
that 100x leaves on SR). This measures the alternative: emot's own fitness-case kernel
(`evaluate.gene_cases`, the same Python source) compiled ahead of time with `numba.pycc`
into an extension module, which a process loads without importing numba at all.

1. Builds the module in a temporary folder (about 15 s of compiling, once).
2. Checks it against the JIT kernel: the same bits on every gene of a random population.
3. Times whole processes, alternated: Python with numpy only; numpy and the AOT module,
   running the kernel once; and numba's floor (import numba, load one cached emot kernel).
4. The whole SR job as a prototype: the whole compiled run (`regression._run_kernel`,
   exported through a wrapper that takes the rates as an array) in the module too, checked
   against the JIT `run_regression` (the same history, run for run), and a process that
   runs `emot regress`'s SR job (100 runs, every generation, one core) on numpy and the
   module alone, timed beside `emot regress` itself. The prototype reads its initial
   populations from a file (drawing them, `random_population`, lives in a package that
   imports numba); their drawing time, measured in this process, is added to its figure.
   Then geppy, vectorized, as `regress_peers.py` runs it (10 runs scaled to `--runs`).

    .venv/bin/python benchmarks/aot_floor.py [--repeats 7]

`numba.pycc` is deprecated (numba's "Deprecation Notices"); nothing in emot uses it.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np

import regress_peers as peers  # this folder's: the SR problem and `emot regress`'s command
from emot.gep.algorithm import Engine
from emot.gep.evaluate import case_work, evaluate_cases
from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population
from emot.gep.primitives import lookup
from emot.gep.regression import RegressionProblem, run_regression

SIGNATURE = "void(i4[:], i4[:], f8[:], i8, f8[:, :], i8[:], f8[:])"  # gene_cases' arguments

# the whole run's arguments (regression._run_kernel's, the rates as an array) and a
# result array (generations evaluated, first success)
RUN_SIGNATURE = ("void(u8[:], i2[:, :, :], i2[:, :, :], f8[:, :, :], b1, i8, b1, f8, f8, "
                 "i4[:], i4[:], i8, i8, f8[:, :], f8[:], i8, f8, f8, b1, i8, b1, i8, i8, i8, "
                 "f8, i8, f8, f8, b1, f8[:], i8[:], f8, f8[:], i2[:, :, :], i2[:, :, :], "
                 "f8[:, :, :], i8[:])")

BUILD = textwrap.dedent(f"""
    from numba.pycc import CC
    from emot.gep.algorithm import Rates
    from emot.gep.evaluate import gene_cases
    from emot.gep.regression import _run_kernel
    cc = CC("emot_aot_probe")
    cc.output_dir = {{out!r}}
    cc.target_cpu = "host"  # as the JIT compiles (pycc's default is a generic x86-64)
    cc.export("gene_cases", "{SIGNATURE}")(gene_cases.py_func)

    def run(seeds, genes, dc, constants, has_c, generations, stop, max_fitness, tolerance,
            arities, opcodes, n_functions, constant_symbol, cases, target, link, srange,
            precision, relative, n_elites, tournament, tsize, head, n_symbols, fprob,
            n_constants, lo, hi, integer, r, lengths, tuning_scale, history, best_genes,
            best_dc, best_constants, out):
        rates = Rates(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], r[9], r[10])
        out[0], out[1] = _run_kernel(
            seeds, genes, dc, constants, has_c, generations, stop, max_fitness, tolerance,
            arities, opcodes, n_functions, constant_symbol, cases, target, link, srange,
            precision, relative, n_elites, tournament, tsize, head, n_symbols, fprob,
            n_constants, lo, hi, integer, rates, lengths, tuning_scale, history, best_genes,
            best_dc, best_constants)

    cc.export("run", "{RUN_SIGNATURE}")(run)
    cc.compile()
""")

# the AOT process: numpy and the module only (asserted: numba is never imported)
AOT_RUN = textwrap.dedent("""
    import sys
    import numpy as np
    import emot_aot_probe
    cases = np.linspace(-5, 5, 10).reshape(-1, 1)
    work = np.empty((1 + 16, 10)); work[:1] = cases.T
    row = np.arange(1, 17).astype(np.int64)
    op = np.array([0, -1, -1], np.int32); arg = np.array([1, 0, 0], np.int32)
    out = np.empty(10)
    emot_aot_probe.gene_cases(op, arg, np.zeros(3), 3, work, row, out)
    assert "numba" not in sys.modules and out[0] == -10.0
""")

# emot regress's SR job on numpy and the AOT module alone: every run's arguments from
# job.npz (written by `write_job`), in the kernel's order; the per-run ones stacked
AOT_JOB = textwrap.dedent("""
    import sys
    import numpy as np
    import emot_aot_probe
    with np.load("job.npz") as z:  # read once: an npz member is read again at each access
        d = {k: z[k] for k in z.files}
    data = np.loadtxt(str(d["csv"]), delimiter=",", skiprows=1)
    shared = {"cases": np.ascontiguousarray(data[:, :1]),
              "target": np.ascontiguousarray(data[:, 1])}
    per_run = set(str(x) for x in d["per_run"])
    order = [str(x) for x in d["order"]]
    out, found = np.zeros(2, np.int64), 0
    for k in range(d["genes"].shape[0]):
        args = [d[n][k].copy() if n in per_run else shared[n] if n in shared
                else d[n].item() if d[n].ndim == 0 else d[n] for n in order]
        emot_aot_probe.run(*args, out)
        found += out[1] >= 0
    assert "numba" not in sys.modules
    print(found)
""")

FLOOR_RUN = textwrap.dedent("""
    import numpy as np
    from emot.gep.fitness import ferreira_fitness
    ferreira_fitness(np.zeros((1, 10)), np.zeros(10), 100.0, 0.01)
""")


def build(folder: Path) -> None:
    subprocess.run([sys.executable, "-c", BUILD.format(out=str(folder))], check=True)
    sys.path.insert(0, str(folder))


def check_bits() -> int:
    """The AOT kernel on every gene of a random SR population, against the JIT one."""
    import emot_aot_probe  # built above

    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a",), head=6, n_genes=3)
    programs = compile_population(spec, random_population(np.random.default_rng(0), spec,
                                                           200))
    cases = np.linspace(-5.0, 5.0, 10).reshape(-1, 1)
    want = evaluate_cases(programs, cases)
    work, row = case_work(cases, programs.op.shape[2])
    got = np.empty_like(want)
    for p in range(programs.op.shape[0]):
        for g in range(programs.op.shape[1]):
            emot_aot_probe.gene_cases(programs.op[p, g], programs.arg[p, g],
                                      programs.value[p, g], int(programs.size[p, g]), work,
                                      row, got[p, g])
    if not np.array_equal(want.view(np.uint64), got.view(np.uint64)):
        raise SystemExit("the AOT kernel does not give the JIT kernel's bits")
    return want.shape[0] * want.shape[1]


def kernel_args(engine: Engine, problem: RegressionProblem, rng: np.random.Generator,
                generations: int) -> dict:
    """`run`'s arguments (`out` aside) as `run_regression` builds them for `_run_kernel`,
    the same draws from `rng`; every generation run (no stop on success)."""
    spec, c = engine.spec, engine.config
    pop = engine.init(rng).population
    seeds = np.asarray(rng.bit_generator.random_raw(max(generations, 1)), np.uint64)
    best = pop.take(np.array([0]))
    return dict(
        seeds=seeds, genes=pop.genes.copy(), dc=pop.dc.copy(), constants=pop.constants.copy(),
        has_c=spec.has_constants, generations=generations, stop=False,
        max_fitness=problem.max_fitness, tolerance=1e-9 * problem.max_fitness,
        arities=spec.arities, opcodes=spec.opcodes, n_functions=spec.n_functions,
        constant_symbol=spec.constant_symbol, cases=problem.cases, target=problem.target,
        link=lookup(problem.link).opcode, srange=problem.selection_range,
        precision=problem.precision, relative=problem.relative, n_elites=c.elites,
        tournament=c.selection == "tournament", tsize=c.tournament_size, head=spec.head,
        n_symbols=spec.n_symbols, fprob=spec.head_function_probability,
        n_constants=spec.n_constants, lo=spec.constant_range[0], hi=spec.constant_range[1],
        integer=spec.integer_constants, r=np.asarray(engine._rates, np.float64),
        lengths=engine._lengths, tuning_scale=c.tuning_scale,
        history=np.empty(generations + 1), best_genes=best.genes, best_dc=best.dc,
        best_constants=best.constants)


PER_RUN = ("seeds", "genes", "dc", "constants", "history", "best_genes", "best_dc",
           "best_constants")


def check_runs(engine: Engine, problem: RegressionProblem, generations: int) -> int:
    """The AOT whole run against the JIT `run_regression`: the same best per generation."""
    import emot_aot_probe  # built above

    for seed in range(5):
        args = kernel_args(engine, problem, np.random.default_rng(seed), generations)
        out = np.zeros(2, np.int64)
        emot_aot_probe.run(*args.values(), out)
        want = run_regression(np.random.default_rng(seed), engine, problem, generations,
                              stop_on_success=False)
        if out[0] != want.generations or tuple(args["history"]) != want.best_per_generation:
            raise SystemExit(f"the AOT run differs from run_regression (seed {seed})")
    return 5


def write_job(folder: Path, engine: Engine, problem: RegressionProblem, csv: Path,
              runs: int, generations: int) -> float:
    """job.npz: `emot regress`'s runs (its seeds: SeedSequence(0) spawned), each run's
    arguments; returns the seconds the initial populations took to draw here."""
    start = time.perf_counter()
    every = [kernel_args(engine, problem, np.random.default_rng(s), generations)
             for s in np.random.SeedSequence(0).spawn(runs)]
    drawn = time.perf_counter() - start
    first = every[0]
    arrays = {n: np.stack([a[n] for a in every]) for n in PER_RUN}
    rest = {n: np.asarray(v) for n, v in first.items() if n not in PER_RUN
            and n not in ("cases", "target")}
    np.savez(folder / "job.npz", **arrays, **rest, csv=str(csv), order=list(first),
             per_run=list(PER_RUN))
    return drawn


def wall(code: str, folder: Path) -> float:
    """Seconds of a whole process: Python source, or a command line (`emot ...`)."""
    cmd = code.split() if code.startswith("/") else [sys.executable, "-c", code]
    start = time.perf_counter()
    subprocess.run(cmd, check=True, cwd=folder, capture_output=True)
    return time.perf_counter() - start


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--runs", type=int, default=100, help="runs of the SR job")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        start = time.perf_counter()
        build(folder)
        print(f"built the AOT module in {time.perf_counter() - start:.1f} s")
        print(f"AOT kernel = JIT kernel, bit for bit, on {check_bits()} genes")
        p = peers.PROBLEMS["SR"]
        engine, csv = peers.engine(p), peers.data_file("SR", folder)
        problem = peers.problem(p, csv)
        print(f"AOT whole run = run_regression, generation for generation, on "
              f"{check_runs(engine, problem, p['generations'])} seeds")
        drawn = write_job(folder, engine, problem, csv, a.runs, p["generations"])
        cli = " ".join(peers.emot_command(p, csv, a.runs, 1))
        runs = {"python + numpy": "import numpy",
                "python + numpy + AOT kernel (one call)": AOT_RUN,
                "numba's floor (import, one cached emot kernel)": FLOOR_RUN,
                f"SR job, {a.runs} runs, AOT prototype (+ {drawn:.3f} s drawing)": AOT_JOB,
                f"SR job, {a.runs} runs, `emot regress --threads 1`": cli}
        times: dict[str, list[float]] = {name: [] for name in runs}
        for code in runs.values():
            wall(code, folder)  # warm the file cache and numba's cache once
        for _ in range(a.repeats):
            for name, code in runs.items():
                times[name].append(wall(code, folder))
        # the peer as regress_peers.py runs it: 10 runs, its fixed cost once, runs scaled
        geppy = peers.scaled_whole(peers.peer("geppy", p, csv, 10), a.runs / 10)
    times = {n: [v + drawn for v in t] if "prototype" in n else t for n, t in times.items()}
    for name, t in times.items():
        print(f"{name}: median {statistics.median(t):.3f} s (min {min(t):.3f}, "
              f"{a.repeats} alternated runs)" + (f"; geppy ÷ it: "
              f"{geppy / statistics.median(t):.0f}x" if "SR job" in name else ""))
    print(f"SR job, {a.runs} runs, geppy vectorized (10 runs, scaled): {geppy:.2f} s")


if __name__ == "__main__":
    main()
