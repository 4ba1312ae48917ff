"""How the one animator-grade controller stops: its knee's two branches, traced on the 20
held-out targets (tuning seed 101 of the head-priced pinned round pilot, RESULTS.md).

Its knee formula (best.json, k1 the knee's command on the left, its angle on the right) is

    k1 = 1.763 - ifneg(X, k2 + k1 + target[2], t)
    X  = ifneg(base_vel_b[2], ifneg(k2, base_vel_b[2], base_vel_b[1]), target[0] * k1)

so the knee either servos toward the angle 1.763 - k2 - target[2] ("servo", X < 0) or follows
the ramp 1.763 - t ("ramp"), clipped to its motor's +-12 rad/s. This probe runs the portable
controller (plain MuJoCo, as gate_probe.py does) and, at every control step, checks that the
knee's command is the branch that X picks (it stops if not: the transcription must be the
formula), and reports per target: the verdict, where the target lies in the bearing's frame
at the end (target[0] < 0: passed), the share of the last second in the servo branch and
the part of it picked while the base falls (base_vel_b[2] < 0, the first test of X), the
knee's angle at the end (its limit is +-0.7 rad), the servo's set angle at the end, and the
share of the whole motion in the servo branch.

    .venv/bin/python experiments/generalize/knee_reading.py [--run KEY]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco
import numpy as np
import pinned_bearing
from gate_probe import judge

from emot.export import controller
from emot.run import targets

HERE = Path(__file__).resolve().parent
SEED_101 = "pinned-turn+10-2d98ffcade2e0311"
SET = 1.763254946741493  # the knee formula's constant (printed 1.763 above)


def trace(folder: Path, content: dict, point: np.ndarray) -> dict[str, float]:
    """The knee's branch over the motion to `point`, checked against its command."""
    model = mujoco.MjModel.from_xml_path(str(folder / "model.xml"))
    for name, pos in targets.scenarios(point[None], "target")[0].site_pos.items():
        model.site_pos[model.site(name).id] = pos
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    brain = controller.PortableController(content, model)
    read = {n: (lambda a=a: data.sensordata[a]) for n, a in brain.addresses.items()}
    knee = model.actuator("k1").id
    steps = round(content["duration"] / content["timestep"]) // content["control_interval"]
    last = steps - round(1.0 / (content["timestep"] * content["control_interval"]))
    servo = falling = servo_all = 0
    for step in range(steps):
        brain.control(data)
        s = {n: f() for n, f in read.items()}
        x = ((s["base_vel_b[2]"] if s["k2"] < 0 else s["base_vel_b[1]"])
              if s["base_vel_b[2]"] < 0 else s["target[0]"] * s["k1"])
        branch = s["k2"] + s["k1"] + s["target[2]"] if x < 0 else data.time
        expected = np.clip(SET - branch, -12.0, 12.0)
        if abs(data.ctrl[knee] - expected) > 1e-9:
            raise SystemExit(f"the transcribed knee is not the formula at t={data.time:.3f}")
        servo += step >= last and x < 0
        servo_all += x < 0
        falling += step >= last and x < 0 and s["base_vel_b[2]"] < 0  # X read while falling
        for _ in range(content["control_interval"]):
            mujoco.mj_step(model, data)
            mujoco.mj_forward(model, data)
    brain.control(data)  # the terminals at the end
    s = {n: f() for n, f in read.items()}
    return {"target0": s["target[0]"], "servo_last_s": servo / (steps - last),
            "falling_last_s": falling / (steps - last), "servo_all": servo_all / steps,
            "knee": s["k1"],
            "set_angle": SET - s["k2"] - s["target[2]"]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", default=SEED_101, help="a run folder under runs/ whose knee is "
                   "this formula")
    folder = HERE / "runs" / p.parse_args().run
    content = controller.read(folder / "best.json")
    run, _ = pinned_bearing.load(folder)
    points = targets.held_out(run.character.model, run.config.target_site,
                              run.config.target_radius)
    print("| held-out target | animator-grade | distance | fastest joint, last s | "
          "target[0] at the end | servo share, last s | of it, picked while falling | "
          "knee at the end | servo's set angle at the end | servo share, whole motion |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for point in points:
        m = judge(run, folder, content, point)
        k = trace(folder, content, point)
        print(f"| ({point[0]:.2f}, {point[1]:.2f}) | {m['success']} | "
              f"{100 * m['measures']['distance']:.1f} % | {m['measures']['still']:.2g} rad/s | "
              f"{k['target0']:+.2f} m | {k['servo_last_s']:.2f} | {k['falling_last_s']:.2f} | "
              f"{k['knee']:+.2f} rad | {k['set_angle']:+.2f} rad | {k['servo_all']:.2f} |",
              flush=True)


if __name__ == "__main__":
    main()
