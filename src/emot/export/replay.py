"""Re-simulate a run's best controller from `model.xml` and `best.json` alone.

The portable controller drives plain MuJoCo (`mj_step`, `mj_forward`), as anyone could
without emot's batch machinery; the frames it records must equal `trajectory.npz`.
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.run import controller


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
    data = mujoco.MjData(model)
    mujoco.mj_resetData(model, data)
    mujoco.mj_forward(model, data)
    fields = ("qpos", "qvel", "xpos", "xquat", "sensordata")
    frames = {f: [getattr(data, f).copy()] for f in fields}
    times = [data.time]
    steps = round(content["duration"] / content["timestep"])
    interval = int(content["control_interval"])
    every = int(content.get("frame_every", 1))
    for step in range(steps):
        if step % interval == 0:
            ctl.control(data)
        mujoco.mj_step(model, data)
        mujoco.mj_forward(model, data)
        if (step + 1) % every == 0:
            for f in fields:
                frames[f].append(getattr(data, f).copy())
            times.append(data.time)
    out = {f: np.array(v) for f, v in frames.items()}
    out["time"] = np.array(times)
    return out


def replay(run: Path) -> bool:
    """Rewrite trajectory.npz from the controller file; True if it matched the old one."""
    run = Path(run)
    frames = simulate(run)
    old = run / "trajectory.npz"
    same, names = False, None
    if old.exists():
        with np.load(old, allow_pickle=False) as prev:
            same = all(k in prev and prev[k].shape == v.shape and np.array_equal(prev[k], v)
                       for k, v in frames.items())
            names = prev.get("body_names")
    if names is None:
        model = mujoco.MjModel.from_xml_path(str(run / "model.xml"))
        names = np.array([model.body(i).name for i in range(model.nbody)])
    tmp = run / "trajectory.npz.tmp"
    with open(tmp, "wb") as fh:
        np.savez(fh, **frames, body_names=names)
    tmp.replace(old)
    return same
