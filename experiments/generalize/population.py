"""Is a better general controller in the population than the one delivered? Every individual
of a finished run's last population (its checkpoint: the population the last generation
evaluated), judged on the 20 held-out targets like the delivered best (generalize.py).

If some individual succeeds where the delivered best does not, the fitness ranks motions
wrongly; if none does, the search never found one. The runs are generalize.py's (the same
flags name them; run that first). About 3 CPU-minutes per run of population 100.

    .venv/bin/python experiments/generalize/population.py --sizes 8 --seeds 1 [--top 10]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import generalize as driver  # this folder's driver: its runs and their flags
import numpy as np

from emot.run import checkpoint, generalize


def scan(folder: Path, top: int) -> None:
    run, _ = generalize.load(folder)
    population = checkpoint.read(folder / "checkpoint").state.population
    rows = [driver.verdict(run, population.take(np.array([i])))
            for i in range(population.size)]
    rows.sort(key=lambda r: (-r["successes"], -r["paper_successes"], r["distance_median"]))
    for r in rows[:top]:
        print(f"  animator-grade {r['successes']:2d}  old notion {r['paper_successes']:2d}  "
              f"within 5 % {r['within_5']:2d}  median distance "
              f"{100 * r['distance_median']:5.1f} %  median fastest joint "
              f"{r['still_median']:.3g} rad/s")
    steer_and_stop = sum(r["distance_median"] < 0.3 and r["still_median"] < 0.05
                         for r in rows)
    print(f"  of {len(rows)}: {sum(r['successes'] > 0 for r in rows)} animator-grade on any "
          f"held-out target, {sum(r['paper_successes'] >= 16 for r in rows)} with >= 16 by the old "
          f"notion, {steer_and_stop} that steer (median distance < 30 %) and stop (median "
          "fastest joint < 0.05 rad/s)")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    driver.add_row_flags(p)
    p.add_argument("--top", type=int, default=10, help="print the best N individuals")
    a = p.parse_args()
    for folder in driver.finished_runs(a):
        scan(folder, a.top)


if __name__ == "__main__":
    main()
