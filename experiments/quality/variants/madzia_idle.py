"""Madzia with the Jumper's timing term (experiment, not packaged): the packaged task, and
in its style term Pseudocode 3's "a penalty for too long idleness" as well. A lever against
her commonest failure (seeds 1, 2, 3, 4, 6, 10 of the report): she stops and stands still
5-29 % of the start distance short of the box, because once the style term weighs in,
standing still is worth more than the last few centimetres.

    timing = the share of frames in which the trunk moves slower than 2 cm/s while farther
             from the box than 5 % of the start distance (terms.idleness; 2 cm/s, not the
             Jumper's 5: she needs only 5 cm/s on average to reach the box in 20 s)
    style  = 1 if the trunk touched the floor, else the mean of the six terms (the five of
             the package and timing), each in [0, 1]
"""

from __future__ import annotations

import numpy as np

from emot.tasks import madzia, terms
from emot.tasks.base import Context, Measures, Task, TaskTrace


def measure(trace: TaskTrace) -> Measures:
    box = trace.free_body_position("box")
    idle = terms.idleness(trace.sensor("trunk_pos"), box[:, -1], trace.time, speed=0.02,
                          near=0.05)
    return {**madzia.measure(trace), "timing": idle}


def score(m: Measures, context: Context) -> np.ndarray:
    clamp, log_scale = terms.clamp, terms.log_scale
    velocity = log_scale(np.maximum(m["still"], m["root_speed"]), 0.05, 20.0)
    chatter = log_scale(m["chatter"], 1.0, 4.0)
    sinking = log_scale(m["penetration"], 0.005, 0.02)
    hops = log_scale(m["airborne"], 0.025, 0.2)
    pose = np.maximum(clamp(m["tilt"] / 60.0), m["trunk_on_box"] > 0)
    style = np.where(m["trunk_touches"] > 0, 1.0,
                     (pose + velocity + chatter + sinking + hops + clamp(m["timing"])) / 6.0)
    return m["distance"] + context.phase * style


paper_success = madzia.paper_success  # the old notion, for the experiments' tables

TASK = Task(name="madzia", character="madzia", measure=measure, score=score,
            success=madzia.success, senses=madzia.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=madzia.QUALITY)
