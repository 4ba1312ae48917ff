"""Reusable terms of a fitness, vectorized over simulations (arrays `[N, F, ...]` -> `[N]`).

Each is small and says exactly what it measures, so a task reads like its description.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from emot import quality

if TYPE_CHECKING:
    from emot.tasks.base import TaskTrace


def clamp(x: np.ndarray, lo: float = 0.0, hi: float = 1.0) -> np.ndarray:
    return np.clip(x, lo, hi)


def distance(a: np.ndarray, b: np.ndarray, horizontal: bool = True) -> np.ndarray:
    """Euclidean distance over the last axis (x, y only when `horizontal`)."""
    d = np.asarray(a) - np.asarray(b)
    if horizontal:
        d = d[..., :2]
    return np.sqrt(np.sum(d * d, axis=-1))


def normalized_distance(position: np.ndarray, target: np.ndarray, horizontal: bool = True
                        ) -> np.ndarray:
    """Final distance to the target divided by the initial distance.

    `position` is `[N, F, 3]`, `target` `[N, 3]`; 0 means on the target, 1 means no closer.
    """
    start = distance(position[:, 0], target, horizontal)
    end = distance(position[:, -1], target, horizontal)
    return end / np.maximum(start, 1e-9)


def contact_frames(contact: np.ndarray) -> np.ndarray:
    """Number of frames with contact, from a contact sensor `[N, F, k]` (data="found")."""
    return np.sum(np.asarray(contact).reshape(contact.shape[0], contact.shape[1], -1)[:, :, 0]
                  > 0, axis=1).astype(np.float64)


def collisions(contact: np.ndarray) -> np.ndarray:
    """Number of collisions: frames where the contact sensor goes from no contact to contact
    (a contact present at the start counts as one)."""
    found = np.asarray(contact).reshape(contact.shape[0], contact.shape[1], -1)[:, :, 0] > 0
    onsets = found[:, 1:] & ~found[:, :-1]
    return (onsets.sum(axis=1) + found[:, 0]).astype(np.float64)


def idleness(position: np.ndarray, target: np.ndarray, time: np.ndarray,
             speed: float = 0.05, near: float = 0.1) -> np.ndarray:
    """Fraction of frames spent idle away from the goal: the body moves slower than `speed`
    m/s (horizontally) while farther from the target than `near` times its initial distance.

    Standing still *at* the goal is not idleness (the velocity sum rewards it); stopping
    short of it, or waiting before setting off, is.
    """
    d = distance(position, np.asarray(target)[:, None, :])  # [N, F]
    t = np.asarray(time)
    moved = distance(position[:, 1:], position[:, :-1])
    v = np.zeros_like(d)
    v[:, 1:] = moved / np.maximum(np.diff(t), 1e-12)
    idle = (v < speed) & (d > near * d[:, :1])
    return idle.mean(axis=1)


def angle_sum(angles: np.ndarray) -> np.ndarray:
    """Mean |joint angle| (rad) at the final frame: 0 in the neutral pose (all angles 0)."""
    return np.mean(np.abs(angles[:, -1]), axis=-1)


def velocity_sum(speeds: np.ndarray, time: np.ndarray, window: float = 1.0,
                 linear: np.ndarray | None = None) -> np.ndarray:
    """Mean motion over the final `window` seconds: mean |joint speed| (rad/s), plus the
    body's linear speed (m/s) when `linear` `[N, F, 3]` is given. 0 means standing still."""
    time = np.asarray(time)
    last = time >= time[-1] - window + 1e-12
    motion = np.mean(np.abs(speeds[:, last]), axis=(1, 2))
    if linear is not None:
        motion = motion + np.mean(np.linalg.norm(linear[:, last], axis=-1), axis=1)
    return motion


def log_scale(x: np.ndarray, good: float, bad: float) -> np.ndarray:
    """0 at or below `good`, 1 at or above `bad`, linear in log(x) between: a bounded term
    that keeps a gradient over decades (a joint at 40 rad/s costs more than one at 1 rad/s,
    which a clamp to [0, 1] of the raw value would not tell apart)."""
    x = np.maximum(np.asarray(x, np.float64), good)
    return np.clip(np.log(x / good) / np.log(bad / good), 0.0, 1.0)


def motion_quality(trace: TaskTrace, ground: str = "ground") -> dict[str, np.ndarray]:
    """The measures of emot.quality for every simulation of a trace: tilt (degrees, at the
    end), still (rad/s), root_speed (m/s), chatter (1/s), penetration (m) and airborne share.

    Penetration and ground contact come from the contact sensor `ground` (between the
    character's subtree and the world, `data="found dist"`, `reduce="mindist"`), so the
    batch needs no collision pass of its own; `emot.quality.assess` finds the same values
    from a trajectory by collision detection (tested).
    """
    a = trace.anatomy
    linear, angular = trace.root_velocity()
    hinges = trace.field("qvel")[:, :, a.hinge_dofs]
    contact = trace.sensor(ground)  # [N, F, 2]: found, dist
    return {
        "tilt": quality.tilt(trace.root_quat()[:, -1]),
        "still": quality.fastest(np.concatenate([hinges, angular], axis=2), trace.time),
        "root_speed": quality.fastest(np.linalg.norm(linear, axis=2, keepdims=True),
                                      trace.time),
        "chatter": quality.chatter(hinges, trace.time),
        "penetration": quality.penetration(np.minimum(contact[:, :, 1], 0.0)),
        "airborne": quality.airborne(contact[:, :, 0]),
    }
