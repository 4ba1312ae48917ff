"""Jumper on the round base that senses its distance to the target, a head strike priced
from the first generation and a calm arrival paid for (experiment for #15, not packaged):
jumper_round_head_distance.py's task, with one price more, on each target,

    evaluation = jumper_round_head_distance evaluation
                 + 0.2 · (1 − [distance <= 5 %] · (1 − log_scale(chatter, 1/s, 4/s)))

0.2 on every target not reached, 0 on one reached calmly (at or under 1 fast reversal a
second), between on one reached with chatter (0.2 at 4 a second and over). A price on
chatter at every target, from the first generation or growing with it, stood every gated
run it was tried on: it changes which individuals are kept long before any arrives. This
one is the same 0.2 for every target until a lamp ends within the success bound (a
constant, which leaves the tournaments' choices as they were up to rounding), so a run
follows the packaged run's path until its first arrival, and from then on pays for
arriving calmly, never more for arriving with chatter than for not arriving. Measures
and success are the packaged Jumper's (the score of jumper_round_head_distance.py written
again here: a task file is loaded on its own, and a run's key hashes this file).
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target", "distance")
PRICE = 0.2  # a style term's weight in the packaged score at the last generation


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    arrived = (np.asarray(m["distance"]) <= 0.05).astype(np.float64)
    calm = 1.0 - terms.log_scale(m["chatter"], 1.0, 4.0)
    return (jumper.score(m, context) + (1.0 - context.phase) * struck
            + PRICE * (1.0 - arrived * calm))


TASK = Task(name="jumper", character="jumper_round_distance.xml", measure=jumper.measure,
            score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
