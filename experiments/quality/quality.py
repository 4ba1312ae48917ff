"""Motion quality of the paper's experiments: Fig. 7 (Jumper, Table 2) and Madzia, seeds
1-10, each run judged animator-grade (the packaged task's success) and by the old notion
(`paper_success`), with the six quality numbers per seed.

    .venv/bin/python experiments/quality/quality.py [jumper] [madzia] [--seeds 1-10]
        [--population N] [--generations G] [--stop-on-success] [--keep-fittest]
        [--workers N] [--report] [--rekey]

By default a run delivers the fittest controller that passes, from the last generation
with one (emot's `keep_passing`); `--keep-fittest` is the paper's rule (the last
generation's fittest), which the runs before keep_passing existed used.

Runs are cached in experiments/quality/results (summaries, committed) and runs/ (run
folders, ignored) by emot.run.sweep, so a second call only reports; `--report` never runs.
Settings were chosen on tuning seeds 101-105; these seeds (1-10) are only reported.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np

from emot.run import config as cfg
from emot.run.sweep import cached, rekey, run_sweep
from emot.tasks.loader import load_task

HERE = Path(__file__).resolve().parent
COLUMNS = (("distance", "distance", lambda v: f"{100 * v:.1f} %"),
           ("tilt", "tilt", lambda v: f"{v:.1f}°"),
           ("still", "fastest joint, last s", lambda v: f"{v:.3g} rad/s"),
           ("root_speed", "root speed, last s", lambda v: f"{v:.3g} m/s"),
           ("chatter", "fast reversals/s", lambda v: f"{v:.2f}"),
           ("penetration", "deepest sinking", lambda v: f"{100 * v:.2f} cm"),
           ("airborne", "airborne frames", lambda v: f"{100 * v:.1f} %"))


def seeds(text: str) -> list[int]:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def configs(task: str, seed_list: list[int], population: int | None,
            generations: int | None = None, stop_on_success: bool = False,
            keep_fittest: bool = False) -> list[cfg.RunConfig]:
    base = cfg.RunConfig()
    return [cfg.replace(base, task=task, seed=s, gep_population_size=population,
                        generations=generations or base.generations,
                        stop_on_success=stop_on_success or None,
                        keep_passing=False if keep_fittest else None) for s in seed_list]


def table(task: str, summaries: list[dict[str, Any]]) -> str:
    """One row per run: the quality numbers, the task's own measure of its safety rule,
    both verdicts."""
    module = sys.modules[load_task(task).measure.__module__]
    first = summaries[0]["final"]["measures"] if summaries else {}
    safety = "head_hits" if "head_hits" in first else "trunk_touches"
    on_box = "trunk_on_box" in first
    head = ["seed", *(c[1] for c in COLUMNS), "root jerk (RMS)", safety.replace("_", " "),
            *(["trunk on the box, last s"] if on_box else []), "animator-grade",
            "old notion", "CPU"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    new = old = 0
    for s in summaries:
        m = s["final"]["measures"]
        ok_new = bool(s["final"]["success"])
        ok_old = bool(module.paper_success({k: np.asarray(v) for k, v in m.items()}))
        new, old = new + ok_new, old + ok_old
        jerk = s["final"]["quality"]["values"]["jerk"]
        cells = [str(s["config"]["seed"]), *(fmt(m[k]) for k, _, fmt in COLUMNS),
                 f"{jerk:.0f} m/s³", f"{m[safety]:.0f}",
                 *([f"{m['trunk_on_box']:.0f} frames"] if on_box else []),
                 "**yes**" if ok_new else "no",
                 "yes" if ok_old else "no", f"{s.get('cpu_s', 0) / 60:.1f} min"]
        lines.append("| " + " | ".join(cells) + " |")
    n = len(summaries)
    lines.append(f"\nAnimator-grade: **{new}/{n}**; old notion: {old}/{n}.")
    return "\n".join(lines)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("tasks", nargs="*", default=["jumper", "madzia"])
    p.add_argument("--seeds", default="1-10")
    p.add_argument("--population", type=int, default=None)
    p.add_argument("--generations", type=int, default=None)
    p.add_argument("--stop-on-success", action="store_true",
                   help="stop each run at its first animator-grade controller")
    p.add_argument("--keep-fittest", action="store_true",
                   help="deliver the last generation's fittest (the paper's rule)")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--root", type=Path, default=HERE)
    p.add_argument("--report", action="store_true", help="only report what is cached")
    p.add_argument("--rekey", action="store_true",
                   help="first file cached runs that the current code reproduces under "
                        "their new keys (after edits that change no result)")
    a = p.parse_args()
    if a.rekey:
        rekey(a.root.resolve())
    for task in a.tasks:
        cs = configs(task, seeds(a.seeds), a.population, a.generations, a.stop_on_success,
                     a.keep_fittest)
        if a.report:
            summaries = [s for s in (cached(a.root.resolve(), c) for c in cs) if s]
        else:
            summaries = run_sweep(cs, a.root, workers=a.workers)
        pop = cs[0].gep.population_size
        print(f"\n### {task}, population {pop}, {cs[0].generations} generations, seeds "
              f"{a.seeds}\n\n{table(task, summaries)}")


if __name__ == "__main__":
    main()
