"""The closed loop of a whole population on one `mujoco.batch.Batch`.

Control semantics (also written into every controller file): at each control step the
policy reads `t` and the sensors of the current state (positions and velocities as
`mj_forward` computes them), its outputs are clipped to each actuator's ctrlrange and written
to `ctrl`, then `control_interval` physics steps follow. Plain MuJoCo reproduces this exactly:
`mj_resetData; mj_forward; loop { read; ctrl = clip(policy); mj_step; mj_forward }`.

Failures are data: a simulation whose outputs are not finite, whose state becomes non-finite,
or whose MuJoCo warning counters (bad qpos/qvel/qacc/ctrl) rise is flagged and frozen from
that step on (its remaining frames repeat its last one); the others go on.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import mujoco
import numpy as np
from mujoco.batch import Batch

from emot.sim.hooks import mujoco_warnings_as_data
from emot.sim.kernels import (
    NONFINITE_OUTPUT,
    NONFINITE_STATE,
    OK,
    UNSTABLE,
    apply_controls,
    check_state,
)
from emot.sim.model import Character
from emot.threads import default_threads

Policy = Callable[[np.ndarray, np.ndarray], None]  # (inputs [N, C], out ctrl [N, nu])

STATUS_NAMES = {OK: "ok", NONFINITE_OUTPUT: "non-finite output",
                NONFINITE_STATE: "non-finite state", UNSTABLE: "unstable (MuJoCo warning)"}
_BAD_WARNINGS = np.array([int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS,
                                            mujoco.mjtWarning.mjWARN_BADQVEL,
                                            mujoco.mjtWarning.mjWARN_BADQACC,
                                            mujoco.mjtWarning.mjWARN_BADCTRL)], np.int64)


@dataclass(frozen=True)
class Recording:
    """What a rollout records: MjData fields, one frame every `every` physics steps."""

    fields: tuple[str, ...] = ("sensordata",)
    every: int = 1


@dataclass
class Trace:
    """Recorded frames `[N, F, ...]` (frame 0 is the start state) and per-simulation status."""

    time: np.ndarray  # [F]
    data: dict[str, np.ndarray]
    status: np.ndarray  # [N] int8, see STATUS_NAMES
    failed_step: np.ndarray  # [N] physics step of the failure, -1 if none
    warnings: dict[int, str] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]


def n_frames(n_steps: int, every: int) -> int:
    return 1 + n_steps // every


def rollout(character: Character, policy: Policy, n_sim: int, n_steps: int,
            recording: Recording = Recording(), control_interval: int = 1,
            nthread: int | None = None, setup: Callable[[Batch], None] | None = None
            ) -> Trace:
    """Simulate `n_sim` closed loops for `n_steps` physics steps."""
    model = character.model
    with mujoco_warnings_as_data():
        batch = Batch(model, n_sim, nthread=nthread or default_threads(), persistent=True)
        batch.reset()
        if setup is not None:
            setup(batch)
            batch.forward()
        loop = _Loop(character, batch, n_sim, recording, n_frames(n_steps, recording.every))
        loop.record(0)
        for step in range(n_steps):
            if step % control_interval == 0:
                loop.control(policy, step)
            loop.advance(step)
            if (step + 1) % recording.every == 0:
                loop.record((step + 1) // recording.every)
        return loop.trace()


class _Loop:
    """The state of one rollout: bound arrays, buffers, status flags."""

    def __init__(self, character: Character, batch: Batch, n_sim: int, recording: Recording,
                 frames: int):
        self.batch = batch
        self.time = batch.bind("time")
        self.sensordata = batch.bind("sensordata")
        self.ctrl = batch.bind("ctrl")
        self.qpos, self.qvel = batch.bind("qpos"), batch.bind("qvel")
        self.fields = {f: batch.bind(f) for f in recording.fields}
        self.data = {f: np.empty((n_sim, frames, *a.shape[1:]), a.dtype)
                     for f, a in self.fields.items()}
        self.times = np.empty(frames)
        n_channels = len(character.channels)
        self.inputs = np.zeros((n_sim, n_channels))
        self.addresses = character.sensor_addresses
        self.out = np.zeros((n_sim, character.model.nu))
        self.lo = np.ascontiguousarray(character.ctrlrange[:, 0])
        self.hi = np.ascontiguousarray(character.ctrlrange[:, 1])
        self.status = np.zeros(n_sim, np.int8)
        self.failed_step = np.full(n_sim, -1, np.int64)
        self.ids: np.ndarray | None = None  # None: all alive
        # Counters start at 0 after reset; a warning raised by the setup counts at step 0.
        self.warning_count = np.zeros(n_sim, np.int64)
        self.warnings = batch.warning  # live (n_sim, mjNWARNING, 2) counters
        self.dt = float(character.model.opt.timestep)
        self.clock = float(self.time[0])

    def control(self, policy: Policy, step: int) -> None:
        self.inputs[:, 0] = self.time
        self.inputs[:, 1:] = self.sensordata[:, self.addresses]
        policy(self.inputs, self.out)
        if apply_controls(self.out, self.lo, self.hi, self.status, self.failed_step, step,
                          self.ctrl):
            self._update_ids()

    def advance(self, step: int) -> None:
        if self.ids is not None and self.ids.size == 0:
            self.clock += self.dt
            return
        self.batch.step(ids=self.ids, stage=mujoco.mjtStage.mjSTAGE_VEL)
        self.clock = float(self.time[self.ids[0]] if self.ids is not None else self.time[0])
        if check_state(self.qpos, self.qvel, self.warnings, _BAD_WARNINGS, self.warning_count,
                       self.status, self.failed_step, step):
            self._update_ids()

    def _update_ids(self) -> None:
        self.ids = np.flatnonzero(self.status == OK)

    def record(self, frame: int) -> None:
        self.times[frame] = self.clock
        for name, array in self.fields.items():
            self.data[name][:, frame] = array

    def trace(self) -> Trace:
        return Trace(self.times, self.data, self.status, self.failed_step, self._warnings())

    def _warnings(self) -> dict[int, str]:
        """For each unstable simulation, the MuJoCo warnings it raised (e.g. BADQACC)."""
        names = {int(w): name.removeprefix("mjWARN_")
                 for name, w in mujoco.mjtWarning.__members__.items()}
        counts = np.asarray(self.warnings)[:, :, 1]
        return {int(i): ", ".join(names[w] for w in _BAD_WARNINGS if counts[i, w] > 0)
                for i in np.flatnonzero(self.status == UNSTABLE)}
