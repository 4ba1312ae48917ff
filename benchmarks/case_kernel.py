"""The fitness-case kernel: one dispatch per node with a loop per primitive (`_cases`, what
runs) against one dispatch per node and case (the kernel before #17, kept here), on the
quartic at 1,000 cases, population 500 of random SR-settings genomes.

    .venv/bin/python benchmarks/case_kernel.py
"""

from __future__ import annotations

import statistics
import time

import numba
import numpy as np

from emot.gep.evaluate import CONSTANT, VARIABLE, _cases, apply
from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population


@numba.njit(cache=True)
def per_case_dispatch(op, arg, value, size, cases, out):
    n_pop, n_genes, length = op.shape
    n_cases = cases.shape[0]
    buf = np.empty((length + 3, n_cases))
    for p in range(n_pop):
        for g in range(n_genes):
            o = op[p, g]
            a = arg[p, g]
            for i in range(size[p, g] - 1, -1, -1):
                k = o[i]
                if k == VARIABLE:
                    for j in range(n_cases):
                        buf[i, j] = cases[j, a[i]]
                elif k == CONSTANT:
                    for j in range(n_cases):
                        buf[i, j] = value[p, g, i]
                else:
                    c = a[i]
                    for j in range(n_cases):
                        buf[i, j] = apply(k, buf[c, j], buf[c + 1, j], buf[c + 2, j])
            for j in range(n_cases):
                out[p, g, j] = buf[0, j]


def main() -> None:
    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a",), head=6, n_genes=3)
    programs = compile_population(spec, random_population(np.random.default_rng(0), spec, 500))
    a = np.random.default_rng(1992).uniform(-1, 1, (1000, 1))
    args = (programs.op, programs.arg, programs.value, programs.size, a)
    outs = [np.empty((500, 3, 1000)) for _ in range(2)]
    for f, out in zip((_cases, per_case_dispatch), outs, strict=True):
        f(*args, out)
    assert np.array_equal(outs[0], outs[1], equal_nan=True)  # the same bits
    nodes = int(programs.size.sum()) * 1000
    times = {_cases: [], per_case_dispatch: []}
    for _ in range(5):
        for f, out in zip((per_case_dispatch, _cases), outs, strict=True):
            start = time.perf_counter()
            f(*args, out)
            times[f].append(time.perf_counter() - start)
    for f, t in times.items():
        print(f"{f.__name__}: {statistics.median(t) * 1e3:.1f} ms per generation, "
              f"{nodes / statistics.median(t) / 1e9:.2f} GPop/s")
    before, now = (statistics.median(times[f]) for f in (per_case_dispatch, _cases))
    print(f"speed-up: {before / now:.2f}x")


if __name__ == "__main__":
    main()
