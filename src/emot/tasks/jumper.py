"""Jumper: relocate to the target and stand still there (EMOT §4.1, Pseudocode 3).

    normalized distance = distance / initial distance
    phase = sqrt(recent generation / max number of generations)
    style = 1                                                  if the head hit the scene
          = 0.2 (timing + angle sum + velocity sum + chatter + sinking)   otherwise
    evaluation = normalized distance + phase * style

Every style term lies in [0, 1] (the paper's clamp). The paper leaves its words informal;
here they mean (emot.tasks.terms, emot.quality):
- distance: horizontal distance from the centre of the base to the target at the end;
- timing ("do not be inactive", "a penalty for too long idleness"): the fraction of frames
  in which the base moves slower than 5 cm/s while still farther from the target than 5 %
  of the initial distance (standing still at the goal, within the success radius, is not
  idleness; standing at 8 % is);
- sum of angles ("initially sum of angles is equal to zero", "a neutral position at the
  simulation's end"): at the end, the mean |joint angle| (rad) plus the base's tilt (rad):
  the neutral pose is the start pose, base flat on the floor;
- sum of velocities ("stop after achieving the goal"): the fastest joint over the last
  second, every joint including the bearing and the base's own rotation, on a log scale
  from 0.05 rad/s (0: still) to 20 rad/s (1), so that slower is better at every speed;
- chatter and sinking (the paper's "surprisingly natural movement", "remained stable"):
  fast reversals per second of the worst joint (log scale, 0 at 1/s, 1 at 4/s) and the
  deepest sinking into the floor (log scale, 0 at 5 mm, 1 at 2 cm): narrow windows around
  the success thresholds (2/s, 1 cm), where selection has to tell motions apart.
A head collision is any frame in which the `head_hit` contact sensor (head against the
floor or a wall) finds a contact.

Success (animator-grade, DESIGN.md "Motion quality"): within 5 % of the start distance, the
base tilted at most 20°, every joint slower than 0.05 rad/s and the base slower than
0.05 m/s over the last second, fewer than 2 fast reversals per second on every joint, never
deeper than 1 cm into the floor, and the head never hit anything. `paper_success` keeps the
old notion (within 10 %, no head hit) for comparison.

Senses: the paper's terminal set (Table 2): time, the joint angles k0..k3, the coordinates
and velocity of the base, and the target's coordinates (seen from the bearing). The model's
other sensors (joint speeds, the base's up axis, contacts) are read by the fitness only.
"""

from __future__ import annotations

import numpy as np

from emot.quality import Thresholds
from emot.tasks import terms
from emot.tasks.base import Context, Measures, Task, TaskTrace

QUALITY = Thresholds(tilt=20.0, still=0.05, root_speed=0.05, chatter=2.0, penetration=0.01)


def measure(trace: TaskTrace) -> Measures:
    base = trace.sensor("base_pos")
    quality = terms.motion_quality(trace)
    return {
        "distance": terms.normalized_distance(base, trace.site_position("target")),
        "head_hits": terms.collisions(trace.sensor("head_hit")),
        "timing": terms.idleness(base, trace.site_position("target"), trace.time, near=0.05),
        "angle_sum": terms.angle_sum(trace.joint_angles()) + np.radians(quality["tilt"]),
        **quality,
    }


def score(m: Measures, context: Context) -> np.ndarray:
    clamp, log_scale = terms.clamp, terms.log_scale
    velocity = log_scale(np.maximum(m["still"], m["root_speed"]), 0.05, 20.0)
    chatter = log_scale(m["chatter"], 1.0, 4.0)
    sinking = log_scale(m["penetration"], 0.005, 0.02)
    style = np.where(m["head_hits"] > 0, 1.0,
                     0.2 * (clamp(m["timing"]) + clamp(m["angle_sum"]) + velocity + chatter
                            + sinking))
    return m["distance"] + context.phase * style


def success(m: Measures) -> np.ndarray:
    """Animator-grade: on the spot (5 %), upright, still, no chatter, no sinking, no hit."""
    ok = (m["distance"] <= 0.05) & (m["head_hits"] == 0)
    for passed in QUALITY.judge(m).values():
        if passed is not None:
            ok = ok & passed
    return ok


def paper_success(m: Measures) -> np.ndarray:
    """The notion used before motion quality: within 10 % and the head never hit."""
    return (m["distance"] <= 0.10) & (m["head_hits"] == 0)


SENSES = ("k0", "k1", "k2", "k3", "base_pos", "base_vel", "target")

TASK = Task(name="jumper", character="jumper", measure=measure, score=score,
            success=success, senses=SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=QUALITY)
