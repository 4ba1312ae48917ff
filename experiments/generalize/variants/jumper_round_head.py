"""Jumper on the round base with the invariant senses, a head strike priced from the first
generation (experiment for #15, not packaged): jumper_round.py's task, whose packaged score
weights a head strike (style 1) by the phase, sqrt(generation / generations), so that it
costs nothing early.

Every run of the pinned round row (pinned_bearing.py, report seeds 1-10) that steers does
so with its head on the floor: the leg laid flat, the base levered along on its rim, the
head striking on every held-out target (RESULTS.md). Such a crawl wins the first
generations, when a head strike is free, and nothing later replaces it. Here a strike costs
a whole target at every generation:

    evaluation = packaged evaluation + (1 - phase) * [the head hit anything]

so the packaged price (phase * 1) and this one add up to 1 from generation 0 on; a motion
without a strike scores as packaged. Measures and success are the packaged Jumper's.
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target")


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    return jumper.score(m, context) + (1.0 - context.phase) * struck


TASK = Task(name="jumper", character="jumper_round.xml", measure=jumper.measure, score=score,
            success=jumper.success, senses=SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=jumper.QUALITY)
