"""Jumper: relocate to the target and stand still there (EMOT §4.1, Pseudocode 3).

    normalized distance = distance / initial distance
    phase = sqrt(recent generation / max number of generations)
    style = 1                                            if the head hit the scene
          = 0.33 clamp(timing) + 0.33 clamp(angle sum) + 0.33 clamp(velocity sum)  otherwise
    evaluation = normalized distance + phase * style

The paper leaves three words informal; here they mean (see emot.tasks.terms):
- distance: horizontal distance from the centre of the base to the target at the end;
- timing ("do not be inactive", "a penalty for too long idleness"): the fraction of frames
  in which the base moves slower than 5 cm/s while still farther from the target than 10 %
  of the initial distance (standing still at the goal is what the velocity sum rewards, so
  it is not idleness);
- sum of angles ("initially sum of angles is equal to zero"): mean |joint angle| in rad at
  the end (the start pose is the neutral pose, all angles 0);
- sum of velocities ("stop after achieving the goal"): over the last second, mean |joint
  speed| (rad/s) plus the base's mean speed (m/s).
A head collision is any frame in which the `head_hit` contact sensor (head against the
floor or a wall) finds a contact.

Senses: the paper's terminal set (Table 2): time, the joint angles k0..k3, the coordinates
and velocity of the base, and the target's coordinates (seen from the bearing). The model's
other sensors (joint speeds, the base's up axis, the head contact) are read by the fitness
only. Measured (benchmarks/RESULTS.md, "Jumper success"): every sensor and timing as
idleness before the first move, 2 of 9 seeds; the paper's senses, 3 of 6; this task, 3 of 6
with half of the random head symbols functions, 5 of 6 with three quarters (the default);
the paper reports 10 of 10.
"""

from __future__ import annotations

import numpy as np

from emot.tasks import terms
from emot.tasks.base import Context, Measures, Task, TaskTrace


def measure(trace: TaskTrace) -> Measures:
    base = trace.sensor("base_pos")
    return {
        "distance": terms.normalized_distance(base, trace.site_position("target")),
        "head_hits": terms.collisions(trace.sensor("head_hit")),
        "timing": terms.idleness(base, trace.site_position("target"), trace.time),
        "angle_sum": terms.angle_sum(trace.joint_angles()),
        "velocity_sum": terms.velocity_sum(trace.joint_speeds(), trace.time,
                                           linear=trace.sensor("base_vel")),
    }


def score(m: Measures, context: Context) -> np.ndarray:
    clamp = terms.clamp
    style = np.where(m["head_hits"] > 0, 1.0,
                     0.33 * clamp(m["timing"]) + 0.33 * clamp(m["angle_sum"])
                     + 0.33 * clamp(m["velocity_sum"]))
    return m["distance"] + context.phase * style


def success(m: Measures) -> np.ndarray:
    """Within 10 % of the initial distance and the head never hit anything."""
    return (m["distance"] <= 0.10) & (m["head_hits"] == 0)


SENSES = ("k0", "k1", "k2", "k3", "base_pos", "base_vel", "target")

TASK = Task(name="jumper", character="jumper", measure=measure, score=score,
            success=success, senses=SENSES, description=__doc__.splitlines()[0])
