"""What a task is: a character and scene, a duration, what to record, and how to judge.

A task judges in two steps so that a simulation's result can be reused (the phenotype cache):
`measure(trace)` turns the recorded frames into named numbers per simulation, which depend on
the motion only; `score(measures, context)` turns them into standardized fitness (lower is
better, 0 ideal), and may depend on the generation (the paper's phase). Without `score`, the
fitness is the sum of the measures.

Scenarios: each individual may be simulated in several scenarios (other target positions),
all in the same batch; its fitness is the mean over them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.quality import Anatomy, Thresholds
from emot.sim.model import Character
from emot.sim.rollout import Trace

Measures = dict[str, np.ndarray]


@dataclass(frozen=True)
class Scenario:
    """One start condition: sites moved to new positions (e.g. the target)."""

    site_pos: dict[str, tuple[float, float, float]] = field(default_factory=dict)


@dataclass(frozen=True)
class Context:
    """What a score may depend on besides the measures."""

    generation: int  # 1-based: the generation being judged
    max_generations: int

    @property
    def phase(self) -> float:
        """EMOT eq. (5): sqrt(p / P)."""
        return float(np.sqrt(self.generation / self.max_generations))


@dataclass(frozen=True)
class Task:
    """An animator's judgement of a motion."""

    name: str
    character: str  # a packaged character's name or a path to an MJCF file
    measure: Callable[[TaskTrace], Measures]
    score: Callable[[Measures, Context], np.ndarray] | None = None
    duration: float = 20.0
    frame_every: int = 1  # physics steps per recorded frame: 2000 slots over 20 s at 0.01 s
    control_interval: int = 1  # physics steps per control step (the programs' step)
    record: tuple[str, ...] = ("sensordata", "qpos", "qvel")
    scenarios: tuple[Scenario, ...] = (Scenario(),)
    success: Callable[[Measures], np.ndarray] | None = None
    senses: tuple[str, ...] | None = None  # sensors the controller reads; None: all
    description: str = ""
    quality: Thresholds = field(default_factory=Thresholds)  # how emot.quality judges motion

    def standardized(self, measures: Measures, context: Context) -> np.ndarray:
        if self.score is not None:
            return np.asarray(self.score(measures, context), dtype=np.float64)
        return np.sum([np.asarray(v, np.float64) for v in measures.values()], axis=0)


