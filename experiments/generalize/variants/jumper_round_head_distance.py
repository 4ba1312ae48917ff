"""Jumper on the round base that senses its distance to the target, a head strike priced
from the first generation (experiment for #15, not packaged): jumper_round_head.py's task
on jumper_round_distance.xml, with one sense more, `distance` (a force-free tendon's length
from the base's underside to the target marker).

The one evolved stop that carries to held-out targets (jumper_round_head.py, tuning seed
101) is a latch against the knee's limit that holds only while the target lies just behind
the lamp (knee_reading.py): it has no margin. A stop that holds on both sides of the target
needs the distance under a radius; from the packaged terminals that is the norm of the
target's coordinates, about eleven nodes (gate_probe.py's gate), a third of a head-10 gene.
With the distance as a terminal, `ifneg(distance - r, 0, command)` is four and
`distance * command` one. Score, measures and success are jumper_round_head.py's (its
score written again here: a task file is loaded on its own, and a run's key hashes this
file, not what it would import):

    evaluation = packaged evaluation + (1 - phase) * [the head hit anything]
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target", "distance")


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    return jumper.score(m, context) + (1.0 - context.phase) * struck


TASK = Task(name="jumper", character="jumper_round_distance.xml", measure=jumper.measure,
            score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
