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

from emot.gep.evaluate import case_work, evaluate_cases
from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population

SIGNATURE = "void(i4[:], i4[:], f8[:], i8, f8[:, :], i8[:], f8[:])"  # gene_cases' arguments

BUILD = textwrap.dedent(f"""
    from numba.pycc import CC
    from emot.gep.evaluate import gene_cases
    cc = CC("emot_aot_probe")
    cc.output_dir = {{out!r}}
    cc.export("gene_cases", "{SIGNATURE}")(gene_cases.py_func)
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


def wall(code: str, folder: Path) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True, cwd=folder)
    return time.perf_counter() - start


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=7)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        start = time.perf_counter()
        build(folder)
        print(f"built the AOT module in {time.perf_counter() - start:.1f} s")
        print(f"AOT kernel = JIT kernel, bit for bit, on {check_bits()} genes")
        runs = {"python + numpy": "import numpy",
                "python + numpy + AOT kernel (one call)": AOT_RUN,
                "numba's floor (import, one cached emot kernel)": FLOOR_RUN}
        times: dict[str, list[float]] = {name: [] for name in runs}
        for code in runs.values():
            wall(code, folder)  # warm the file cache and numba's cache once
        for _ in range(a.repeats):
            for name, code in runs.items():
                times[name].append(wall(code, folder))
    for name, t in times.items():
        print(f"{name}: median {statistics.median(t):.3f} s (min {min(t):.3f}, "
              f"{a.repeats} alternated runs)")


if __name__ == "__main__":
    main()
