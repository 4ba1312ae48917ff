"""Is a controller "sensitive to the initial condition" (the paper's words)? (#15, axis 2)

Each run's delivered controller, judged at the targets it was evolved for, from 20 held-out
perturbed starts per level (emot.run.starts: the root turned by a yaw drawn within +-DEG,
each joint's start angle offset within +-RAD), with the packaged task's success
(animator-grade). The runs are those of generalize.py (`--sizes 0`: the packaged task's one
fixed target; `--sizes 4`: four training targets; `--start-yaw DEG --pose-noise RAD
--starts N`: the runs generalize.py trained from perturbed starts), so run that first.

    .venv/bin/python experiments/generalize/starts.py [--sizes 0] [--seeds 1-10]
        [--start-yaw DEG] [--pose-noise RAD] [--starts N] [--report]

Verdicts are cached in starts/KEY-LEVEL.json beside the runs' results.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import generalize as driver  # this folder's driver: its runs and its verdict cache
import numpy as np

from emot.gep.genome import Population
from emot.run import config as cfg
from emot.run import generalize, runner, starts
from emot.run.sweep import cached, key

HERE = Path(__file__).resolve().parent
N_STARTS = 20
# (start yaw degrees, pose noise radians): each axis alone, from barely to clearly moved
LEVELS = ((0.0, 0.0), (2.0, 0.0), (5.0, 0.0), (15.0, 0.0), (45.0, 0.0), (0.0, 0.02),
          (0.0, 0.05), (0.0, 0.1))


def _path(root: Path, config: cfg.RunConfig, yaw: float, noise: float) -> Path:
    return root / "starts" / f"{key(config)}-yaw{yaw:g}-noise{noise:g}.json"


def verdict(root: Path, config: cfg.RunConfig, yaw: float, noise: float) -> dict | None:
    """Successes of the run's best at its own targets from N_STARTS held-out starts each
    (cached; None: the run folder is not here)."""
    def judge(run: runner.Run, best: Population) -> dict:
        # the packaged task's: where the model puts it; a target once, however many
        # training starts it had
        own = generalize.training_points(run)
        own = own[np.sort(np.unique(own, axis=0, return_index=True)[1])]
        points = np.repeat(own, N_STARTS if yaw or noise else 1, axis=0)
        begin = (starts.held_out(run.character.model, len(points), yaw, noise)
                 if yaw or noise else None)
        results = generalize.evaluate(run, best, points, begin)
        return {"key": key(config), "seed": config.seed, "targets": config.targets,
                "yaw": yaw, "noise": noise,
                "successes": int(sum(bool(r["success"]) for r in results)),
                "of": len(results),
                "within_5": int(sum(r["measures"]["distance"] <= 0.05 for r in results))}

    return driver.cached_verdict(_path(root, config, yaw, noise),
                                 root / "runs" / key(config), judge)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", default="0")
    p.add_argument("--seeds", default="1-10")
    driver.add_start_flags(p)
    p.add_argument("--root", type=Path, default=HERE)
    p.add_argument("--report", action="store_true", help="only report what is cached")
    a = p.parse_args()
    root = a.root.resolve()
    plain = "unperturbed" if a.start_yaw or a.pose_noise else "as evolved"
    head = " | ".join(f"yaw ±{y:g}°" if y else (f"pose ±{n:g} rad" if n else plain)
                      for y, n in LEVELS)
    for size in (int(s) for s in a.sizes.split(",")):
        print(f"\ntraining targets: {size or '1 (the fixed target)'}; animator-grade "
              f"successes (within 5 %) from {N_STARTS} held-out starts per target\n")
        print(f"| seed | {head} |\n" + "|---" * (len(LEVELS) + 1) + "|")
        totals = np.zeros(len(LEVELS), int)
        for s in driver.seeds(a.seeds):
            config = cfg.replace(cfg.RunConfig(), seed=s, targets=size, starts=a.starts,
                                 start_yaw=a.start_yaw, pose_noise=a.pose_noise)
            if cached(root, config) is None:
                continue
            cells = []
            for i, (yaw, noise) in enumerate(LEVELS):
                v = None if a.report and not _path(root, config, yaw, noise).exists() else verdict(
                    root, config, yaw, noise)
                cells.append("–" if v is None else
                             f"{v['successes']}/{v['of']} ({v['within_5']})")
                totals[i] += 0 if v is None else v["successes"]
            print(f"| {s} | " + " | ".join(cells) + " |", flush=True)
        print("| all | " + " | ".join(str(t) for t in totals) + " |")


if __name__ == "__main__":
    main()
