"""How well does a pointing law point? The bearing alone (every other command 0), on the 20
held-out targets, standing (#15, a probe for pinned_bearing.py's laws).

The bearing's velocity motor (kv 3) turns against its gears' dry friction (1 N m): a
command under 1/3 rad/s leaves it still. A proportional law `gain * target[1]` therefore
stops turning once the target's sideways coordinate falls under 1 / (3 gain) metres (17 cm
at gain 2), less what the bearing coasts; the lamp then hops along a line that misses the
target by that much, which on a 1 m target is more than the 5 % animator-grade allows.
This measures the miss of each law: the target's sideways coordinate seen from the
bearing after 8 s, in cm and degrees, and the bearing's fastest speed over the last second.

    .venv/bin/python experiments/generalize/pointing_probe.py [--gains 2,5,10] [--law turn]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco
import numpy as np
from pinned_bearing import BEHIND, TURN

from emot.run import targets

MODEL = Path(__file__).resolve().parent / "variants" / "jumper_invariant.xml"
SECONDS = 8.0


def command(law: str, gain: float, target: np.ndarray) -> float:
    """pinned_bearing's laws (LAWS) as numbers: proportional, or `turn` (TURN rad/s while
    the target is more than BEHIND metres behind, then proportional)."""
    if law == "turn" and target[0] + BEHIND < 0:
        return TURN
    return gain * float(target[1])


def miss(law: str, gain: float, point: np.ndarray) -> tuple[float, float, float]:
    """(sideways miss m, degrees, fastest bearing speed over the last second)."""
    model = mujoco.MjModel.from_xml_path(str(MODEL))
    model.site_pos[model.site("target").id] = point
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    steps, interval = round(SECONDS / model.opt.timestep), 2
    low, high = model.actuator_ctrlrange[0]
    speeds = np.empty(steps)
    for step in range(steps):
        if step % interval == 0:
            data.ctrl[0] = np.clip(command(law, gain, data.sensor("target").data), low, high)
        mujoco.mj_step(model, data)
        speeds[step] = abs(data.joint("k0").qvel[0])
    seen = data.sensor("target").data
    last = speeds[-round(1.0 / model.opt.timestep):]
    return float(seen[1]), float(np.degrees(np.arctan2(seen[1], seen[0]))), float(last.max())


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--gains", default="2,5,10")
    p.add_argument("--law", choices=("proportional", "turn"), default="turn")
    a = p.parse_args()
    model = mujoco.MjModel.from_xml_path(str(MODEL))
    points = targets.held_out(model)
    print("| law | held-out targets | median sideways miss | worst | median angle | worst | "
          "misses over 5 % of the distance | fastest bearing, last s |\n" + "|---" * 8 + "|")
    for gain in (float(g) for g in a.gains.split(",")):
        rows = np.array([miss(a.law, gain, p) for p in points])
        side, angle = np.abs(rows[:, 0]), np.abs(rows[:, 1])
        share = side / np.linalg.norm(points[:, :2], axis=1)
        print(f"| {a.law}, gain {gain:g} | {len(points)} | {100 * np.median(side):.1f} cm | "
              f"{100 * side.max():.1f} cm | {np.median(angle):.1f}° | {angle.max():.1f}° | "
              f"{int(np.sum(share > 0.05))} | {rows[:, 2].max():.3f} rad/s |", flush=True)


if __name__ == "__main__":
    main()
