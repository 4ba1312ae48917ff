"""The plain loop: one simulation stepped by `mujoco.mj_step`, nothing else.

It is the oracle of the batched rollouts and the way a controller file is replayed without
emot's batch machinery (`emot replay`, the exports, the tests all use this one loop), with the
semantics every controller file states: `mj_resetData; mj_forward; loop { every
control_interval steps: control(data); mj_step; mj_forward }`.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

from emot.sim.model import Character

Control = Callable[[mujoco.MjData], None]  # reads the state, writes data.ctrl
ScalarPolicy = Callable[[np.ndarray], np.ndarray]  # inputs [C] -> outputs [nu]


def plain_loop(model: mujoco.MjModel, control: Control, n_steps: int,
               fields: tuple[str, ...] = ("qpos",), every: int = 1,
               control_interval: int = 1, start_qpos: np.ndarray | None = None
               ) -> dict[str, np.ndarray]:
    """Frames `[F, ...]` of `fields` and their `time`, one every `every` physics steps
    (frame 0 is the start state: the model's, or `start_qpos` after the reset)."""
    data = mujoco.MjData(model)
    mujoco.mj_resetData(model, data)
    if start_qpos is not None:
        data.qpos[:] = start_qpos
    mujoco.mj_forward(model, data)
    frames = {f: [np.copy(getattr(data, f))] for f in fields}
    times = [data.time]
    for step in range(n_steps):
        if step % control_interval == 0:
            control(data)
        mujoco.mj_step(model, data)
        mujoco.mj_forward(model, data)
        if (step + 1) % every == 0:
            for f in fields:
                frames[f].append(np.copy(getattr(data, f)))
            times.append(data.time)
    return {**{f: np.array(v) for f, v in frames.items()}, "time": np.array(times)}


def policy_control(character: Character, policy: ScalarPolicy) -> Control:
    """A control that feeds `policy` the character's inputs (t, then its channels) and
    writes its outputs, clipped to each actuator's ctrlrange."""
    addresses = character.sensor_addresses
    lo, hi = character.ctrlrange[:, 0], character.ctrlrange[:, 1]

    def control(data: mujoco.MjData) -> None:
        inputs = np.concatenate([[data.time], data.sensordata[addresses]])
        data.ctrl[:] = np.clip(policy(inputs), lo, hi)
    return control
