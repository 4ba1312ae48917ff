"""How long does a hand-written hop sink deeper than DESIGN's 1 cm, and where in its cycle?
(#15, a reading of the sinking check, not of evolution.)

The hand-written hop on the round base (hand_hop.py's gait, and the best of hop_search.py's
first stage) fails the animator-grade success on held-out targets mostly by sinking 1.0–1.3
cm (DESIGN: the deepest contact penetration over the run, < 1 cm). This reads, per held-out
target, the recorded frames (every 10 ms, from the `ground` contact sensor that the
packaged measure reads): how many frames are deeper than 1 cm and the longest run of them,
when the deepest comes (the time into the gait's cycle, and how long the lamp was off the
ground before it), and how many targets would be animator-grade if sinking counted only
when deeper than 1 cm for at least 2 or 3 frames in a row (20 or 30 ms; a 30 fps video
shows a frame every 33 ms). The packaged success is not changed by this reading.

    .venv/bin/python experiments/generalize/sinking_reading.py [--gaits hand,search]
        [--targets held-out|training] [--runs all|FOLDER,...] [--workers 2] [--verbose]

(from the repository's root: a run's config names its task file from there).
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import mujoco
import numpy as np
import pinned_bearing
from failures import failed_checks
from hand_hop import HERE, Hop, built, points
from hop_search import best_of
from one_target import measured, simulated

from emot.export import controller
from emot.run import runner, targets

BOUND = 0.01  # m: DESIGN's sinking bound
FRAMES_IN_A_ROW = (2, 3)
Control = Callable[[mujoco.MjModel], Callable[[mujoco.MjData], None]]


def gait(name: str) -> Hop:
    if name == "hand":
        return Hop()
    return Hop(**best_of(json.loads((HERE / "results" / "hop_search-1-300.json")
                                    .read_text()))["hop"])


def longest_run(deep: np.ndarray) -> int:
    """The longest run of consecutive True in `deep`."""
    best = run = 0
    for d in deep:
        run = run + 1 if d else 0
        best = max(best, run)
    return best


def read(run: runner.Run, model: mujoco.MjModel, control: Control, point: np.ndarray,
         steps: int, frame_every: int, control_interval: int, cycle: float | None) -> dict:
    """One target: the packaged checks failed, and the sinking's frames (`cycle`: a clock
    gait's period, to place the deepest frame in it)."""
    scenario, frames = simulated(run, model, control, point, steps, frame_every,
                                 control_interval)
    m = {k: float(v[0]) for k, v in measured(run, scenario, frames).items()}
    adr = int(model.sensor("ground").adr[0])
    found, dist = frames["sensordata"][:, adr], frames["sensordata"][:, adr + 1]
    depth = np.where(found > 0, np.maximum(-dist, 0.0), 0.0)
    deepest = int(np.argmax(depth))
    off = np.flatnonzero(found[:deepest] == 0)  # frames off the ground before the deepest
    flight = 0
    while off.size and off[-1] - flight >= 0 and found[off[-1] - flight] == 0:
        flight += 1
    at = float(frames["time"][deepest])
    return {"failing": failed_checks(m), "penetration": m["penetration"],
            "deep_frames": int(np.sum(depth >= BOUND)), "longest": longest_run(depth >= BOUND),
            "at": at, "into_cycle": None if cycle is None else at % cycle,
            "frames_since_flight": int(deepest - off[-1]) if off.size else -1,
            "flight": flight * float(frames["time"][1] - frames["time"][0])}


def read_gait(name: str, which: str) -> list[dict]:
    run, hop = built("round"), gait(name)
    steps = round(run.duration / run.character.model.opt.timestep)
    return [read(run, mujoco.MjModel.from_xml_string(run.character.xml), hop.control, p,
                 steps, run.sim.frame_every, run.sim.control_interval, hop.cycle)
            for p in points(run, which)]


def read_run(folder: Path) -> list[dict]:
    """An evolved run's best.json on the 20 held-out targets, as the portable file runs."""
    content = controller.read(folder / "best.json")
    run, _ = pinned_bearing.load(folder)
    rows = []
    for p in targets.held_out(run.character.model, run.config.target_site,
                              run.config.target_radius):
        model = mujoco.MjModel.from_xml_path(str(folder / "model.xml"))
        rows.append(read(run, model, lambda m: controller.PortableController(content, m).control,
                         p, round(content["duration"] / content["timestep"]),
                         int(content["frame_every"]), int(content["control_interval"]), None))
    return rows


def describe(i: int, r: dict) -> str:
    when = ("" if r["into_cycle"] is None else f"{1000 * r['into_cycle']:.0f} ms into the "
            "cycle, ")
    landed = ("never off the ground before it" if r["frames_since_flight"] < 0 else
              f"{r['frames_since_flight']} frames after {1000 * r['flight']:.0f} ms off the "
              "ground")
    return (f"{i:2d} sinking {100 * r['penetration']:.2f} cm, deeper than 1 cm on "
            f"{r['deep_frames']} frames (longest run {r['longest']}), deepest at {r['at']:.2f}"
            f" s ({when}{landed}); fails {', '.join(r['failing']) or 'nothing'}")


def summary(name: str, rows: list[dict]) -> str:
    """| name | targets | animator-grade | on sinking (alone) | frames > 1 cm | longest | 2 | 3 |"""
    sinking = [r for r in rows if "penetration" in r["failing"]]
    lasting = [sum(not [c for c in r["failing"] if c != "penetration"] and r["longest"] < n
                   for r in rows) for n in FRAMES_IN_A_ROW]
    frames = ", ".join(str(r["deep_frames"]) for r in sinking) or "none"
    longest = max((r["longest"] for r in sinking), default=0)
    return (f"| {name} | {len(rows)} | {sum(not r['failing'] for r in rows)} | "
            f"{len(sinking)} ({sum(r['failing'] == ['penetration'] for r in sinking)}) | "
            f"{frames} | {longest} | " + " | ".join(map(str, lasting)) + " |")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--gaits", default="hand,search", help="hand-written gaits to read "
                   "(hand: hand_hop's; search: hop_search's first stage best)")
    p.add_argument("--targets", choices=("held-out", "training"), default="held-out")
    p.add_argument("--runs", default="", help="run folders under runs/ (pinned_bearing.py's), "
                   "comma-separated, or 'all': their best.json on the held-out targets")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--verbose", action="store_true", help="one line per target")
    a = p.parse_args()
    print("| gait or run | targets | animator-grade | failing on sinking (on it alone) | "
          "their frames deeper than 1 cm | longest run of them | animator-grade, sinking "
          "counted from 2 frames in a row | from 3 |\n" + "|---" * 8 + "|")
    for name in filter(None, a.gaits.split(",")):
        rows = read_gait(name, a.targets)
        for i, r in enumerate(rows if a.verbose else []):
            print(describe(i, r))
        print(summary(f"{name} ({a.targets})", rows), flush=True)
    names = (sorted(f.name for f in (HERE / "runs").iterdir() if (f / "best.json").exists())
             if a.runs == "all" else list(filter(None, a.runs.split(","))))
    with ProcessPoolExecutor(a.workers) as pool:
        for name, rows in zip(names, pool.map(read_run, [HERE / "runs" / n for n in names]),
                              strict=True):
            for i, r in enumerate(rows if a.verbose else []):
                print(describe(i, r))
            print(summary(name, rows), flush=True)


if __name__ == "__main__":
    main()
