"""Is a better general controller in the population than the one delivered? Every individual
of a finished run's last population (its checkpoint: the population the last generation
evaluated), judged on the 20 held-out targets like the delivered best (generalize.py).

If some individual succeeds where the delivered best does not, the fitness ranks motions
wrongly; if none does, the search never found one. The runs are generalize.py's (the same
flags name them; run that first), or any run folders under runs/ (`--runs`, e.g.
pinned_bearing.py's). About 3 CPU-minutes per run of population 100.

With `--validation`, each individual is judged on 20 validation targets too (drawn as
training targets are, from a seed no run uses, so none lies near a held-out target) and the
one best there is named with its held-out verdict: what a run would deliver if it chose its
controller on targets it was not evolved on, the held-out set left unseen by the choice.

    .venv/bin/python experiments/generalize/population.py --sizes 8 --seeds 1 [--top 10]
        [--runs KEY,...] [--validation]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import generalize as driver  # this folder's driver: its runs and their flags
import numpy as np
import pinned_bearing

from emot.gep.genome import Population
from emot.run import checkpoint, generalize, runner, targets

VALIDATION_SEED = 9999  # the validation targets' seed: no run here is evolved with it
VALIDATION = 20


def scan(folder: Path, top: int, validation: bool = False) -> None:
    run, _ = pinned_bearing.load_any(folder)
    population = checkpoint.read(folder / "checkpoint").state.population
    rows = [driver.verdict(run, population.take(np.array([i])))
            for i in range(population.size)]
    if validation:
        chosen(run, population, rows)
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


def chosen(run: runner.Run, population: Population, held: list[dict]) -> None:
    """The individual best on the validation targets (most animator-grade, then the nearest
    median distance) and its held-out verdict `held[i]`."""
    points = targets.training(run.character.model, VALIDATION_SEED, VALIDATION,
                              run.config.target_site, run.config.target_radius)
    scores = [driver.summarized(generalize.evaluate(run, population.take(np.array([i])),
                                                    points))
              for i in range(population.size)]
    best = min(range(population.size),
               key=lambda i: (-scores[i]["successes"], scores[i]["distance_median"]))
    h = held[best]
    print(f"  chosen on {VALIDATION} validation targets: individual {best}, animator-grade "
          f"{scores[best]['successes']} there; held-out animator-grade {h['successes']}, "
          f"within 5 % {h['within_5']}, median distance {100 * h['distance_median']:.1f} % "
          f"(the most animator-grade on validation: "
          f"{max(s['successes'] for s in scores)}; on held-out: "
          f"{max(r['successes'] for r in held)})")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    driver.add_row_flags(p)
    p.add_argument("--top", type=int, default=10, help="print the best N individuals")
    p.add_argument("--runs", default="", help="run folders under runs/, comma-separated, "
                   "instead of the row's (e.g. pinned_bearing.py's)")
    p.add_argument("--validation", action="store_true", help="choose an individual on "
                   f"{VALIDATION} validation targets and give its held-out verdict")
    a = p.parse_args()
    folders = ([a.root.resolve() / "runs" / f for f in a.runs.split(",")] if a.runs
               else driver.finished_runs(a))
    for folder in folders:
        if a.runs:  # finished_runs prints its own heading
            print(f"{folder.name}:")
        scan(folder, a.top, a.validation)


if __name__ == "__main__":
    main()
