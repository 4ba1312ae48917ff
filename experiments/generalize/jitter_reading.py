"""Where the gated head-15 seed 103's chatter comes from: its knee's command divides by the
knee's own angle, a relay at k1 = 0 (#15, a reading of one controller).

The run (controllers/pinned-turn+10-gate0.04-e225af277e4fa960.json) ends within 0.2–3.5 %
of its four training targets and fails each on chatter. Its knee is

    k1 = ifneg(distance - 0.04, 0, div(ifneg(tz - t - (vy - tx), vx - 5.12, k2 ty), k1))

((tx, ty, tz) the target and (vx, vy, vz) the base's velocity seen from the bearing, `div`
protected, the command clipped at ±12 rad/s). This probe runs the portable controller on
each training target (plain MuJoCo, the run's own measures) and counts, over the control
steps before the gate closes, the knee command's sign flips and how many of them fall on a
step where the knee's angle changed sign (else: where the numerator did), and how often the
command sits at its clip.

    .venv/bin/python experiments/generalize/jitter_reading.py [--run KEY --seed S
        --targets N] [--joint k2]

(the run folder runs/KEY comes from the gated head-15 pilot's command in RESULTS.md.)
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np
import pinned_bearing
from one_target import judged

from emot.export import controller
from emot.run import targets

HERE = Path(__file__).resolve().parent
SEED_103 = "pinned-turn+10-gate0.04-e225af277e4fa960"
CLIP = 12.0


def knee_rows(content: dict, rows: list[tuple[float, float, float]], joint: str = "k1"
              ) -> Callable[[mujoco.MjModel], Callable[[mujoco.MjData], None]]:
    """A control that is the portable controller and keeps, each control step, the knee's
    command, `joint`'s angle and whether the gate is open (the lamp farther than 4 cm)."""
    def control(model: mujoco.MjModel) -> Callable[[mujoco.MjData], None]:
        brain = controller.PortableController(content, model)
        act, adr = model.actuator("k1").id, model.joint(joint).qposadr[0]
        distance = brain.addresses["distance"]

        def step(data: mujoco.MjData) -> None:
            brain.control(data)
            rows.append((float(data.ctrl[act]), float(data.qpos[adr]),
                         float(data.sensordata[distance] >= 0.04)))
        return step
    return control


def flips(cmd: np.ndarray, angle: np.ndarray, open_: np.ndarray) -> tuple[int, int]:
    """The command's sign flips between two control steps with the gate open, and how many
    of them fall where the angle's sign flipped too."""
    both = (open_[1:] > 0) & (open_[:-1] > 0)
    flipped = both & (cmd[1:] * cmd[:-1] < 0)
    return int(flipped.sum()), int((flipped & (angle[1:] * angle[:-1] < 0)).sum())


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", default=SEED_103)
    p.add_argument("--seed", type=int, default=103, help="the run's seed (its training targets)")
    p.add_argument("--targets", type=int, default=4, help="the run's training-set size")
    p.add_argument("--joint", default="k1", help="whose angle's sign flips are compared")
    a = p.parse_args()
    folder = HERE / "runs" / a.run
    content = controller.read(folder / "best.json")
    run, _ = pinned_bearing.load(folder)
    steps = round(content["duration"] / content["timestep"])
    points = targets.training(run.character.model, a.seed, a.targets, run.config.target_site,
                              run.config.target_radius)
    print("| training target | distance | chatter | control steps, gate open | command sign "
          f"flips | of them with {a.joint}'s angle changing sign | command at its clip |\n"
          + "|---" * 7 + "|")
    for point in points:
        rows: list[tuple[float, float, float]] = []
        model = mujoco.MjModel.from_xml_path(str(folder / "model.xml"))
        _, m = judged(run, model, knee_rows(content, rows, a.joint), point, steps,
                      int(content["frame_every"]), int(content["control_interval"]))
        cmd, angle, open_ = np.array(rows).T
        flipped, with_angle = flips(cmd, angle, open_)
        print(f"| ({point[0]:.2f}, {point[1]:.2f}) | {100 * m['distance']:.1f} % | "
              f"{m['chatter']:.1f}/s | {int(open_.sum())} | {flipped} | {with_angle} | "
              f"{100 * np.mean(np.abs(cmd[open_ > 0]) >= CLIP - 1e-9):.0f} % |", flush=True)


if __name__ == "__main__":
    main()
