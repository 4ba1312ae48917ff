"""`best.bvh`: the best motion as motion-capture data (skeleton from the body tree).

One BVH joint per body: OFFSET is the body's position in its parent's frame at rest, and the
rotation channels hold the body's full rotation relative to its parent each frame (so a body
defined with a rest rotation carries it in its channels). The root also has position
channels. MuJoCo's Z-up is turned to BVH's usual Y-up; lengths in metres, angles in degrees,
rotation order Z, X, Y. A joint placed away from its body's origin is drawn at the origin
(BVH joints only rotate).
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from emot.export.files import replacing
from emot.export.trajectory import Trajectory

# Z-up (MuJoCo) to Y-up: (x, y, z) -> (x, z, -y)
C = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def _mat(quat: np.ndarray) -> np.ndarray:
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, np.asarray(quat, np.float64))
    return m.reshape(3, 3)


def euler_zxy(r: np.ndarray) -> tuple[float, float, float]:
    """Angles (z, x, y) in degrees with r = Rz(z) Rx(x) Ry(y)."""
    x = np.arcsin(np.clip(r[2, 1], -1.0, 1.0))
    y = np.arctan2(-r[2, 0], r[2, 2])
    z = np.arctan2(-r[0, 1], r[1, 1])
    return tuple(float(np.degrees(v)) for v in (z, x, y))


def rotation_zxy(z: float, x: float, y: float) -> np.ndarray:
    """The inverse of `euler_zxy`."""
    a, b, c = np.radians([z, x, y])
    rz = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, np.cos(b), -np.sin(b)], [0, np.sin(b), np.cos(b)]])
    ry = np.array([[np.cos(c), 0, np.sin(c)], [0, 1, 0], [-np.sin(c), 0, np.cos(c)]])
    return rz @ rx @ ry


def _children(model: mujoco.MjModel) -> dict[int, list[int]]:
    kids: dict[int, list[int]] = {b: [] for b in range(model.nbody)}
    for b in range(1, model.nbody):
        kids[int(model.body_parentid[b])].append(b)
    return kids


def _name(model: mujoco.MjModel, b: int) -> str:
    return (model.body(b).name or f"body{b}").replace(" ", "_")


def _extents(model: mujoco.MjModel, g: int) -> np.ndarray:
    """Half extents of geom g along its own axes."""
    size, kind = model.geom_size[g], model.geom_type[g]
    if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        return np.full(3, size[0])
    if kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        return np.array([size[0], size[0], size[1] + size[0]])
    if kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return np.array([size[0], size[0], size[1]])
    if kind in (mujoco.mjtGeom.mjGEOM_BOX, mujoco.mjtGeom.mjGEOM_ELLIPSOID):
        return np.asarray(size[:3], np.float64)
    return np.full(3, model.geom_rbound[g])


def end_site(model: mujoco.MjModel, b: int) -> np.ndarray:
    """Where a leaf body's segment ends, in its frame: the point of its geoms' extents
    farthest from its origin (so a BVH viewer draws the last bone with its length)."""
    best = np.zeros(3)
    for g in np.flatnonzero(model.geom_bodyid == b):
        axes = _mat(model.geom_quat[g]) * _extents(model, g)  # columns: scaled axes
        for k in range(3):
            for sign in (1.0, -1.0):
                point = model.geom_pos[g] + sign * axes[:, k]
                if np.linalg.norm(point) > np.linalg.norm(best):
                    best = point
    return best


def build(traj: Trajectory, fps: float = 30.0, root: int | None = None) -> str:
    """The BVH text of the subtree rooted at `root` (default: the world's first child)."""
    model = traj.model
    kids = _children(model)
    root = kids[0][0] if root is None else root
    order: list[int] = []
    lines = ["HIERARCHY"]

    def joint(b: int, depth: int) -> None:
        pad = "  " * depth
        order.append(b)
        head = "ROOT" if b == root else "JOINT"
        offset = np.zeros(3) if b == root else C @ model.body_pos[b]
        channels = ("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
                    if b == root else "3 Zrotation Xrotation Yrotation")
        lines.extend([f"{pad}{head} {_name(model, b)}", f"{pad}{{",
                      f"{pad}  OFFSET {offset[0]:.6f} {offset[1]:.6f} {offset[2]:.6f}",
                      f"{pad}  CHANNELS {channels}"])
        for k in kids[b]:
            joint(k, depth + 1)
        if not kids[b]:
            end = C @ end_site(model, b)
            lines.extend([f"{pad}  End Site", f"{pad}  {{",
                          f"{pad}    OFFSET {end[0]:.6f} {end[1]:.6f} {end[2]:.6f}",
                          f"{pad}  }}"])
        lines.append(f"{pad}}}")

    joint(root, 0)
    frames = traj.sample(fps)
    lines += ["MOTION", f"Frames: {len(frames)}", f"Frame Time: {1.0 / fps:.6f}"]
    for k in frames:
        values: list[float] = []
        for b in order:
            r = _mat(traj.xquat[k, b])
            if b == root:
                values += list(C @ traj.xpos[k, b])
            else:
                r = _mat(traj.xquat[k, model.body_parentid[b]]).T @ r
            values += euler_zxy(C @ r @ C.T)
        lines.append(" ".join(f"{v:.6f}" for v in values))
    return "\n".join(lines) + "\n"


def write(run: Path, path: Path | None = None, fps: float = 30.0, scenario: int = 0) -> Path:
    run = Path(run)
    path = Path(path or run / "best.bvh")
    text = build(Trajectory.load(run, scenario), fps)
    with replacing(path) as tmp:
        tmp.write_text(text)
    return path
