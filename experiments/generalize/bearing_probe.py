"""Is the scan the steering? Replace the bearing's program of an evolved controller by a
pointing rule and judge it on the 20 held-out targets.

Every steering controller of the population-200 row turns its bearing all run (a ramp or a
constant). A bearing that points at the target and stops there is one gene: `k0 = c *
target[1]` (the target's sideways coordinate seen from the bearing; a velocity motor, so the
bearing turns until the target is straight ahead or behind, depending on the sign of c).
If the other joints' programs only needed the bearing pointed at the target, this would
keep the steering and stop the bearing; if they hop on the scan's rhythm, nothing moves.

    .venv/bin/python experiments/generalize/bearing_probe.py --sizes 4 --population 200
        --seeds 1-3,5-6,8 (the row flags of generalize.py name the runs)

Reads the runs of generalize.py (runs/KEY/, not committed: run the row first).
"""

from __future__ import annotations

import argparse

import generalize as driver  # this folder's driver: its runs and their flags
import numpy as np
from pinned_bearing import pointing  # the same rule, written over one gene

from emot.gep.genome import Population
from emot.run import generalize, runner, targets

GAINS = (-5.0, -2.0, -1.0, 1.0, 2.0, 5.0)


def row(run: runner.Run, pop: Population, points: np.ndarray, label: str) -> str:
    results = generalize.evaluate(run, pop, points)
    d = np.array([r["measures"]["distance"] for r in results])
    still = np.median([r["measures"]["still"] for r in results])
    passed = sum(bool(r["success"]) for r in results)
    return (f"| {label} | {passed} | {int(np.sum(d <= 0.05))} | {int(np.sum(d <= 0.10))} | "
            f"{100 * np.median(d):.0f} % | {still:.2g} rad/s |")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    driver.add_row_flags(p)
    a = p.parse_args()
    print("| seed, bearing | held-out, animator-grade | within 5 % | within 10 % | median "
          "distance | median fastest joint, last s |\n" + "|---" * 6 + "|")
    for folder in driver.finished_runs(a):
        run, best = generalize.load(folder)
        points = targets.held_out(run.character.model, run.config.target_site,
                                  run.config.target_radius)
        seed = run.config.seed
        print(row(run, best, points, f"{seed}, evolved"), flush=True)
        for gain in GAINS:
            pointed = pointing(run.engine.spec, best, gain)
            print(row(run, pointed, points, f"{seed}, {gain:+g} target[1]"), flush=True)


if __name__ == "__main__":
    main()
