"""The fitness-case kernel (`_cases`, what runs: rows indexed in place, terminals read from
their columns) against three earlier versions kept here: terminals copied into node rows
(#17's second version), rows taken as array views (its first) and one dispatch per node and
case (before #17); the quartic's SR settings, random genomes, on 10 cases (population 30)
and 1,000 cases (population 500). All four compute the same bits (asserted).

    .venv/bin/python benchmarks/case_kernel.py
"""

from __future__ import annotations

import statistics
import time

import numba
import numpy as np

from emot.gep.evaluate import _ADD, _DIV, _IFNEG, _MUL, _SUB, CONSTANT, VARIABLE, _cases, apply
from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population


@numba.njit(cache=True)
def copied_terminals(op, arg, value, size, cases, out):
    n_pop, n_genes, length = op.shape
    columns = np.ascontiguousarray(cases.T)
    n = cases.shape[0]
    buf = np.empty((length + 3, n))
    for p in range(n_pop):
        for g in range(n_genes):
            o = op[p, g]
            a = arg[p, g]
            for i in range(size[p, g] - 1, -1, -1):
                k = o[i]
                c = a[i]
                if k == VARIABLE:
                    for j in range(n):
                        buf[i, j] = columns[c, j]
                elif k == CONSTANT:
                    x = value[p, g, i]
                    for j in range(n):
                        buf[i, j] = x
                elif k == 0:
                    for j in range(n):
                        buf[i, j] = _ADD(buf[c, j], buf[c + 1, j])
                elif k == 1:
                    for j in range(n):
                        buf[i, j] = _SUB(buf[c, j], buf[c + 1, j])
                elif k == 2:
                    for j in range(n):
                        buf[i, j] = _MUL(buf[c, j], buf[c + 1, j])
                elif k == 3:
                    for j in range(n):
                        buf[i, j] = _DIV(buf[c, j], buf[c + 1, j])
                elif k == 5:
                    for j in range(n):
                        buf[i, j] = _IFNEG(buf[c, j], buf[c + 1, j], buf[c + 2, j])
                else:
                    for j in range(n):
                        buf[i, j] = apply(k, buf[c, j], buf[c + 1, j], buf[c + 2, j])
            for j in range(n):
                out[p, g, j] = buf[0, j]


@numba.njit(cache=True)
def row_views(op, arg, value, size, cases, out):
    n_pop, n_genes, length = op.shape
    columns = np.ascontiguousarray(cases.T)
    buf = np.empty((length + 3, cases.shape[0]))
    for p in range(n_pop):
        for g in range(n_genes):
            o = op[p, g]
            a = arg[p, g]
            for i in range(size[p, g] - 1, -1, -1):
                k = o[i]
                if k == VARIABLE:
                    buf[i, :] = columns[a[i]]
                elif k == CONSTANT:
                    buf[i, :] = value[p, g, i]
                else:
                    c = a[i]
                    _view_rows(k, buf[i], buf[c], buf[c + 1], buf[c + 2])
            out[p, g, :] = buf[0]


@numba.njit(cache=True, inline="always")
def _view_rows(k, out, x, y, z):
    n = out.shape[0]
    if k == 0:
        for j in range(n):
            out[j] = _ADD(x[j], y[j])
    elif k == 1:
        for j in range(n):
            out[j] = _SUB(x[j], y[j])
    elif k == 2:
        for j in range(n):
            out[j] = _MUL(x[j], y[j])
    elif k == 3:
        for j in range(n):
            out[j] = _DIV(x[j], y[j])
    elif k == 5:
        for j in range(n):
            out[j] = _IFNEG(x[j], y[j], z[j])
    else:
        for j in range(n):
            out[j] = apply(k, x[j], y[j], z[j])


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


KERNELS = (_cases, copied_terminals, row_views, per_case_dispatch)


def measure(n_cases: int, population: int, repeats: int) -> None:
    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a",), head=6, n_genes=3)
    programs = compile_population(spec, random_population(np.random.default_rng(0), spec,
                                                          population))
    a = np.random.default_rng(1992).uniform(-1, 1, (n_cases, 1))
    args = (programs.op, programs.arg, programs.value, programs.size, a)
    outs = [np.empty((population, 3, n_cases)) for _ in KERNELS]
    for f, out in zip(KERNELS, outs, strict=True):
        f(*args, out)
    for out in outs[1:]:
        assert np.array_equal(outs[0], out, equal_nan=True)  # the same bits
    nodes = int(programs.size.sum()) * n_cases * repeats
    times = {f: [] for f in KERNELS}
    for _ in range(5):  # alternated, so that the machine's load falls on all alike
        for f, out in zip(KERNELS, outs, strict=True):
            start = time.perf_counter()
            for _ in range(repeats):
                f(*args, out)
            times[f].append(time.perf_counter() - start)
    now = statistics.median(times[_cases])
    print(f"{n_cases} cases, population {population}:")
    for f, t in times.items():
        median = statistics.median(t)
        print(f"  {f.__name__}: {median / repeats * 1e6:.1f} us per generation, "
              f"{nodes / median / 1e9:.2f} GPop/s, {median / now:.2f}x the time of _cases")


def main() -> None:
    measure(10, 30, 5000)
    measure(1000, 500, 3)


if __name__ == "__main__":
    main()
