"""`best.mp4` (or a GIF): the best motion rendered with MuJoCo's offscreen renderer.

Real time at `fps` frames per second; a camera that follows the character's root body (with
a little smoothing, so hops read as hops rather than as a shaking camera) from a fixed angle,
far enough to keep the target in view. Written with imageio (its ffmpeg plugin for mp4).
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.export.files import replacing
from emot.export.trajectory import Trajectory
from emot.sim.root import root_body


def _camera(model: mujoco.MjModel) -> mujoco.MjvCamera:
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.distance = max(2.5, 1.6 * float(model.stat.extent))
    cam.azimuth, cam.elevation = 120.0, -22.0
    return cam


def frames(traj: Trajectory, fps: float, width: int, height: int):
    """Rendered RGB frames `[H, W, 3]` uint8, one per video frame."""
    model = traj.model
    if width > model.vis.global_.offwidth or height > model.vis.global_.offheight:
        raise EmotError(f"{width}x{height} is larger than the model's offscreen buffer "
                        f"({model.vis.global_.offwidth}x{model.vis.global_.offheight}); "
                        "raise <visual><global offwidth=... offheight=...>")
    data = mujoco.MjData(model)
    cam = _camera(model)
    root = root_body(model)
    with mujoco.Renderer(model, height, width) as renderer:
        lookat = None
        for k in traj.sample(fps):
            data.qpos[:] = traj.qpos[k]
            mujoco.mj_forward(model, data)
            target = data.xpos[root].copy()
            target[2] = max(target[2], 0.25)
            lookat = target if lookat is None else lookat + 0.15 * (target - lookat)
            cam.lookat[:] = lookat
            renderer.update_scene(data, camera=cam)
            # Software rendering: shadows and reflections cost most of a frame's time.
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
            yield renderer.render()


def write(run: Path, path: Path | None = None, fps: float = 30.0, width: int = 640,
          height: int = 480, scenario: int = 0) -> Path:
    """Write `best.mp4` (or `path`; a .gif suffix writes a GIF) from a run folder, of the
    first scenario's motion or of `scenario`'s."""
    import imageio.v3 as iio

    run = Path(run)
    traj = Trajectory.load(run, scenario)
    path = Path(path or run / "best.mp4")
    images = np.stack(list(frames(traj, fps, width, height)))
    with replacing(path) as tmp:
        if path.suffix.lower() == ".gif":
            iio.imwrite(tmp, images, extension=".gif", duration=1000.0 / fps, loop=0)
        else:
            iio.imwrite(tmp, images, extension=path.suffix or ".mp4", fps=fps,
                        codec="libx264", macro_block_size=16)
    return path
