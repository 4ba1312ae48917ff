"""Two stages (#15): evolve a row's finished populations on under another fitness
(`emot evolve --start-from`), and judge the second stage on the 20 held-out targets.

The first stage is a row of generalize.py (the row flags name it; its task is
`--first-task`, default the packaged Jumper); the second starts from each of its runs' last
population with the same settings and seed (so the same training targets) and `--task`.
Only first-stage runs that have finished here are taken on.

    .venv/bin/python experiments/generalize/two_stages.py --sizes 4 --population 200
        --seeds 1-3,5-6,8 --task experiments/generalize/variants/jumper_landing.py
        [--workers 2] [--report]

Runs are cached by emot.run.sweep beside generalize.py's (results/KEY.json; a second
stage's key counts what it starts from), verdicts in heldout/KEY.json.
"""

from __future__ import annotations

import argparse
import copy
from pathlib import Path

import generalize as driver  # this folder's driver: its runs and their flags

from emot.run import config as cfg
from emot.run.sweep import key


def stages(a: argparse.Namespace, size: int) -> list[tuple[cfg.RunConfig, cfg.RunConfig]]:
    """(first stage, second stage) for each finished first-stage run of the row."""
    first = copy.copy(a)
    first.task = a.first_task
    out = []
    for c in driver.row_configs(first, size):
        folder = a.root.resolve() / "runs" / key(c)
        if (folder / "best.json").exists():
            out.append((c, cfg.replace(c, task=a.task, start_from=str(folder))))
        else:
            print(f"seed {c.seed}: the first stage has not run here (generalize.py runs it)")
    return out


def row(root: Path, first: cfg.RunConfig, second: cfg.RunConfig, summary: dict) -> str:
    before, after = driver.held_out(root, first), driver.held_out(root, second)
    return (f"| {second.seed} | {before['successes']} / {before['paper_successes']} / "
            f"{100 * before['distance_median']:.0f} % / {before['still_median']:.2g} rad/s | "
            f"{after['successes']} | {after['within_5']} | {after['paper_successes']} | "
            f"{100 * after['distance_median']:.0f} % | {after['still_median']:.2g} rad/s | "
            f"{summary.get('cpu_s', 0) / 60:.1f} min |")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    driver.add_row_flags(p)
    p.add_argument("--first-task", default="jumper", help="the first stage's task")
    driver.add_sweep_flags(p)
    a = p.parse_args()
    root = a.root.resolve()
    print("| seed | first stage: animator-grade / old notion / median distance / fastest "
          "joint | second: animator-grade (of 20) | within 5 % | old notion | median "
          "distance | median fastest joint, last s | CPU |\n" + "|---" * 8 + "|")
    for size in (int(s) for s in a.sizes.split(",")):
        pairs = stages(a, size)
        done = driver.summaries(a, root, [s for _, s in pairs])
        for (first, second), summary in zip(pairs, done, strict=True):
            if summary:
                print(row(root, first, second, summary), flush=True)


if __name__ == "__main__":
    main()
