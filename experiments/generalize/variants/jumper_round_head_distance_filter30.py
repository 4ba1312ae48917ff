"""Jumper on the round base with the distance sense, its motors' commands low-passed (30 ms),
a head strike priced from the first generation (experiment for #15, not packaged):
jumper_round_head_distance_filter.py's task on jumper_round_distance_filter30.xml, the
same first-order filter of the motors' command (a servo's bandwidth) at 30 ms, not 20 ms.
Senses, score, measures and success are jumper_round_head_distance.py's (its
score written again here: a task file is loaded on its own, and a run's key hashes this
file, not what it would import):

    evaluation = packaged evaluation + (1 - phase) * [the head hit anything]

Why: the filtered setting's controllers still fail most held-out targets on chatter (the
knees' relays); given 30 ms without evolving on it, its five tuning-seed controllers are
animator-grade on 17 held-out targets in all, not 4 (filter_probe.py --taus 0.03).
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target", "distance")


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    return jumper.score(m, context) + (1.0 - context.phase) * struck


TASK = Task(name="jumper", character="jumper_round_distance_filter30.xml",
            measure=jumper.measure, score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