class TaskTrace:
    """A rollout's frames, read by name: sensors, joints, sites."""

    def __init__(self, character: Character, trace: Trace, scenarios: tuple[Scenario, ...],
                 n_individuals: int):
        self.character = character
        self.raw = trace
        self.scenarios = scenarios
        self.n_individuals = n_individuals

    @property
    def time(self) -> np.ndarray:
        return self.raw.time

    @property
    def status(self) -> np.ndarray:
        return self.raw.status

    def field(self, name: str) -> np.ndarray:
        if name not in self.raw.data:
            raise EmotError(f"the task reads {name!r} but does not record it; add it to "
                            "Task(record=...)")
        return self.raw.data[name]

    def sensor(self, name: str) -> np.ndarray:
        """Sensor `name` over time: `[N, F, dim]`."""
        return self.field("sensordata")[:, :, self.character.sensor_slice(name)]

    @cached_property
    def anatomy(self) -> Anatomy:
        """The character's root body, its hinges and the ground (emot.quality)."""
        return Anatomy.of(self.character.model)

    def root_quat(self) -> np.ndarray:
        """Orientation (w, x, y, z) of the root body: `[N, F, 4]`."""
        adr = self._root_qpos()
        return self.field("qpos")[:, :, adr + 3 : adr + 7]

    def root_velocity(self) -> tuple[np.ndarray, np.ndarray]:
        """The root's linear (world, m/s) and angular (rad/s) velocity: `[N, F, 3]` each."""
        self._root_qpos()
        dof = self.anatomy.root_dof
        qvel = self.field("qvel")
        return qvel[:, :, dof : dof + 3], qvel[:, :, dof + 3 : dof + 6]

    def _root_qpos(self) -> int:
        if self.anatomy.root_qpos < 0:
            raise EmotError("the character has no freejoint: its root is fixed in the world")
        return self.anatomy.root_qpos

    def hinge_dof_addresses(self) -> np.ndarray:
        m = self.character.model
        hinge = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
        return m.jnt_dofadr[hinge]

    def joint_angles(self) -> np.ndarray:
        """Angles of every hinge joint: `[N, F, J]` (0 is the model's neutral pose).

        A joint without limits (a bearing that may spin) is wrapped to [-pi, pi): turning it
        a full circle brings it back to the same pose.
        """
        m = self.character.model
        hinge = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
        angles = self.field("qpos")[:, :, m.jnt_qposadr[hinge]]
        free = ~m.jnt_limited[hinge].astype(bool)
        angles[:, :, free] = (angles[:, :, free] + np.pi) % (2 * np.pi) - np.pi
        return angles

    def joint_speeds(self) -> np.ndarray:
        """Angular velocities of every hinge joint: `[N, F, J]`."""
        return self.field("qvel")[:, :, self.hinge_dof_addresses()]

    def free_body_position(self, body: str) -> np.ndarray:
        """World position of a free body's origin `[N, F, 3]`, from its freejoint's qpos."""
        m = self.character.model
        bid = self.character.body_id(body)
        joints = [j for j in range(m.njnt) if m.jnt_bodyid[j] == bid
                  and m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
        if not joints:
            raise EmotError(f"body {body!r} has no freejoint; read its position from a "
                            "framepos sensor instead")
        adr = int(m.jnt_qposadr[joints[0]])
        return self.field("qpos")[:, :, adr : adr + 3]

    def site_position(self, name: str) -> np.ndarray:
        """Each simulation's world position of a site fixed in the world `[N, 3]`."""
        m = self.character.model
        sid = self.character.site_id(name)
        if m.site_bodyid[sid] != 0:
            raise EmotError(f"site {name!r} is not fixed in the world; read it with a sensor")
        base = np.array(m.site_pos[sid], dtype=np.float64)
        per = [np.array(s.site_pos.get(name, base), np.float64) for s in self.scenarios]
        return np.tile(np.array(per), (self.n_individuals, 1))


def check_measures(task: Task, measures: Any, n: int, generation: int) -> Measures:
    """One clear error when a user's measure returns the wrong thing."""
    where = f"task {task.name!r}, generation {generation}"
    if not isinstance(measures, dict) or not measures:
        raise EmotError(f"{where}: measure() must return a dict of arrays, got "
                        f"{type(measures).__name__}")
    out = {}
    for key, value in measures.items():
        array = np.asarray(value, dtype=np.float64)
        if array.shape != (n,):
            raise EmotError(f"{where}: measure {key!r} has shape {array.shape}, expected "
                            f"({n},), one value per simulation")
        out[key] = array
    return out


def check_fitness(task: Task, fitness: Any, ok: np.ndarray, generation: int) -> np.ndarray:
    """The fitness of the simulations that ran (`ok`); failed ones get the worst (inf)."""
    where = f"task {task.name!r}, generation {generation}"
    array = np.asarray(fitness, dtype=np.float64)
    n = ok.shape[0]
    if array.shape != (n,):
        raise EmotError(f"{where}: fitness has shape {array.shape}, expected ({n},)")
    array = np.where(ok, array, np.inf)
    if np.isnan(array).any():
        raise EmotError(f"{where}: fitness is NaN for {int(np.isnan(array).sum())} "
                        "simulations; make the score finite (a simulation that failed is "
                        "already given the worst fitness)")
    if (array < 0).any():
        raise EmotError(f"{where}: fitness is negative; standardized fitness is >= 0 "
                        "(0 ideal)")
    return array
