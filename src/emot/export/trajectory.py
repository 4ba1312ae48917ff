"""A run's motion as the exporters read it: the model and the recorded frames."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from emot.errors import EmotError


def trajectory_name(scenario: int) -> str:
    """The file of a scenario's motion: trajectory.npz for the first, trajectory-sK.npz."""
    return "trajectory.npz" if scenario == 0 else f"trajectory-s{scenario}.npz"


def scenario_count(run: Path) -> int:
    """How many scenarios' motions a run folder holds (1 for a task with one)."""
    n = 1
    while (Path(run) / trajectory_name(n)).exists():
        n += 1
    return n


@dataclass(frozen=True)
class Trajectory:
    model: mujoco.MjModel  # with the sites where this scenario put them
    time: np.ndarray  # [F]
    qpos: np.ndarray  # [F, nq]
    xpos: np.ndarray  # [F, nbody, 3]
    xquat: np.ndarray  # [F, nbody, 4], w x y z
    scenario: int = 0

    @staticmethod
    def load(run: Path, scenario: int = 0) -> Trajectory:
        run = Path(run)
        for name in ("model.xml", trajectory_name(scenario)):
            if not (run / name).exists():
                raise EmotError(f"{run}: no {name}; is this a finished run folder"
                                + (" with that many scenarios?" if scenario else "?"))
        try:
            model = mujoco.MjModel.from_xml_path(str(run / "model.xml"))
        except ValueError as exc:
            raise EmotError(f"{run / 'model.xml'}: {' '.join(str(exc).split())}") from None
        with np.load(run / trajectory_name(scenario), allow_pickle=False) as data:
            if "site_pos" in data and data["site_pos"].shape == model.site_pos.shape:
                model.site_pos[:] = data["site_pos"]  # written since #18: as simulated
            return Trajectory(model, data["time"], data["qpos"], data["xpos"], data["xquat"],
                              scenario)

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0])

    def sample(self, fps: float) -> np.ndarray:
        """Frame indices at `fps` frames per second of simulated time (real time)."""
        n = int(np.floor(self.duration * fps + 1e-9)) + 1
        wanted = self.time[0] + np.arange(n) / fps
        return np.clip(np.searchsorted(self.time, wanted - 1e-9), 0, len(self.time) - 1)
