"""Jumper on the round base with the distance sense, filtered motors and a metronome,
chatter priced from the first generation (experiment for #15, not packaged):
jumper_round_head_distance_filter_clock.py's task with one price more,

    evaluation = its evaluation + log_scale(chatter, 1/s, 4/s)

(jumper_round_head_distance_chatter.py's price: 0 at or under 1 fast reversal a second, a
whole target at 4 and over). Why: priced from the first generation without a clock, chatter
made every run stand (tuning seeds 103-104: the hops those runs could find were relays on a
joint's own angle, which jitter); with the clock a hop that does not jitter is one terminal
away, so the price may keep the hop and drop the jitter. Measures and success are the
packaged Jumper's (the score written again here: a task file is loaded on its own, and a
run's key hashes this file).
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target", "distance", "clock")


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    chatter = terms.log_scale(m["chatter"], 1.0, 4.0)
    return jumper.score(m, context) + (1.0 - context.phase) * struck + chatter


TASK = Task(name="jumper", character="jumper_round_distance_filter_clock.xml",
            measure=jumper.measure, score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
