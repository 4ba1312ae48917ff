"""How the distance-terminal pilot's best controller stops: a latch whose radius is the
difference of two joint limits (tuning seed 102, RESULTS.md), traced on the 20 held-out
targets.

Its legs' formulas (best.json; k1..k3 the joints' angles on the right, d the `distance`
sense, vz = base_vel_b[2]) are

    k1 = ifneg(ifneg(vz, vz, k1), 1.969, (k3 - k2 - d) / k1)
    k2 = vz / d
    k3 = -d / 0.901

The head (k3) turns to its limit, -1.2 rad, within the first 1.5 s, and stays there (its
command is never positive). While
the elbow (k2) is above -1.2 - d, a knee bent forward (k1 > 0, the base not falling) is sent
back, and the lamp hops. The elbow is driven by the base's vertical velocity over the
distance, harder the nearer the target; pressed to its own limit, -1.3 rad, it leaves the
knee's command (k3 - k2 - d) / k1 = (0.1 - d) / k1: positive once d < 0.1 m, so the knee is
pressed forward into its limit, +0.7 rad, whatever vz (the falling branch, 1.969, presses it
there too), and nothing moves again. Beyond 0.1 m the command is small and negative
(-0.14 rad/s at 0.2 m, outside the 0.1 rad/s the gears' friction holds against), yet the
latch is seen to hold there too (this probe's table). The stop's radius, 1.3 - 1.2 = 0.1,
is the difference of the elbow's and the head's limits: it holds on every side of the
target, but it is wider than 5 % of a target nearer than 2 m.

This probe runs the portable controller (plain MuJoCo, the run's own measures and success,
one simulation per target) and at every control step checks that the three leg commands are
the transcribed formulas (it stops if not). Per target: the verdict, the measured distance,
the latch (from when to the end k1 >= 0.69, k2 <= -1.29, k3 <= -1.19), the sensed distance
when it latched and at the end, the closest the lamp came before it latched, and how many
times the knee was sent back (the hops' pushes) before.

    .venv/bin/python experiments/generalize/radius_reading.py [--run KEY]
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Iterator
from pathlib import Path

import mujoco
import numpy as np
import pinned_bearing
from one_target import judged

from emot.export import controller
from emot.run import targets

HERE = Path(__file__).resolve().parent
SEED_102 = "pinned-turn+10-7d121b24f5c3d9a3"
KNEE_FALLING = 1.9694500774575827  # the knee's constant (1.969 above)
HEAD_DIVISOR = -0.9013279277330675  # the head's (-0.901 above)
LIMITS = {"k1": 0.69, "k2": -1.29, "k3": -1.19}  # the latch: each joint at its limit


def div(x: float, y: float) -> float:
    return x / y if abs(y) > 1e-9 else 1.0  # the function set's protected division


def expected(s: dict[str, float]) -> np.ndarray:
    """The transcribed legs' commands (k1, k2, k3), clipped as the controller clips them."""
    d, vz, k1 = s["distance"], s["base_vel_b[2]"], s["k1"]
    knee = KNEE_FALLING if (vz if vz < 0 else k1) < 0 else div(s["k3"] - s["k2"] - d, k1)
    return np.clip([knee, div(vz, d), div(d, HEAD_DIVISOR)], [-12, -12, -6], [12, 12, 6])


def recording(content: dict, rows: list[dict[str, float]],
              transcribed: Callable[[dict[str, float]], np.ndarray]
              ) -> Callable[[mujoco.MjModel], Callable[[mujoco.MjData], None]]:
    """A control that is the portable controller, checks the legs' commands against the
    transcription (of the senses, and the time as "t") and keeps each control step's senses
    in `rows`."""
    def control(model: mujoco.MjModel) -> Callable[[mujoco.MjData], None]:
        brain = controller.PortableController(content, model)
        legs = [model.actuator(n).id for n in ("k1", "k2", "k3")]

        def step(data: mujoco.MjData) -> None:
            brain.control(data)
            s = {n: float(data.sensordata[a]) for n, a in brain.addresses.items()}
            s["t"] = float(data.time)
            if np.max(np.abs(data.ctrl[legs] - transcribed(s))) > 1e-9:
                raise SystemExit(f"the transcribed legs are not the formulas at t={data.time:.3f}")
            rows.append({**s, "knee_back": float(data.ctrl[legs[0]] < 0)})
        return step
    return control


def held_from(at: np.ndarray) -> int | None:
    """The first control step from which `at` holds to the end, or None if it does not hold
    at the end."""
    if not at[-1]:
        return None
    return int(len(at) - np.argmin(at[::-1])) if not at.all() else 0


def latch(rows: list[dict[str, float]]) -> int | None:
    """The first control step from which every leg joint stays at its limit, or None."""
    return held_from(np.array([r["k1"] >= LIMITS["k1"] and r["k2"] <= LIMITS["k2"]
                               and r["k3"] <= LIMITS["k3"] for r in rows]))


def traced(folder: Path, transcribed: Callable[[dict[str, float]], np.ndarray]
           ) -> Iterator[tuple[np.ndarray, bool, dict, list[dict[str, float]]]]:
    """Each held-out target of the run in `folder`, simulated once with its portable
    controller checked against `transcribed`: (the target, animator-grade, the measures,
    every control step's senses)."""
    content = controller.read(folder / "best.json")
    run, _ = pinned_bearing.load(folder)
    steps = round(content["duration"] / content["timestep"])
    for point in targets.held_out(run.character.model, run.config.target_site,
                                  run.config.target_radius):
        rows: list[dict[str, float]] = []
        model = mujoco.MjModel.from_xml_path(str(folder / "model.xml"))
        ok, m = judged(run, model, recording(content, rows, transcribed), point, steps,
                       int(content["frame_every"]), int(content["control_interval"]))
        yield point, ok, m, rows


def control_step(folder: Path) -> float:
    """Seconds between two control steps of the run in `folder`."""
    content = controller.read(folder / "best.json")
    return content["timestep"] * content["control_interval"]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", default=SEED_102, help="a run folder under runs/ whose legs are "
                   "these formulas")
    folder = HERE / "runs" / p.parse_args().run
    dt = control_step(folder)
    print("| held-out target | animator-grade | distance | latched at | sensed distance "
          "there | at the end | closest before | knee sent back before (control steps) |")
    print("|---|---|---|---|---|---|---|---|")
    for point, ok, m, rows in traced(folder, expected):
        i = latch(rows)
        before = rows[:i] if i is not None else rows
        print(f"| ({point[0]:.2f}, {point[1]:.2f}) | {ok} | {100 * m['distance']:.1f} % | "
              + (f"{i * dt:.1f} s | {rows[i]['distance']:.3f} m" if i is not None
                 else "never | –")
              + f" | {rows[-1]['distance']:.3f} m | "
              f"{min(r['distance'] for r in before):.3f} m | "
              f"{int(sum(r['knee_back'] for r in before))} |", flush=True)


if __name__ == "__main__":
    main()
