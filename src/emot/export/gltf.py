"""`best.glb`: the best motion as glTF 2.0 binary, for Blender and any glTF viewer.

One node per body (its geoms as child mesh nodes, posed in the body frame), translation and
rotation animation channels sampled from the trajectory's world poses, static geometry (floor,
walls) and visible sites (the target) under the world node. MuJoCo is Z-up and glTF Y-up: a
root node turns the scene by -90 degrees about x. The rest pose is the first frame.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from emot.export.files import replacing
from emot.export.geometry import Shape, mesh, shapes, sites
from emot.export.trajectory import Trajectory, scenario_count

Z_UP_TO_Y_UP = [-np.sqrt(0.5), 0.0, 0.0, np.sqrt(0.5)]  # glTF quaternion: x, y, z, w


def _xyzw(wxyz) -> list[float]:
    w, x, y, z = (float(v) for v in wxyz)
    return [x, y, z, w]


class _Builder:
    """Accumulates one binary buffer, its views and accessors."""

    def __init__(self):
        import pygltflib as g

        self.g = g
        self.blob = bytearray()
        self.gltf = g.GLTF2(asset=g.Asset(generator="emot", version="2.0"), scene=0)

    def accessor(self, array: np.ndarray, kind: str, target: int | None = None,
                 minmax: bool = False) -> int:
        g = self.g
        data = np.ascontiguousarray(array)
        while len(self.blob) % 4:
            self.blob.append(0)
        offset = len(self.blob)
        self.blob += data.tobytes()
        view = g.BufferView(buffer=0, byteOffset=offset, byteLength=data.nbytes)
        if target is not None:
            view.target = target
        self.gltf.bufferViews.append(view)
        ctype = g.UNSIGNED_INT if data.dtype == np.uint32 else g.FLOAT
        acc = g.Accessor(bufferView=len(self.gltf.bufferViews) - 1, componentType=ctype,
                         count=int(data.shape[0]), type=kind)
        if minmax:
            flat = data.reshape(data.shape[0], -1)
            acc.min = [float(v) for v in flat.min(axis=0)]
            acc.max = [float(v) for v in flat.max(axis=0)]
        self.gltf.accessors.append(acc)
        return len(self.gltf.accessors) - 1

    def material(self, rgba) -> int:
        g = self.g
        pbr = g.PbrMetallicRoughness(baseColorFactor=[float(c) for c in rgba],
                                     metallicFactor=0.0, roughnessFactor=0.8)
        mat = g.Material(pbrMetallicRoughness=pbr, doubleSided=True,
                         alphaMode="BLEND" if rgba[3] < 1 else "OPAQUE")
        self.gltf.materials.append(mat)
        return len(self.gltf.materials) - 1

    def shape_node(self, shape: Shape) -> int:
        g = self.g
        pos, nor, tri = mesh(shape)
        prim = g.Primitive(
            attributes=g.Attributes(
                POSITION=self.accessor(pos.astype(np.float32), "VEC3", g.ARRAY_BUFFER, True),
                NORMAL=self.accessor(nor.astype(np.float32), "VEC3", g.ARRAY_BUFFER)),
            indices=self.accessor(tri.reshape(-1).astype(np.uint32), "SCALAR",
                                  g.ELEMENT_ARRAY_BUFFER),
            material=self.material(shape.rgba))
        self.gltf.meshes.append(g.Mesh(name=shape.name, primitives=[prim]))
        node = g.Node(name=shape.name, mesh=len(self.gltf.meshes) - 1,
                      translation=list(shape.pos), rotation=_xyzw(shape.quat))
        return self.add_node(node)

    def add_node(self, node) -> int:
        self.gltf.nodes.append(node)
        return len(self.gltf.nodes) - 1


def build(traj: Trajectory | list[Trajectory], fps: float = 50.0):
    """A pygltflib GLTF2 of the trajectory (call `.save_binary` or `.to_json`); given one
    trajectory per scenario, one animation each ("scenario K"), which also moves the sites
    (e.g. the target) to where that scenario put them."""
    trajs = traj if isinstance(traj, list) else [traj]
    b = _Builder()
    g = b.g
    model = trajs[0].model
    children = {i: [] for i in range(model.nbody)}
    for shape in shapes(model):
        children[shape.body].append(b.shape_node(shape))
    site_nodes = {}
    for shape in sites(model):
        site_nodes[shape.name] = b.shape_node(shape)
        children[shape.body].append(site_nodes[shape.name])
    root_children = list(children[0])
    body_nodes = {}
    for body in range(1, model.nbody):
        pos, quat = trajs[0].xpos[0, body], trajs[0].xquat[0, body]
        body_nodes[body] = b.add_node(g.Node(name=model.body(body).name or f"body{body}",
                                             children=children[body],
                                             translation=list(map(float, pos)),
                                             rotation=_xyzw(quat)))
        root_children.append(body_nodes[body])
    root = b.add_node(g.Node(name="world (Z-up)", rotation=Z_UP_TO_Y_UP,
                             children=root_children))
    b.gltf.scenes.append(g.Scene(name=model.names.split(b"\0")[0].decode() or "emot",
                                 nodes=[root]))
    for k, t in enumerate(trajs):
        name = "best" if len(trajs) == 1 else f"scenario {k}"
        moved = {} if len(trajs) == 1 else {n: site_nodes[n] for n in site_nodes}
        b.gltf.animations.append(_animation(b, t, fps, body_nodes, moved, name))
    b.gltf.buffers.append(g.Buffer(byteLength=len(b.blob)))
    b.gltf.set_binary_blob(bytes(b.blob))
    return b.gltf


def _animation(b: _Builder, traj: Trajectory, fps: float, body_nodes: dict[int, int],
               site_nodes: dict[str, int], name: str):
    """Every body's world pose over time, and each site in `site_nodes` held where this
    trajectory's model puts it."""
    g = b.g
    frames = traj.sample(fps)
    times = (traj.time[frames] - traj.time[frames[0]]).astype(np.float32)
    time_acc = b.accessor(times, "SCALAR", minmax=True)
    channels, samplers = [], []

    def channel(node: int, path: str, values: np.ndarray, kind: str, inputs: int) -> None:
        samplers.append(g.AnimationSampler(input=inputs, interpolation="LINEAR",
                                           output=b.accessor(values.astype(np.float32), kind)))
        channels.append(g.AnimationChannel(sampler=len(samplers) - 1,
                                           target=g.AnimationChannelTarget(node=node,
                                                                           path=path)))

    for body, node in body_nodes.items():
        channel(node, "translation", traj.xpos[frames, body], "VEC3", time_acc)
        channel(node, "rotation", traj.xquat[frames, body][:, [1, 2, 3, 0]], "VEC4", time_acc)
    if site_nodes:
        ends = b.accessor(times[[0, -1]], "SCALAR", minmax=True)
        where = {sh.name: sh.pos for sh in sites(traj.model)}
        for site, node in site_nodes.items():
            channel(node, "translation", np.array([where[site]] * 2), "VEC3", ends)
    return g.Animation(name=name, channels=channels, samplers=samplers)


def write(run: Path, path: Path | None = None, fps: float = 50.0) -> Path:
    """Write `best.glb` (or `path`) from a run folder: one animation per scenario."""
    run = Path(run)
    trajs = [Trajectory.load(run, k) for k in range(scenario_count(run))]
    path = Path(path or run / "best.glb")
    gltf = build(trajs, fps)
    with replacing(path) as tmp:
        gltf.save_binary(str(tmp))
    return path
