"""Are a controller's held-out failures slow arrivals? The same controller judged with more
time (#15, a probe).

The filtered-motor row's seed 7 fails 5 of the 20 held-out targets, and frames show it still
hopping toward (or round) the marker at 20 s. This probe judges a run's best on the 20
held-out targets with the task's duration raised (every other setting the run's; the
measures over "the last second" are then the new duration's last second), by the packaged
Jumper's success. At the run's own duration it must reproduce heldout/KEY.json, or it stops.

    .venv/bin/python experiments/generalize/duration_probe.py --runs KEY[,KEY] [--durations 30,40]
        [--per 20]

Beside the packaged verdict, a strict column: chatter is fast reversals per second over the
whole motion, so a longer motion with the same reversals reads as calmer; the strict column
allows only the reversals of the run's own duration (or of --per seconds).

(runs/KEY/ must be here: restore.py rebuilds a reported run's folder from controllers/.)
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from collections import Counter
from pathlib import Path

import generalize as driver  # this folder's driver: its verdicts
import pinned_bearing
from failures import failed_checks

from emot.errors import EmotError
from emot.run import generalize, runner, targets

HERE = Path(__file__).resolve().parent


def lasting(run: runner.Run, duration: float) -> runner.Run:
    """`run` simulated for `duration` seconds (its Simulation's steps: what every batch
    simulation of the run reads; the task's own duration is only build()'s default)."""
    steps = round(duration / float(run.character.model.opt.timestep))
    return dataclasses.replace(run, sim=dataclasses.replace(run.sim, n_steps=steps))


def failing(results: list[dict], bound: float) -> tuple[int, str]:
    """How many held-out targets are animator-grade with chatter at most `bound` reversals
    per second, and how many fail each check, most first."""
    strict = sum(bool(r["success"]) and r["measures"]["chatter"] <= bound for r in results)
    counts = Counter(c for r in results for c in failed_checks(r["measures"]))
    return strict, ", ".join(f"{c} {n}" for c, n in counts.most_common()) or "none"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", required=True, help="run keys (folders under runs/), comma-"
                   "separated")
    p.add_argument("--durations", default="30,40", help="seconds, comma-separated ('': the "
                   "run's own alone)")
    p.add_argument("--per", type=float, default=0.0, help="chatter held to the reversals "
                   "of PER seconds in the strict column (0: the run's own duration)")
    a = p.parse_args()
    per = f"{a.per:g} s" if a.per else "the run's own duration"
    print("| run | duration | held-out animator-grade (of 20) | the same, chatter held to the "
          f"reversals of {per} | within 5 % | median distance | median "
          "fastest joint, last s | what fails (targets) |\n|---|---|---|---|---|---|---|---|")
    for key in a.runs.split(","):
        run, best = pinned_bearing.load(HERE / "runs" / key)
        own = run.duration
        points = targets.held_out(run.character.model, run.config.target_site,
                                  run.config.target_radius)
        for duration in [own, *(float(d) for d in a.durations.split(",") if d)]:
            results = generalize.evaluate(lasting(run, duration), best, points)
            v = driver.summarized(results)
            if duration == own and v != json.loads((HERE / "heldout" / f"{key}.json")
                                                   .read_text()):
                raise EmotError(f"{key}: at its own duration the verdict is not the cached one")
            # chatter is reversals per second of the whole motion: allow only as many
            # reversals as `per` seconds would, however long the motion
            bound = run.task.quality.chatter * (a.per or own) / duration
            strict, fails = failing(results, bound)
            print(f"| {key} | {duration:g} s | {v['successes']} | {strict} | {v['within_5']} | "
                  f"{100 * v['distance_median']:.1f} % | {v['still_median']:.2g} rad/s | "
                  f"{fails} |", flush=True)


if __name__ == "__main__":
    main()
