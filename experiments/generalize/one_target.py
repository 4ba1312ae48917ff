"""One control on one target, judged with the task's own measures and success (plain MuJoCo,
outside the batch simulation): the shared tail of the probes that run a controller emot's
engine cannot express (a gate, a clock) or one read back from its portable file."""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

from emot.run import runner, targets
from emot.sim.plain_loop import plain_loop
from emot.sim.rollout import Trace
from emot.tasks.base import Scenario, TaskTrace

FIELDS = ("qpos", "qvel", "sensordata")


def simulated(run: runner.Run, model: mujoco.MjModel,
              control: Callable[[mujoco.MjModel], Callable[[mujoco.MjData], None]],
              point: np.ndarray, steps: int, frame_every: int, control_interval: int
              ) -> tuple[Scenario, dict[str, np.ndarray]]:
    """The recorded frames of the control `control(model)` gives, `steps` physics steps long,
    with `run.config.target_site` moved to `point` in `model` (changed in place) before the
    control is built, and the scenario that names that target."""
    scenario = targets.scenarios(point[None], run.config.target_site)[0]
    for name, pos in scenario.site_pos.items():
        model.site_pos[model.site(name).id] = pos
    return scenario, plain_loop(model, control(model), steps, FIELDS, frame_every,
                                control_interval)


def judged(run: runner.Run, model: mujoco.MjModel,
           control: Callable[[mujoco.MjModel], Callable[[mujoco.MjData], None]],
           point: np.ndarray, steps: int, frame_every: int, control_interval: int
           ) -> tuple[bool, dict[str, float]]:
    """`run.task`'s success and measures of `simulated`'s motion."""
    one = measured(run, *simulated(run, model, control, point, steps, frame_every,
                                   control_interval))
    return bool(np.all(run.task.success(one))), {k: float(v[0]) for k, v in one.items()}


def measured(run: runner.Run, scenario: Scenario, frames: dict[str, np.ndarray]
             ) -> dict[str, np.ndarray]:
    """`run.task`'s measures (each an array of one) of one simulation's recorded frames."""
    trace = Trace(frames["time"], {f: frames[f][None] for f in FIELDS},
                  np.zeros(1, np.int8), np.full(1, -1))
    measures = run.task.measure(TaskTrace(run.character, trace, (scenario,), 1))
    return {k: np.asarray(v, np.float64).reshape(1) for k, v in measures.items()}
