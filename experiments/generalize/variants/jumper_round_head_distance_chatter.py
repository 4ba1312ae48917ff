"""Jumper on the round base that senses its distance to the target, a head strike and
chatter priced from the first generation (experiment for #15, not packaged):
jumper_round_head_distance.py's task, with one price more,

    evaluation = jumper_round_head_distance evaluation + log_scale(chatter, 1/s, 4/s)

The one gated run that arrives on all its training targets (pinned_bearing.py --gate 0.04
--head 15, tuning seed 103) fails every one on chatter alone: its knee's command flips sign
from one frame to the next. The packaged score weighs chatter by the phase at a fifth of
the style (at most 0.2 at the last generation); here it costs up to a whole target from
generation 1 (0 at or under 1 fast reversal a second, 1 at 4 and over; the success bound
is 2), so that a jittering gait does not win the first generations. Measures and success
are the packaged Jumper's (the score of jumper_round_head_distance.py written again here:
a task file is loaded on its own, and a run's key hashes this file).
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


TASK = Task(name="jumper", character="jumper_round_distance.xml", measure=jumper.measure,
            score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
