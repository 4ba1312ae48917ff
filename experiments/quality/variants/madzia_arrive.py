"""Madzia whose style counts only once she is over the box (experiment, not packaged): the
packaged task, with the style term held at 1 while the trunk is farther from the box than
the success radius (5 % of the start distance), as it is when the trunk touched the floor.
A lever against her commonest failure (seeds 1, 2, 4, 6, 10 of the report): she stops and
stands still 6-29 % of the start distance short of the box, because once the phase weighs
the style in, standing still anywhere is worth more than the last few centimetres. Gated,
standing still short of the box earns nothing, and selection is by distance alone until
she arrives (the paper's fitness for her is "a measure of distance and a safety rule").

    style = 1                    if the trunk touched the floor or is beyond 5 % of the box
          = the package's style  otherwise
"""

from __future__ import annotations

import numpy as np

from emot.tasks import madzia
from emot.tasks.base import Context, Measures, Task

ARRIVED = 0.05  # the success radius, a share of the start distance


def score(m: Measures, context: Context) -> np.ndarray:
    style = madzia.score(m, context) - m["distance"]  # phase * the package's style
    away = m["distance"] > ARRIVED
    return m["distance"] + np.where(away, context.phase, style)


paper_success = madzia.paper_success

TASK = Task(name="madzia", character="madzia", measure=madzia.measure, score=score,
            success=madzia.success, senses=madzia.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=madzia.QUALITY)
