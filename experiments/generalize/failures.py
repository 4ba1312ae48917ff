"""Why a run's controller fails the held-out targets: each check of the packaged Jumper's
success (animator-grade) on each of the 20 held-out targets, and the controller itself.

The runs are generalize.py's (the same flags name them; run that first). For each run: its
controller's formulas (best.json), then per held-out target the measures the checks read,
the checks it fails, and each joint's mean velocity and peak speed over the last second (a
joint that spins has its mean near its peak; one that kicks back and forth, a mean near 0);
then how many targets fail each check.

    .venv/bin/python experiments/generalize/failures.py --sizes 8 --seeds 1 [--population N]
        [--task FILE] [--targets 0,3,10]
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import generalize as driver  # this folder's driver: its runs and their flags
import mujoco
import numpy as np

from emot.run import generalize, targets
from emot.tasks import jumper


def failed_checks(measures: dict[str, float]) -> list[str]:
    """The animator-grade checks one motion fails, in the order jumper.success reads them."""
    m = {k: np.asarray([v]) for k, v in measures.items()}
    bad = ["distance"] if m["distance"][0] > 0.05 else []
    bad += ["head"] if m["head_hits"][0] > 0 else []
    return bad + [n for n, ok in jumper.QUALITY.judge(m).items()
                  if ok is not None and not ok[0]]


def line(point: np.ndarray, m: dict[str, float]) -> str:
    return (f"({point[0]:5.2f}, {point[1]:5.2f})  distance {100 * m['distance']:5.1f} %  "
            f"fastest joint {m['still']:6.3f} rad/s  base {m['root_speed']:5.3f} m/s  "
            f"tilt {m['tilt']:5.1f}°  chatter {m['chatter']:4.2f}/s  "
            f"sinking {100 * m['penetration']:4.2f} cm  head hits {m['head_hits']:g}")


def joint_speeds(model: mujoco.MjModel, time: np.ndarray, qvel: np.ndarray) -> str:
    """Per hinge or slide joint, its mean velocity / peak speed over the last second of one
    motion (`qvel` `[F, nv]`)."""
    last = time >= time[-1] - 1.0
    parts = []
    one_dof = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
    for j in range(model.njnt):
        if int(model.jnt_type[j]) in one_dof:
            v = qvel[last, model.jnt_dofadr[j]]
            parts.append(f"{model.joint(j).name} {v.mean():+.2f}/{np.abs(v).max():.2f}")
    return "  ".join(parts)


def report(folder: Path, only: list[int] | None) -> None:
    run, best = generalize.load(folder)
    for gene in json.loads((folder / "best.json").read_text())["genes"]:
        print(f"    {gene['actuator']} = {gene['expression']}")
    points = targets.held_out(run.character.model, run.config.target_site,
                              run.config.target_radius)
    chosen = only if only is not None else list(range(len(points)))
    counts: Counter[str] = Counter()
    trace = generalize.motions(run, best, points[chosen])
    for k, (i, r) in enumerate(zip(chosen, generalize.evaluate(run, best, points[chosen]),
                                   strict=True)):
        bad = failed_checks(r["measures"])
        if (not bad) != bool(r["success"]):  # these checks must be jumper.success's
            raise SystemExit(f"failures.py disagrees with the task's success on target {i}")
        counts.update(bad)
        print(f"  {i:2d} {line(points[i], r['measures'])}  fails: {', '.join(bad) or '-'}\n"
              f"     last second, mean velocity/peak speed: "
              f"{joint_speeds(run.character.model, trace.time, trace['qvel'][k])}")
    print(f"  failing, of {len(chosen)} targets: "
          + (", ".join(f"{n} {c}" for n, c in counts.most_common()) or "none"))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    driver.add_row_flags(p)
    p.add_argument("--targets", default=None, help="only these held-out targets (indices)")
    a = p.parse_args()
    only = [int(i) for i in a.targets.split(",")] if a.targets else None
    for folder in driver.finished_runs(a):
        report(folder, only)


if __name__ == "__main__":
    main()
