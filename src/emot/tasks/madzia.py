"""Madzia: go strictly over the box, walking, without the trunk touching the floor (EMOT §4.2).

    phase = sqrt(recent generation / max number of generations)
    style = 1                                                  if the trunk touched the floor
          = 0.2 (pose + velocity sum + chatter + sinking + hops)    otherwise
    evaluation = normalized distance + phase * style

The paper's fitness has two parts, "a measure of distance and a safety rule"; the style
term, weighted by the phase as in the Jumper's Pseudocode 3, reads its other words:
"keeping her equilibrium", "stands up over the box", and walking ("we set Madzia's mass and
strength of muscles very carefully so as to prevent it from jumping"). Each term in [0, 1]:
- normalized distance: horizontal distance from the trunk's centre to the box's centre at
  the end, / the initial one (the box may move: the paper's spider pushed it);
- safety: the trunk touched the floor in any frame (`trunk_floor` contact sensor);
- pose (equilibrium, "stands up over the box"): the trunk's tilt at the end, 0 at 0°, 1 at
  60°; 1 as well if the trunk rests on the box (touches it in the last second: lying on
  the box is not standing over it);
- velocity sum (standing, not still walking): the fastest joint (and the trunk's rotation)
  over the last second, log scale from 0.05 rad/s (0) to 20 rad/s (1), with the trunk's
  speed (m/s) on the same scale;
- chatter and sinking: fast reversals per second of the worst joint (log scale, 0 at 1/s,
  1 at 4/s) and the deepest sinking into the floor (0 at 5 mm, 1 at 2 cm), as the Jumper's;
- hops (walking): the share of frames with all four feet off the ground (log scale, 0 at
  2.5 %, 1 at 20 %).

Success (animator-grade): the trunk over the box (within 5 % of the start distance), tilted
at most 30°, never touching the floor, not resting on the box (no trunk-box contact in the
last second), every joint slower than 0.05 rad/s and the trunk
slower than 0.05 m/s over the last second, fewer than 2 fast reversals per second, never
deeper than 1 cm into the floor, and all four feet off the ground together in under 5 % of
the frames. `paper_success` keeps the old notion (within 5 %, the trunk never touched).
"""

from __future__ import annotations

import numpy as np

from emot.quality import Thresholds, last_window
from emot.tasks import terms
from emot.tasks.base import Context, Measures, Task, TaskTrace

QUALITY = Thresholds(tilt=30.0, still=0.05, root_speed=0.05, chatter=2.0, penetration=0.01,
                     airborne=0.05)


def measure(trace: TaskTrace) -> Measures:
    trunk = trace.sensor("trunk_pos")
    box = trace.free_body_position("box")
    start = terms.distance(trunk[:, 0], box[:, 0])
    end = terms.distance(trunk[:, -1], box[:, -1])
    return {
        "distance": end / np.maximum(start, 1e-9),
        "trunk_touches": terms.contact_frames(trace.sensor("trunk_floor")),
        "trunk_on_box": terms.contact_frames(
            trace.sensor("trunk_box")[:, last_window(trace.time)]),
        **terms.motion_quality(trace),
    }


def score(m: Measures, context: Context) -> np.ndarray:
    clamp, log_scale = terms.clamp, terms.log_scale
    velocity = log_scale(np.maximum(m["still"], m["root_speed"]), 0.05, 20.0)
    chatter = log_scale(m["chatter"], 1.0, 4.0)
    sinking = log_scale(m["penetration"], 0.005, 0.02)
    hops = log_scale(m["airborne"], 0.025, 0.2)
    style = np.where(m["trunk_touches"] > 0, 1.0,
                     0.2 * (np.maximum(clamp(m["tilt"] / 60.0), m["trunk_on_box"] > 0)
                            + velocity + chatter + sinking + hops))
    return m["distance"] + context.phase * style


def success(m: Measures) -> np.ndarray:
    """Animator-grade: over the box, upright, standing still on her legs, walking, never on
    the trunk."""
    ok = (m["distance"] <= 0.05) & (m["trunk_touches"] == 0) & (m["trunk_on_box"] == 0)
    for passed in QUALITY.judge(m).values():
        if passed is not None:
            ok = ok & passed
    return ok


def paper_success(m: Measures) -> np.ndarray:
    """The notion used before motion quality: within 5 %, the trunk never touched."""
    return (m["distance"] <= 0.05) & (m["trunk_touches"] == 0)


# every sensor but the contacts, as before the ground sensor was added
SENSES = ("leg1_yaw", "leg1_pitch", "leg1_knee", "leg2_yaw", "leg2_pitch", "leg2_knee",
          "leg3_yaw", "leg3_pitch", "leg3_knee", "leg4_yaw", "leg4_pitch", "leg4_knee",
          "trunk_pos", "trunk_vel", "box", "trunk_floor")

TASK = Task(name="madzia", character="madzia", measure=measure, score=score,
            success=success, senses=SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=QUALITY)
