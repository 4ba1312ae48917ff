"""Would a scanner stop if its commands faded on arrival? Every steering controller the rows
found scans (the bearing turning at its limit, the legs kicking as the target passes) and
none stops. This probe wraps each of a run's evolved formulas in an arrival gate,

    gated = ifneg(target[0] * target[0] + target[1] * target[1] - r * r, 0, formula)

(every command 0 while the target is within r metres of the bearing, horizontally, in the
bearing's frame; the friction in the joints' gears then holds the lamp still), and judges the
gated controller on the 20 held-out targets with the packaged Jumper's success. The gate is
a program of the run's own function set (ifneg, add, sub, mul) and terminals — eleven
nodes on top of each formula (five functions, four terminals, two constants), more than a
head of 10 leaves — so the probe asks whether a
controller that steers AND stops exists next to what evolution found, not whether
evolution finds it.

The controller runs as the portable file does (best.json's formulas text, plain MuJoCo:
emot.export.controller.PortableController); with r = 0 (no gate) the probe must reproduce
emot's own held-out evaluation (generalize.evaluate, the batch simulation) measure for
measure on every target, or it stops.

    .venv/bin/python experiments/generalize/gate_probe.py --sizes 8 --seeds 1 [--radii 0.05,0.1]
        [--runs FOLDER,...  (run folders under runs/ instead of the row's)]

Reads the runs of generalize.py (runs/KEY/, not committed: run the row first).
"""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path
from typing import Any

import generalize as driver  # this folder's driver: its runs and their flags
import mujoco
import numpy as np
import pinned_bearing
from failures import failed_checks
from one_target import judged

from emot.export import controller
from emot.run import generalize, runner, targets


def gated(content: dict[str, Any], radius: float) -> dict[str, Any]:
    """best.json's content with every formula behind the arrival gate (radius 0: as is)."""
    if radius <= 0:
        return content
    genes = [{**g, "expression": f"ifneg(target[0] * target[0] + target[1] * target[1] - "
                                  f"{radius * radius!r}, 0, {g['expression']})"}
             for g in content["genes"]]
    return {**content, "genes": genes}


def judge(run: runner.Run, folder: Path, content: dict[str, Any], point: np.ndarray
          ) -> dict[str, Any]:
    """The task's measures and success of `content`'s controller on one target (the run's
    model.xml, plain MuJoCo)."""
    model = mujoco.MjModel.from_xml_path(str(folder / "model.xml"))
    ok, measures = judged(run, model, lambda m: controller.PortableController(content, m).control,
                          point, round(content["duration"] / content["timestep"]),
                          int(content["frame_every"]), int(content["control_interval"]))
    return {"success": ok, "measures": measures}


def probe(folder: Path, radii: list[float]) -> list[str]:
    content = controller.read(folder / "best.json")
    run, best = pinned_bearing.load_any(folder)
    points = targets.held_out(run.character.model, run.config.target_site,
                              run.config.target_radius)
    rows = []
    for r in [0.0, *radii]:
        results = [judge(run, folder, gated(content, r), p) for p in points]
        if r == 0:
            check_against(generalize.evaluate(run, best, points), results)
        d = np.array([x["measures"]["distance"] for x in results])
        still = np.median([x["measures"]["still"] for x in results])
        tilt = np.median([x["measures"]["tilt"] for x in results])
        failing = Counter(c for x in results for c in failed_checks(x["measures"]))
        rows.append(f"| {folder.name} | {'none' if r == 0 else f'{r:g} m'} | "
                    f"{sum(x['success'] for x in results)} | {int(np.sum(d <= 0.05))} | "
                    f"{100 * np.median(d):.0f} % | {still:.2g} rad/s | {tilt:.0f}° | "
                    + (", ".join(f"{n} {c}" for n, c in failing.most_common()) or "none")
                    + " |")
        print(rows[-1], flush=True)
    return rows


def check_against(batch: list[dict[str, Any]], results: list[dict[str, Any]]) -> None:
    """The ungated portable replay must give emot's own batch evaluation (the held-out
    verdict generalize.py caches) on every target: the same success, the same measures."""
    for i, (b, x) in enumerate(zip(batch, results, strict=True)):
        if b["success"] != x["success"] or b["measures"] != x["measures"]:
            raise SystemExit(f"held-out target {i}: the ungated replay gives {x}, emot's "
                             f"evaluation {b}: the probe does not replay the run")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    driver.add_row_flags(p)
    p.add_argument("--radii", default="0.05,0.1,0.15", help="gate radii, metres")
    p.add_argument("--runs", default="", help="run folders under runs/, comma-separated, "
                   "instead of the row's (e.g. pinned_bearing.py's)")
    a = p.parse_args()
    print("| run | gate radius | animator-grade (of 20) | within 5 % | median distance | "
          "median fastest joint, last s | median tilt | checks failed (targets) |\n"
          "|---|---|---|---|---|---|---|---|")
    folders = ([a.root.resolve() / "runs" / f for f in a.runs.split(",")] if a.runs
               else driver.finished_runs(a))
    for folder in folders:
        probe(folder, [float(r) for r in a.radii.split(",")])


if __name__ == "__main__":
    main()
