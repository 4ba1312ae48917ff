"""Would the gated runs that hover by their targets stop inside a wider gate? (#15, a probe)

The filtered setting's steering runs that fail end, most of them, a few centimetres from the
target and still hopping (median held-out distance 3-10 %, fastest joint 3-8 rad/s): the
arrival gate, `ifneg(distance - r, 0, command)` with r = 0.04 m, holds the legs only
inside 4 cm, and a hop that lands 5 cm off goes on. The gate's radius is one constant of
each gated gene (constant 1, pinned_bearing.gating); this probe writes another radius there
in a run's delivered controller, evolved at 0.04, and judges it on the 20 held-out targets
with emot's own batch evaluation (generalize.evaluate). At the run's own radius it must
give the cached verdict (heldout/KEY.json), or it stops.

The success bound is 5 % of the start distance, 5.2 cm on the nearest held-out target
(1.03 m) and 9.9 cm on the farthest: a gate wider than about 5 cm can stop the lamp outside
the bound on near targets. A probe of delivered controllers, changed after evolution: it
tells which radius to evolve with on tuning seeds, not what evolution makes of it.

    .venv/bin/python experiments/generalize/gate_radius_probe.py --runs KEY,KEY
        [--radii 0.05,0.06,0.08]
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import generalize as driver  # this folder's driver: its runs and their verdict
import pinned_bearing
from failures import failed_checks

from emot.gep.genome import Population
from emot.run import generalize, runner, targets

HERE = Path(__file__).resolve().parent


def with_radius(best: Population, radius: float) -> Population:
    """`best` with every gated gene's radius (constant 1 of genes 1..) set to `radius`."""
    out = best.copy()
    out.constants[:, 1:, 1] = radius
    return out


def row(folder: Path, run: runner.Run, best: Population, radius: float) -> tuple[dict, str]:
    points = targets.held_out(run.character.model, run.config.target_site,
                              run.config.target_radius)
    results = generalize.evaluate(run, with_radius(best, radius), points)
    verdict = driver.summarized(results)
    failing = Counter(c for r in results for c in failed_checks(r["measures"]))
    text = (f"| {folder.name[-16:]} | {radius:g} m | {verdict['successes']} | "
            f"{verdict['within_5']} | {100 * verdict['distance_median']:.1f} % | "
            f"{verdict['still_median']:.2g} rad/s | "
            + (", ".join(f"{n} {c}" for n, c in failing.most_common()) or "none") + " |")
    return verdict, text


def probe(folder: Path, radii: list[float]) -> None:
    run, best = pinned_bearing.load(folder)
    own = float(best.constants[0, 1, 1])
    cached = json.loads((HERE / "heldout" / f"{folder.name}.json").read_text())
    verdict, text = row(folder, run, best, own)
    if any(verdict[k] != cached[k] for k in verdict):
        raise SystemExit(f"{folder.name}: at its own radius the probe gives {verdict}, the "
                         f"cached verdict {cached}: the probe does not replay the run")
    print(text, flush=True)
    for r in radii:
        print(row(folder, run, best, r)[1], flush=True)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", required=True, help="run keys under runs/ (the 16 hex digits "
                   "or the folder name), comma-separated")
    p.add_argument("--radii", default="0.05,0.06,0.08", help="gate radii, metres")
    a = p.parse_args()
    print("| run | gate radius | animator-grade (of 20) | within 5 % | median distance | "
          "median fastest joint, last s | checks failed (targets) |\n"
          "|---|---|---|---|---|---|---|")
    for key in a.runs.split(","):
        folders = sorted((HERE / "runs").glob(f"*{key}"))
        if len(folders) != 1:
            raise SystemExit(f"{key}: {len(folders)} run folders under runs/ match; name one")
        probe(folders[0], [float(r) for r in a.radii.split(",")])


if __name__ == "__main__":
    main()
