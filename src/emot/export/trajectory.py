"""A run's motion as the exporters read it: the model and the recorded frames."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from emot.errors import EmotError


@dataclass(frozen=True)
class Trajectory:
    model: mujoco.MjModel
    time: np.ndarray  # [F]
    qpos: np.ndarray  # [F, nq]
    xpos: np.ndarray  # [F, nbody, 3]
    xquat: np.ndarray  # [F, nbody, 4], w x y z

    @staticmethod
    def load(run: Path) -> Trajectory:
        run = Path(run)
        for name in ("model.xml", "trajectory.npz"):
            if not (run / name).exists():
                raise EmotError(f"{run}: no {name}; is this a finished run folder?")
        try:
            model = mujoco.MjModel.from_xml_path(str(run / "model.xml"))
        except ValueError as exc:
            raise EmotError(f"{run / 'model.xml'}: {' '.join(str(exc).split())}") from None
        with np.load(run / "trajectory.npz", allow_pickle=False) as data:
            return Trajectory(model, data["time"], data["qpos"], data["xpos"], data["xquat"])

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0])

    def sample(self, fps: float) -> np.ndarray:
        """Frame indices at `fps` frames per second of simulated time (real time)."""
        n = int(np.floor(self.duration * fps + 1e-9)) + 1
        wanted = self.time[0] + np.arange(n) / fps
        return np.clip(np.searchsorted(self.time, wanted - 1e-9), 0, len(self.time) - 1)
