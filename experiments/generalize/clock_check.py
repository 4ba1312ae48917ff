"""The metronome changes nothing but a sense (#15): a check of variants/*_clock.xml.

    .venv/bin/python experiments/generalize/clock_check.py

Steps jumper_round_distance_filter.xml and its clock variant side by side for 25 s under the
same random commands (a new one every control step), and raises an error unless the
lamp's every coordinate (qpos) is the same in both, bit for bit, at every step; prints how
far the `clock` sense strays from -cos(4 pi t) (the integrator's phase drift).
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

VARIANTS = Path(__file__).resolve().parent / "variants"


def stray(seconds: float = 25.0, seed: int = 0) -> float:
    """How far the clock sense strays from -cos(4 pi t) over `seconds`; raises if the lamp
    moves differently with the clock."""
    plain = mujoco.MjModel.from_xml_path(str(VARIANTS / "jumper_round_distance_filter.xml"))
    clocked = mujoco.MjModel.from_xml_path(
        str(VARIANTS / "jumper_round_distance_filter_clock.xml"))
    a, b = mujoco.MjData(plain), mujoco.MjData(clocked)
    adr = clocked.sensor_adr[mujoco.mj_name2id(clocked, mujoco.mjtObj.mjOBJ_SENSOR, "clock")]
    rng = np.random.default_rng(seed)
    worst = 0.0
    for step in range(round(seconds / plain.opt.timestep)):
        if step % 2 == 0:
            a.ctrl[:] = b.ctrl[:] = rng.uniform(plain.actuator_ctrlrange[:, 0],
                                                plain.actuator_ctrlrange[:, 1])
        mujoco.mj_step(plain, a)
        mujoco.mj_step(clocked, b)
        if not np.array_equal(a.qpos, b.qpos[:plain.nq]):
            raise RuntimeError(f"the lamp moves differently with the clock at t = "
                               f"{a.time:.3f} s")
        mujoco.mj_forward(clocked, b)
        worst = max(worst, abs(b.sensordata[adr] + np.cos(4 * np.pi * b.time)))
    return worst


def main(seconds: float = 25.0) -> None:
    print(f"lamp identical with and without the clock over {seconds:g} s (qpos, bit for bit); "
          f"clock within {stray(seconds):.3f} of -cos(4 pi t)")


if __name__ == "__main__":
    main()
