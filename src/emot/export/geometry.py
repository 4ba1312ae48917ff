"""A model's visible geometry as plain data: what the glTF, the report and the BVH draw.

Every geom becomes a `Shape`: its body, MuJoCo type, size, pose in the body's frame and
colour. Triangle meshes for the primitive types (box, sphere, capsule, cylinder, ellipsoid,
plane) follow MuJoCo's size conventions (half extents, radius, half length along z).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from emot.errors import EmotError

PRIMITIVES = {
    int(mujoco.mjtGeom.mjGEOM_PLANE): "plane",
    int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
    int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule",
    int(mujoco.mjtGeom.mjGEOM_ELLIPSOID): "ellipsoid",
    int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder",
    int(mujoco.mjtGeom.mjGEOM_BOX): "box",
}


@dataclass(frozen=True)
class Shape:
    name: str
    body: int
    kind: str  # a key of PRIMITIVES' values
    size: tuple[float, float, float]
    pos: tuple[float, float, float]  # in the body frame
    quat: tuple[float, float, float, float]  # w, x, y, z, in the body frame
    rgba: tuple[float, float, float, float]


def shapes(model: mujoco.MjModel, plane_extent: float = 6.0) -> list[Shape]:
    """The visible primitive geoms (group < 3, alpha > 0) of a model; meshes are skipped."""
    out = []
    for g in range(model.ngeom):
        kind = PRIMITIVES.get(int(model.geom_type[g]))
        rgba = model.geom_rgba[g].copy()
        mat = model.geom_matid[g]
        if mat >= 0:
            rgba = model.mat_rgba[mat].copy()
            if (model.mat_texid[mat] >= 0).any():  # a texture is not exported: a mid grey
                rgba[:3] = 0.72
        if kind is None or model.geom_group[g] >= 3 or rgba[3] <= 0:
            continue
        size = model.geom_size[g].copy()
        if kind == "plane":
            size[:2] = [s if s > 0 else plane_extent for s in size[:2]]
        out.append(Shape(model.geom(g).name or f"geom{g}", int(model.geom_bodyid[g]), kind,
                         tuple(map(float, size)), tuple(map(float, model.geom_pos[g])),
                         tuple(map(float, model.geom_quat[g])), tuple(map(float, rgba))))
    return out


def sites(model: mujoco.MjModel) -> list[Shape]:
    """Visible sites of primitive type (e.g. the target), drawn like geoms."""
    out = []
    for s in range(model.nsite):
        kind = PRIMITIVES.get(int(model.site_type[s]))
        if kind is None or model.site_group[s] >= 3 or model.site_rgba[s][3] <= 0:
            continue
        out.append(Shape(model.site(s).name or f"site{s}", int(model.site_bodyid[s]), kind,
                         tuple(map(float, model.site_size[s])),
                         tuple(map(float, model.site_pos[s])),
                         tuple(map(float, model.site_quat[s])),
                         tuple(map(float, model.site_rgba[s]))))
    return out


def _sphere_grid(n_lat: int, n_lon: int) -> tuple[np.ndarray, np.ndarray]:
    """Unit-sphere vertices (with normals equal to positions) and triangle indices."""
    theta = np.linspace(0, np.pi, n_lat + 1)
    phi = np.linspace(0, 2 * np.pi, n_lon + 1)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    v = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1)
    return v.reshape(-1, 3), _grid_faces(n_lat, n_lon)


def _grid_faces(rows: int, cols: int) -> np.ndarray:
    faces = []
    w = cols + 1
    for i in range(rows):
        for j in range(cols):
            a, b = i * w + j, i * w + j + 1
            c, d = (i + 1) * w + j, (i + 1) * w + j + 1
            faces += [(a, c, b), (b, c, d)]
    return np.array(faces, dtype=np.uint32)


def mesh(shape: Shape, segments: int = 24) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions `[V, 3]`, normals `[V, 3]` and triangles `[T, 3]` in the geom's own frame."""
    sx, sy, sz = shape.size
    if shape.kind in ("sphere", "ellipsoid"):
        v, f = _sphere_grid(segments // 2, segments)
        radii = np.array([sx, sx, sx] if shape.kind == "sphere" else [sx, sy, sz])
        n = v / radii
        return v * radii, n / np.linalg.norm(n, axis=1, keepdims=True), f
    if shape.kind == "capsule":
        v, f = _sphere_grid(segments // 2, segments)
        pos = v * sx
        pos[:, 2] += np.where(v[:, 2] >= 0, sy, -sy)  # split the sphere along the axis
        return pos, v.copy(), f
    if shape.kind == "cylinder":
        return _cylinder(sx, sy, segments)
    if shape.kind == "box":
        return _box(sx, sy, sz)
    if shape.kind == "plane":
        pos = np.array([[-sx, -sy, 0], [sx, -sy, 0], [sx, sy, 0], [-sx, sy, 0]], float)
        return pos, np.tile([0.0, 0.0, 1.0], (4, 1)), np.array([[0, 1, 2], [0, 2, 3]],
                                                                 np.uint32)
    raise EmotError(f"no mesh for geom type {shape.kind!r}")


def _box(sx: float, sy: float, sz: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    pos, nor, tri = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = np.zeros(3)
            n[axis] = sign
            u, w = [a for a in range(3) if a != axis]
            corners = []
            for cu, cw in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                c = np.zeros(3)
                c[axis], c[u], c[w] = sign, cu, cw
                corners.append(c * (sx, sy, sz))
            k = len(pos)
            pos += corners
            nor += [n] * 4
            a, b, c, d = k, k + 1, k + 2, k + 3
            # wind counter-clockwise seen from outside
            flip = np.dot(np.cross(corners[1] - corners[0], corners[2] - corners[0]), n) < 0
            tri += [(a, c, b), (a, d, c)] if flip else [(a, b, c), (a, c, d)]
    return np.array(pos), np.array(nor), np.array(tri, np.uint32)


def _cylinder(r: float, h: float, segments: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    ang = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    ring = np.stack([np.cos(ang), np.sin(ang), np.zeros_like(ang)], axis=1)
    pos = [ring * r + [0, 0, -h], ring * r + [0, 0, h]]
    nor = [ring, ring]
    tri = []
    for i in range(segments):
        j = (i + 1) % segments
        tri += [(i, j, segments + i), (j, segments + j, segments + i)]
    for z, sign in ((-h, -1.0), (h, 1.0)):  # caps with their own normals
        base = sum(len(p) for p in pos)
        pos.append(np.vstack([[0, 0, z], ring * r + [0, 0, z]]))
        nor.append(np.tile([0, 0, sign], (segments + 1, 1)))
        for i in range(segments):
            j = (i + 1) % segments
            a, b = base + 1 + i, base + 1 + j
            tri.append((base, a, b) if sign > 0 else (base, b, a))
    return np.vstack(pos), np.vstack(nor).astype(float), np.array(tri, np.uint32)
