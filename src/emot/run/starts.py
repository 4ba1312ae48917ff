"""Perturbed start conditions: the second axis of generalization (#15).

The paper: a program "is sensitive to the initial condition". A `StartScenario` (a task's
`Scenario` with a start of its own) may turn the character's root body about the vertical
at the start (`start_yaw`, degrees) and offset its 1-DOF joints' start angles
(`joint_offsets`, radians, kept inside each joint's range). A run draws one perturbation
per scenario from its seed (`start_yaw` and `pose_noise` settings: uniform within +-each);
the held-out perturbations come from a fixed seed of their own, as the held-out targets do.
What is simulated is the full start `qpos` (`start_qpos`), which best.json lists so that a
plain MuJoCo replay starts where the run did.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.sim.root import root_free_joint
from emot.tasks.base import Scenario

HELD_OUT_SEED = 152  # fixed: every run's held-out starts are the same
_TRAINING_STREAM = 0x57A27  # training starts draw from their own stream of the run's seed
_YOURS_STREAM = 0x90125  # the starts of the targets a user gives `emot evaluate`


# A subclass, not new fields of Scenario: emot/tasks/base.py is part of every cached run's
# identity (emot.run.sweep.key), and this changes nothing for a scenario without a start.
@dataclass(frozen=True)
class StartScenario(Scenario):
    """A scenario with its own start: the root body turned, joints' start angles offset."""

    start_yaw: float = 0.0  # degrees the root body is turned about the vertical
    joint_offsets: dict[str, float] = field(default_factory=dict)  # radians, by joint name


def is_perturbed(scenario: Scenario) -> bool:
    return bool(getattr(scenario, "start_yaw", 0.0)) or any(
        getattr(scenario, "joint_offsets", {}).values())


def root_joint(model: mujoco.MjModel) -> int:
    """The free joint of the character's root body (`emot.sim.root`)."""
    joint = root_free_joint(model)
    if joint >= 0:
        return joint
    raise EmotError("start_yaw needs a character whose root body is free (a <freejoint/>); "
                    "this one has none: leave start_yaw at 0")


def angle_joints(model: mujoco.MjModel) -> list[str]:
    """The named 1-DOF joints (hinges and slides) whose start a pose noise moves."""
    kinds = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
    return [model.joint(j).name for j in range(model.njnt)
            if model.jnt_type[j] in kinds and model.joint(j).name]


def start_qpos(model: mujoco.MjModel, scenario: Scenario) -> np.ndarray:
    """The start `qpos` of `scenario`: the model's `qpos0`, the root turned by `start_yaw`
    about the world's vertical, each joint moved by its offset and clipped to its range."""
    qpos = np.array(model.qpos0, np.float64)
    yaw = getattr(scenario, "start_yaw", 0.0)
    if yaw:
        adr = model.jnt_qposadr[root_joint(model)] + 3  # the quaternion after x y z
        half = np.radians(yaw) / 2
        turned = np.empty(4)
        mujoco.mju_mulQuat(turned, np.array([np.cos(half), 0.0, 0.0, np.sin(half)]),
                           qpos[adr:adr + 4].copy())
        qpos[adr:adr + 4] = turned
    for name, offset in getattr(scenario, "joint_offsets", {}).items():
        try:
            j = model.joint(name).id
        except KeyError:
            raise EmotError(f"a scenario offsets joint {name!r}, which the character does not "
                            f"have (its joints: {', '.join(angle_joints(model))})") from None
        adr = model.jnt_qposadr[j]
        value = qpos[adr] + offset
        if model.jnt_limited[j]:
            value = np.clip(value, *model.jnt_range[j])
        qpos[adr] = value
    return qpos


def draw(model: mujoco.MjModel, rng: np.random.Generator, n: int, yaw: float,
         noise: float) -> list[tuple[float, dict[str, float]]]:
    """`n` perturbations: a yaw uniform in [-yaw, yaw] degrees and, per 1-DOF joint, an
    offset uniform in [-noise, noise] radians (both drawn even when 0: the draws of one
    setting do not depend on the other)."""
    if yaw:
        root_joint(model)  # refuse early, with the reason
    names = angle_joints(model)
    yaws = rng.uniform(-1.0, 1.0, n) * yaw
    offsets = rng.uniform(-1.0, 1.0, (n, len(names))) * noise
    return [(float(yaws[i]), {name: float(v) for name, v in zip(names, offsets[i],
                                                                 strict=True) if v})
            for i in range(n)]


def perturb(scenarios: tuple[Scenario, ...],
            starts: list[tuple[float, dict[str, float]]]) -> tuple[Scenario, ...]:
    """Each scenario with its start perturbation."""
    return tuple(StartScenario(site_pos=s.site_pos, start_yaw=yaw, joint_offsets=offsets)
                 for s, (yaw, offsets) in zip(scenarios, starts, strict=True))


def of(scenario: Scenario) -> tuple[float, dict[str, float]]:
    """A scenario's start perturbation (0 and none for a plain Scenario)."""
    return (float(getattr(scenario, "start_yaw", 0.0)),
            dict(getattr(scenario, "joint_offsets", {})))


def training(model: mujoco.MjModel, seed: int, n: int, yaw: float,
             noise: float) -> list[tuple[float, dict[str, float]]]:
    """The run's perturbations, one per scenario, from its seed."""
    return draw(model, np.random.default_rng([seed, _TRAINING_STREAM]), n, yaw, noise)


def held_out(model: mujoco.MjModel, n: int, yaw: float,
             noise: float) -> list[tuple[float, dict[str, float]]]:
    """The held-out perturbations (the same for every run: a fixed seed of their own; the
    yaws of n draws begin those of more, the joint offsets differ with n)."""
    return draw(model, np.random.default_rng(HELD_OUT_SEED), n, yaw, noise)


def yours(model: mujoco.MjModel, n: int, yaw: float,
          noise: float) -> list[tuple[float, dict[str, float]]]:
    """The perturbations of a user's own targets: fixed too, from a stream of their own,
    so adding a target changes nothing of the held-out ones."""
    return draw(model, np.random.default_rng([HELD_OUT_SEED, _YOURS_STREAM]), n, yaw, noise)
