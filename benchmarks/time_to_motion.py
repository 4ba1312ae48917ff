"""Time to a good motion: CPU-seconds per successful Jumper run, animator-grade and the
paper's old notion side by side, from the same runs.

Each seed runs the paper's Table 2 (or `--population`, `--generations`); runs are cached in
`--root` (emot.run.sweep), so a second call reports without running. Per run it reads
`cpu_s` (CPU time of every thread of the run's process, per generation) from the log:
- successes: the final best passes (animator-grade: the task's `success`; old: within 10 %
  of the start distance and no head hit, `emot.tasks.jumper.paper_success`);
- CPU-seconds per success: all runs' CPU-seconds / successes (the cost of one good motion
  when you run seeds until one works);
- median time to a good motion: per seed, the CPU-seconds until the best of a generation
  first passes (never: infinite), median over seeds.

With `--stop-on-success` each run ends at its first animator-grade controller (the run's
`stop_on_success`), so a success costs only the generations it took. By default a full run
delivers the fittest that passes from the last generation with one (`keep_passing`);
`--keep-fittest` delivers the last generation's fittest (the paper's rule, the runs made
before keep_passing existed).

Run: .venv/bin/python benchmarks/time_to_motion.py [--seeds 1-10] [--population 100]
     [--stop-on-success] [--keep-fittest]
"""

from __future__ import annotations

import argparse
import platform
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from emot.run import config as cfg
from emot.run.sweep import run_sweep
from emot.tasks.jumper import paper_success

HERE = Path(__file__).resolve().parent


def seeds(text: str) -> list[int]:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def first_pass(summary: dict[str, Any], passed: list[bool]) -> float:
    """CPU-seconds until the best of a generation first passes (inf: never)."""
    cpu = np.cumsum(summary["generations"]["cpu_s"])
    hits = np.flatnonzero(passed)
    return float(cpu[hits[0]]) if hits.size else float("inf")


def notions(summary: dict[str, Any]) -> dict[str, tuple[bool, list[bool]]]:
    """(final success, success of each generation's best) per notion."""
    m = summary["best_measures"]
    old = [bool(paper_success({k: np.asarray(v[g]) for k, v in m.items()}))
           for g in range(len(m["distance"]))]
    final = summary["final"]["measures"]
    old_final = bool(paper_success({k: np.asarray(v) for k, v in final.items()}))
    return {"animator-grade": (bool(summary["final"]["success"]),
                               summary["generations"]["best_success"]),
            "old (10 %, no head hit)": (old_final, old)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="1-10")
    parser.add_argument("--population", type=int, default=100)
    parser.add_argument("--generations", type=int, default=50)
    parser.add_argument("--stop-on-success", action="store_true")
    parser.add_argument("--keep-fittest", action="store_true",
                        help="deliver the last generation's fittest (the paper's rule)")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--root", type=Path, default=HERE.parent / "experiments" / "quality",
                        help="the sweep cache (default: experiments/quality's: the same runs)")
    args = parser.parse_args()
    print(f"machine: {platform.machine()}, MuJoCo {mujoco.__version__}; Jumper, population "
          f"{args.population}, {args.generations} generations, seeds {args.seeds}"
          f"{', stopping at the first success' if args.stop_on_success else ''}")
    configs = [cfg.replace(cfg.RunConfig(), seed=s, gep_population_size=args.population,
                           generations=args.generations,
                           stop_on_success=args.stop_on_success or None,
                           keep_passing=False if args.keep_fittest else None)
               for s in seeds(args.seeds)]
    summaries = run_sweep(configs, args.root, workers=args.workers)
    cpu = np.array([s["cpu_s"] for s in summaries])
    print(f"CPU-seconds per run: median {np.median(cpu):.0f} (min {cpu.min():.0f}, max "
          f"{cpu.max():.0f})")
    print("| notion | successes | CPU-s per success | median CPU-s to a passing best |")
    print("|---|---|---|---|")
    for name in ("animator-grade", "old (10 %, no head hit)"):
        final = [notions(s)[name][0] for s in summaries]
        first = [first_pass(s, notions(s)[name][1]) for s in summaries]
        n = sum(final)
        per = f"{cpu.sum() / n:.0f}" if n else "no success"
        med = np.median(first)
        print(f"| {name} | {n}/{len(final)} | {per} | "
              f"{'never' if not np.isfinite(med) else f'{med:.0f}'} |")


if __name__ == "__main__":
    main()
