"""Jumper on the round base with the distance sense, its motors' commands low-passed (30 ms),
a head strike and chatter priced from the first generation (experiment for #15, not
packaged): jumper_round_head_distance_filter30.py's task with
jumper_round_head_distance_chatter.py's price on chatter,

    evaluation = packaged evaluation + (1 - phase) * [the head hit anything]
                 + log_scale(chatter, 1/s, 4/s)

Why: a second stage at 30 ms (pinned_bearing.py --first-task, from a hop found at 20 ms)
arrives and stops within 5 % of every held-out target but fails half on chatter, which the
packaged score prices at most 0.2 at the last generation; here it costs up to a whole target
from the stage's first generation. Measures and success are the packaged Jumper's (the score
written again here: a task file is loaded on its own, and a run's key hashes this file).
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target", "distance")


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    chatter = terms.log_scale(m["chatter"], 1.0, 4.0)
    return jumper.score(m, context) + (1.0 - context.phase) * struck + chatter


TASK = Task(name="jumper", character="jumper_round_distance_filter30.xml",
            measure=jumper.measure, score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
