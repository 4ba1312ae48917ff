"""Jumper rewarded for standing at the goal early (experiment, not packaged): the packaged
task, and a sixth style term, how little of the last 5 seconds it spent at rest on the
target. A lever against the commonest failure left (seeds 7, 9, 10 of the report; 102, 103,
106, 108 of the tuning seeds): runs that hop on the spot to the end. The package's velocity
term only looks at the last second, where every hopper is as bad as any other; here a lamp
that rests between hops is better than one that never does, so selection can lengthen the
pauses until it stops ("stop after achieving the goal" read as: the sooner, the better).

    restless = 1 - the share of frames in the last 5 s in which the base is within 5 % of
               the start distance from the target, every joint (and the base's rotation) is
               slower than 0.5 rad/s and the base slower than 5 cm/s
    style    = 1 if the head hit the scene, else the mean of the six terms (the five of the
               package and restless), each in [0, 1]
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task, TaskTrace

WINDOW = 5.0  # seconds before the end
SLOW, SLOW_BASE, NEAR = 0.5, 0.05, 0.05  # rad/s, m/s, share of the start distance


def restless(trace: TaskTrace) -> np.ndarray:
    a = trace.anatomy
    linear, angular = trace.root_velocity()
    hinges = trace.field("qvel")[:, :, a.hinge_dofs]
    fastest = np.abs(np.concatenate([hinges, angular], axis=2)).max(axis=2)
    base = trace.sensor("base_pos")
    to_target = np.linalg.norm((base - trace.site_position("target")[:, None])[..., :2],
                               axis=-1)
    near = to_target <= NEAR * to_target[:, :1]
    rest = (fastest < SLOW) & (np.linalg.norm(linear, axis=2) < SLOW_BASE) & near
    last = np.asarray(trace.time) >= trace.time[-1] - WINDOW + 1e-12
    return 1.0 - rest[:, last].mean(axis=1)


def measure(trace: TaskTrace) -> Measures:
    return {**jumper.measure(trace), "restless": restless(trace)}


def score(m: Measures, context: Context) -> np.ndarray:
    clamp, log_scale = terms.clamp, terms.log_scale
    velocity = log_scale(np.maximum(m["still"], m["root_speed"]), 0.05, 20.0)
    chatter = log_scale(m["chatter"], 1.0, 4.0)
    sinking = log_scale(m["penetration"], 0.005, 0.02)
    style = np.where(m["head_hits"] > 0, 1.0,
                     (clamp(m["timing"]) + clamp(m["angle_sum"]) + velocity + chatter
                      + sinking + m["restless"]) / 6.0)
    return m["distance"] + context.phase * style


paper_success = jumper.paper_success

TASK = Task(name="jumper", character="jumper", measure=measure, score=score,
            success=jumper.success, senses=jumper.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=jumper.QUALITY)
