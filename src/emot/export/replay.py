"""Re-simulate a run's best controller from `model.xml` and `best.json` alone.

The portable controller drives plain MuJoCo (`mj_step`, `mj_forward`), as anyone could
without emot's batch machinery; the frames it records must equal `trajectory.npz`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.export import controller
from emot.sim.plain_loop import plain_loop

MAX_BYTES = 4 * 2**30  # a replay's recorded frames (a 20 s run records about 20 MB)


def simulate(run: Path) -> dict[str, np.ndarray]:
    """time, qpos, qvel, xpos, xquat, sensordata `[F, ...]`, one frame every `frame_every`
    physics steps (as the run's trajectory.npz)."""
    run = Path(run)
    content = controller.read(run / "best.json")
    try:
        model = mujoco.MjModel.from_xml_path(str(run / content["model"]))
    except ValueError as exc:
        raise EmotError(f"{run / content['model']}: {' '.join(str(exc).split())}") from None
    ctl = controller.PortableController(content, model)
    steps = round(content["duration"] / content["timestep"])
    frames = steps // int(content.get("frame_every", 1)) + 1
    size = frames * (model.nq + model.nv + 7 * model.nbody + model.nsensordata) * 8
    if size > MAX_BYTES:
        raise EmotError(f"{run / 'best.json'}: duration {content['duration']:g} s would record "
                        f"{size / 2**30:.3g} GiB of frames; the limit is "
                        f"{MAX_BYTES / 2**30:g} GiB")
    return plain_loop(model, ctl.control, steps,
                      ("qpos", "qvel", "xpos", "xquat", "sensordata"),
                      int(content.get("frame_every", 1)), int(content["control_interval"]))


@dataclass(frozen=True)
class Outcome:
    same: bool  # the replay equals trajectory.npz, bit for bit
    message: str


def replay(run: Path, replace: bool = False) -> Outcome:
    """Re-simulate the controller file and compare with trajectory.npz. A difference is
    written beside it (replay.npz), never over it, unless `replace`."""
    run = Path(run)
    frames = simulate(run)
    old = run / "trajectory.npz"
    same, names, worst = False, None, None
    if old.exists():
        with np.load(old, allow_pickle=False) as prev:
            same = all(k in prev and prev[k].shape == v.shape and np.array_equal(prev[k], v)
                       for k, v in frames.items())
            names = prev.get("body_names")
            if "qpos" in prev and prev["qpos"].shape == frames["qpos"].shape:
                worst = float(np.max(np.abs(prev["qpos"] - frames["qpos"])))
    if names is None:
        model = mujoco.MjModel.from_xml_path(str(run / "model.xml"))
        names = np.array([model.body(i).name for i in range(model.nbody)])
    if same:
        return Outcome(True, "trajectory.npz reproduced exactly")
    target = old if replace or not old.exists() else run / "replay.npz"
    tmp = target.with_name(target.name + ".tmp")
    with open(tmp, "wb") as fh:
        np.savez(fh, **frames, body_names=names)
    tmp.replace(target)
    how = ("" if worst is None else f" (largest qpos difference {worst:.3g})")
    if target == old:
        return Outcome(False, f"trajectory.npz rewritten from the replay{how}")
    return Outcome(False, f"the replay differs from trajectory.npz{how}; it is in {target}; "
                          "--force replaces trajectory.npz and the artifacts with it")
