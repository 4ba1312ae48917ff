"""Jumper on the round base that senses its distance to the target and the distance it
started at, a head strike priced from the first generation (experiment for #15, not
packaged): jumper_round_head_distance.py's task on jumper_round_start_distance.xml, with one
sense more, `start_distance` (a force-free tendon's length from the start to the target
marker, constant through a motion).

The distance-terminal pilot's one controller animator-grade on held-out targets (tuning
seed 102) stops by a latch whose radius is absolute, about 0.1 m (the difference of two
joint limits, radius_reading.py), where the success bound is relative, 5 % of the start
distance (5-10 cm on the 1-2 m ring): seven of its thirteen failures latched inside 0.1 m
but outside their bound. With the start distance as a terminal the bound's own share is
three nodes, `distance / start_distance`, and a latch on it,
`ifneg(distance / start_distance - c, 0, command)`, seven nodes around the command: a latch
as precise on every target as the bound. Score, measures
and success are jumper_round_head.py's (its score written again here: a task file is loaded
on its own, and a run's key hashes this file, not what it would import):

    evaluation = packaged evaluation + (1 - phase) * [the head hit anything]
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target", "distance", "start_distance")


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    return jumper.score(m, context) + (1.0 - context.phase) * struck


TASK = Task(name="jumper", character="jumper_round_start_distance.xml",
            measure=jumper.measure, score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
