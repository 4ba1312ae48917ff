"""The plain loop: one simulation with `mujoco.mj_step`, the oracle of the batched rollout and
the way any controller file is replayed without emot's batch machinery."""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

from emot.sim.model import Character

ScalarPolicy = Callable[[np.ndarray], np.ndarray]  # inputs [C] -> outputs [nu]


def plain_rollout(character: Character, policy: ScalarPolicy, n_steps: int,
                  fields: tuple[str, ...] = ("qpos",), every: int = 1,
                  control_interval: int = 1) -> dict[str, np.ndarray]:
    """Frames `[F, ...]` of one simulation, stepped by plain MuJoCo calls."""
    model = character.model
    data = mujoco.MjData(model)
    mujoco.mj_resetData(model, data)
    mujoco.mj_forward(model, data)
    addresses = character.sensor_addresses
    lo, hi = character.ctrlrange[:, 0], character.ctrlrange[:, 1]
    frames = {f: [np.copy(getattr(data, f))] for f in fields}
    for step in range(n_steps):
        if step % control_interval == 0:
            inputs = np.concatenate([[data.time], data.sensordata[addresses]])
            data.ctrl[:] = np.clip(policy(inputs), lo, hi)
        mujoco.mj_step(model, data)
        mujoco.mj_forward(model, data)
        if (step + 1) % every == 0:
            for f in fields:
                frames[f].append(np.copy(getattr(data, f)))
    return {f: np.array(v) for f, v in frames.items()}
