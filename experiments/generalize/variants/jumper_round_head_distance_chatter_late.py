"""Jumper on the round base that senses its distance to the target, a head strike priced
from the first generation and chatter priced late (experiment for #15, not packaged):
jumper_round_head_distance.py's task, with one price more, growing with the generation,

    evaluation = jumper_round_head_distance evaluation + phase² · log_scale(chatter, 1/s, 4/s)

phase² = p / P, the generation's share of the run (EMOT eq. (5)'s phase is its square root).
Priced from generation 1 (jumper_round_head_distance_chatter.py), chatter stops the gated
runs' hops before they steer: both tuning runs stood. The packaged score weighs chatter at
0.2 · phase (at most 0.2); here it costs 2 % of a whole target at generation 1 of 50, half
of one at generation 25 and a whole one at the last, so that a hop is found while jitter is
cheap and its jitter priced once it steers. Measures and success are the packaged Jumper's
(the score of jumper_round_head_distance.py written again here: a task file is loaded on
its own, and a run's key hashes this file).
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target", "distance")


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    chatter = context.phase ** 2 * terms.log_scale(m["chatter"], 1.0, 4.0)
    return jumper.score(m, context) + (1.0 - context.phase) * struck + chatter


TASK = Task(name="jumper", character="jumper_round_distance.xml", measure=jumper.measure,
            score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
