"""Jumper with a steep stillness term (experiment for #15, not packaged): the packaged task
plus a second, steeper price on motion in the last second, so that a controller that
reaches its targets by scanning (the bearing turning at 3-12 rad/s to the end, every
steering run of the population-200 row) pays about what the scan buys.

In the packaged fitness the velocity sum is one fifth of the style, on a log scale from
0.05 to 20 rad/s: a bearing still turning at 5 rad/s costs 0.2 x 0.77 = 0.15 of a target,
while scanning brings the base from 100 % to 10-30 % of the start distance. Here the same
fastest-motion measure is charged again at full weight, saturating at 2 rad/s:

    still = log scale of max(fastest joint, base speed) over the last second,
            0 at 0.05 rad/s, 1 at 2 rad/s
    evaluation = normalized distance + phase * (style + still)

A scan that ends turning costs a whole phase; arriving and stopping costs nothing more
than before. Measures and success are the packaged Jumper's.
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task


def score(m: Measures, context: Context) -> np.ndarray:
    still = terms.log_scale(np.maximum(m["still"], m["root_speed"]), 0.05, 2.0)
    return jumper.score(m, context) + context.phase * still


TASK = Task(name="jumper", character="jumper", measure=jumper.measure, score=score,
            success=jumper.success, senses=jumper.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=jumper.QUALITY)
