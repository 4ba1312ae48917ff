"""Would a motor that smooths its command stop the chatter? (#15, a probe of the body.)

The gated runs that arrive fail most held-out targets on chatter: their knee's command flips
sign from one control step to the next (a division by a joint angle near 0 works as a
relay, jitter_reading.py), and the velocity motor follows each flip within a frame. A real
servo does not: its command passes a low-pass filter first. This probe gives every motor
of a run's own model (model.xml) a first-order filter on its command (MuJoCo's
`dyntype="filter"`, time constant tau; `actearly`, so the force uses the filtered command
of the same step), and judges the run's best.json, as the portable file runs it, on the 20
held-out targets with the packaged Jumper's success. tau = 0 is the run's own model: it
must give the run's cached held-out verdict (heldout/FOLDER.json), or the probe stops.

    .venv/bin/python experiments/generalize/filter_probe.py [--runs FOLDER,...]
        [--gaits hand,search] [--taus 0.01,0.02,0.04] [--workers 2]

(from the repository's root; FOLDER: a pinned_bearing.py run under runs/). `--gaits` judges
the hand-written hop on the round base the same way (hand_hop.py's gait, hop_search.py's
first-stage best), on its training targets and on the held-out ones, so that a filter can
be chosen on the training targets before the held-out ones are read.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import hand_hop
import mujoco
import numpy as np
import pinned_bearing
import sinking_reading
from failures import failed_checks
from one_target import judged

from emot.export import controller
from emot.run import targets
from emot.sim.model import low_pass

HERE = Path(__file__).resolve().parent


def filtered(xml: Path | str, tau: float) -> mujoco.MjModel:
    """The model in `xml` (a Path: a file; a str: MJCF text) with every actuator's command
    low-passed (tau s; 0: as is)."""
    spec = (mujoco.MjSpec.from_file(str(xml)) if isinstance(xml, Path)
            else mujoco.MjSpec.from_string(xml))
    return (low_pass(spec, tau) if tau > 0 else spec).compile()


def probe(folder: Path, tau: float) -> dict:
    """The run's best on the held-out targets, its motors filtered at `tau`."""
    content = controller.read(folder / "best.json")
    run, _ = pinned_bearing.load(folder)
    results = []
    for p in targets.held_out(run.character.model, run.config.target_site,
                              run.config.target_radius):
        ok, m = judged(run, filtered(folder / "model.xml", tau),
                       lambda model: controller.PortableController(content, model).control,
                       p, round(content["duration"] / content["timestep"]),
                       int(content["frame_every"]), int(content["control_interval"]))
        results.append((ok, m))
    return summary(folder.name, tau, "held-out", results)


def probe_gait(name: str, tau: float, which: str) -> dict:
    """A hand-written hop on the round base's training or held-out targets, filtered."""
    run, hop = hand_hop.built("round"), sinking_reading.gait(name)
    results = []
    for p in hand_hop.points(run, which):
        model = filtered(run.character.xml, tau)
        results.append(judged(run, model, hop.control, p,
                              round(run.duration / model.opt.timestep),
                              run.sim.frame_every, run.sim.control_interval))
    return summary(name, tau, which, results)


def summary(name: str, tau: float, which: str, results: list[tuple[bool, dict]]) -> dict:
    d = np.array([m["distance"] for _, m in results])
    return {"run": name, "tau": tau, "targets": which,
            "animator_grade": sum(ok for ok, _ in results), "of": len(results),
            "within_5": int(np.sum(d <= 0.05)), "median_distance": float(np.median(d)),
            "median_chatter": float(np.median([m["chatter"] for _, m in results])),
            "failing": dict(Counter(c for _, m in results for c in failed_checks(m))
                            .most_common())}


def cached(folder: Path) -> int:
    return json.loads((HERE / "heldout" / f"{folder.name}.json").read_text())["successes"]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", default="", help="run folders under runs/, comma-separated")
    p.add_argument("--gaits", default="", help="hand-written gaits (hand, search)")
    p.add_argument("--taus", default="0.01,0.02,0.04", help="filter time constants, s")
    p.add_argument("--workers", type=int, default=2)
    a = p.parse_args()
    taus = [0.0, *map(float, a.taus.split(","))]
    print("| run or gait | filter tau | targets | animator-grade | within 5 % | median distance "
          "| median chatter | checks failed (targets) |\n" + "|---" * 8 + "|")
    with ProcessPoolExecutor(a.workers) as pool:
        gaits = [(g, t, w) for g in filter(None, a.gaits.split(",")) for t in taus
                 for w in ("training", "held-out")]
        runs = [(HERE / "runs" / f, t) for f in filter(None, a.runs.split(",")) for t in taus]
        for r in pool.map(probe_gait, *columns(gaits, 3)):
            print(row(r), flush=True)
        for r in pool.map(probe, *columns(runs, 2)):
            if r["tau"] == 0 and r["animator_grade"] != cached(HERE / "runs" / r["run"]):
                raise SystemExit(f"{r['run']}: its own model gives {r['animator_grade']} "
                                 "animator-grade, the cached verdict another: no replay")
            print(row(r), flush=True)


def columns(jobs: list[tuple], width: int) -> list[tuple]:
    """The jobs' arguments, one sequence per parameter (empty ones when there are none)."""
    return list(zip(*jobs, strict=True)) if jobs else [()] * width


def row(r: dict) -> str:
    failing = ", ".join(f"{n} {c}" for n, c in r["failing"].items()) or "none"
    return (f"| {r['run']} | {1000 * r['tau']:g} ms | {r['targets']} | {r['animator_grade']} "
            f"of {r['of']} | {r['within_5']} | {100 * r['median_distance']:.1f} % | "
            f"{r['median_chatter']:.2f}/s | {failing} |")


if __name__ == "__main__":
    main()
