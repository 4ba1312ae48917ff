"""The character's root body: one rule for every part that needs it.

The motion measures (its tilt, speed and subtree), the ring of targets (its start), the
start perturbations (its yaw) and the 3D player (its recorded path) all speak of "the root".
A model may hold fixed props beside the character (a box, a step), so the first body on the
world is not always the character's.
"""

from __future__ import annotations

import mujoco

_FREE = int(mujoco.mjtJoint.mjJNT_FREE)


def root_body(model: mujoco.MjModel) -> int:
    """The body of the first free joint (MuJoCo allows one only on a body of the world);
    for a character fixed in the world, the first body on the world whose subtree holds a
    joint (a jointless prop has none); for a model of props alone, the first body on the
    world (0 when there is none)."""
    free = [j for j in range(model.njnt) if model.jnt_type[j] == _FREE]
    if free:
        return int(model.jnt_bodyid[free[0]])
    top = _top_ancestors(model)
    on_world = [b for b in range(1, model.nbody) if model.body_parentid[b] == 0]
    jointed = {int(top[model.jnt_bodyid[j]]) for j in range(model.njnt)}
    return ([b for b in on_world if b in jointed] or on_world or [0])[0]


def _top_ancestors(model: mujoco.MjModel) -> list[int]:
    """Each body's ancestor among the world's children (itself for one of them; 0 for the
    world). MuJoCo numbers a parent before its children, so one pass suffices."""
    top = [0] * model.nbody
    for b in range(1, model.nbody):
        parent = int(model.body_parentid[b])
        top[b] = b if parent == 0 else top[parent]
    return top


def root_free_joint(model: mujoco.MjModel) -> int:
    """The root body's free joint, -1 when the root is fixed in the world."""
    body = root_body(model)
    free = [j for j in range(model.njnt)
            if model.jnt_type[j] == _FREE and model.jnt_bodyid[j] == body]
    return free[0] if free else -1
