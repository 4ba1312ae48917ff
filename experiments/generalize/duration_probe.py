"""Are a controller's held-out failures slow arrivals? The same controller judged with more
time (#15, a probe).

The filtered-motor row's seed 7 fails 5 of the 20 held-out targets, and frames show it still
hopping toward (or round) the marker at 20 s. This probe judges a run's best on the 20
held-out targets with the task's duration raised (every other setting the run's; the
measures over "the last second" are then the new duration's last second), by the packaged
Jumper's success. At the run's own duration it must reproduce heldout/KEY.json, or it stops.

    .venv/bin/python experiments/generalize/duration_probe.py --runs KEY[,KEY] [--durations 30,40]

(runs/KEY/ must be here: restore.py rebuilds a reported run's folder from controllers/.)
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

import generalize as driver  # this folder's driver: its verdicts
import pinned_bearing

from emot.errors import EmotError
from emot.run import runner

HERE = Path(__file__).resolve().parent


def lasting(run: runner.Run, duration: float) -> runner.Run:
    """`run` simulated for `duration` seconds (its Simulation's steps: what every batch
    simulation of the run reads; the task's own duration is only build()'s default)."""
    steps = round(duration / float(run.character.model.opt.timestep))
    return dataclasses.replace(run, sim=dataclasses.replace(run.sim, n_steps=steps))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", required=True, help="run keys (folders under runs/), comma-"
                   "separated")
    p.add_argument("--durations", default="30,40", help="seconds, comma-separated")
    a = p.parse_args()
    print("| run | duration | held-out animator-grade (of 20) | within 5 % | median distance "
          "| median fastest joint, last s |\n|---|---|---|---|---|---|")
    for key in a.runs.split(","):
        run, best = pinned_bearing.load(HERE / "runs" / key)
        own = run.duration
        for duration in [own, *(float(d) for d in a.durations.split(","))]:
            v = driver.verdict(lasting(run, duration), best)
            if duration == own and v != json.loads((HERE / "heldout" / f"{key}.json")
                                                   .read_text()):
                raise EmotError(f"{key}: at its own duration the verdict is not the cached one")
            print(f"| {key} | {duration:g} s | {v['successes']} | {v['within_5']} | "
                  f"{100 * v['distance_median']:.1f} % | {v['still_median']:.2g} rad/s |",
                  flush=True)


if __name__ == "__main__":
    main()
