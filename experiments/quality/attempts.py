"""Restarts as a search lever: up to N attempts (independent runs, Table 2) per report seed,
each stopping at its first animator-grade controller, until one attempt passes.

Attempt k of seed s is the run of seed s + 1000 k, as `emot evolve --attempts` runs them
(k = 0 is the seed itself: the cached stop-on-success run of quality.py); a seed's attempts
run one after another, so the CPU a seed costs is the sum over its attempts up to the first
that passes. The question: at the
CPU of a population-300 run, do three population-100 attempts succeed more often?

    .venv/bin/python experiments/quality/attempts.py [jumper] [--seeds 1-10] [--attempts 3]
        [--workers 2] [--report]

Runs are cached in experiments/quality (the same sweep root as quality.py: never run both
at once).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from emot.api import ATTEMPT_STRIDE
from emot.run import config as cfg
from emot.run.sweep import cached, run_sweep

HERE = Path(__file__).resolve().parent


def attempt(task: str, seed: int, k: int) -> cfg.RunConfig:
    return cfg.replace(cfg.RunConfig(), task=task, seed=seed + ATTEMPT_STRIDE * k,
                       stop_on_success=True)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("task", nargs="?", default="jumper")
    p.add_argument("--seeds", default="1-10")
    p.add_argument("--attempts", type=int, default=3)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--root", type=Path, default=HERE)
    p.add_argument("--report", action="store_true", help="only report what is cached")
    a = p.parse_args()
    lo, _, hi = a.seeds.partition("-")
    seeds = list(range(int(lo), int(hi or lo) + 1))
    root = a.root.resolve()
    outcome: dict[int, list[dict]] = {s: [] for s in seeds}
    open_seeds = list(seeds)
    for k in range(a.attempts):  # round k: the seeds no attempt has passed yet
        configs = [attempt(a.task, s, k) for s in open_seeds]
        summaries = ([cached(root, c) for c in configs] if a.report
                     else run_sweep(configs, root, workers=a.workers))
        for s, summary in zip(open_seeds, summaries, strict=True):
            if summary is not None:
                outcome[s].append(summary)
        open_seeds = [s for s in open_seeds if outcome[s] and not outcome[s][-1]["final"]
                      ["success"] and len(outcome[s]) == k + 1]
    print("| seed | attempts run | passed at attempt | its distance | tilt | fastest joint, "
          "last s | fast reversals/s | deepest sinking | CPU |\n" + "|---" * 9 + "|")
    passed, cpu = 0, 0.0
    for s in seeds:
        runs = outcome[s]
        at = next((i + 1 for i, r in enumerate(runs) if r["final"]["success"]), None)
        seconds = sum(r["cpu_s"] for r in runs)
        passed, cpu = passed + (at is not None), cpu + seconds
        m = runs[-1]["final"]["measures"]  # the attempt that passed, or the last
        print(f"| {s} | {len(runs)} | {at or 'none'} | {100 * m['distance']:.1f} % | "
              f"{m['tilt']:.1f}° | {m['still']:.3g} rad/s | {m['chatter']:.2f} | "
              f"{100 * m['penetration']:.2f} cm | {seconds / 60:.1f} min |")
    print(f"\nanimator-grade within {a.attempts} attempts: **{passed}/{len(seeds)}**; "
          f"{cpu:.0f} CPU-s in all, "
          f"{cpu / passed:.0f} CPU-s per success" if passed else "no success")


if __name__ == "__main__":
    main()
