"""Madzia whose distance weighs three times (experiment, not packaged): the packaged task
with the normalized distance multiplied by 3. A milder lever than `madzia_arrive.py`
against her commonest failure (seeds 2, 6, 9 of the report fail five attempts, 7.6-29 %
of the start distance short of the box): in the package, once the phase weighs the style
in, standing still 10 % short (distance 0.1, style near 0) beats arriving still walking
(style 0.3-0.5); at three times the weight those 10 % cost 0.3, as much as one and a half
style terms, while the style still ranks the motions over the box (where `madzia_arrive`,
selecting by distance alone until she arrived, ended upside down on the box).

    evaluation = 3 * normalized distance + phase * style     (style: the package's)
"""

from __future__ import annotations

import numpy as np

from emot.tasks import madzia
from emot.tasks.base import Context, Measures, Task

WEIGHT = 3.0  # the distance's weight against the style's five terms of 0.2 each


def score(m: Measures, context: Context) -> np.ndarray:
    return madzia.score(m, context) + (WEIGHT - 1.0) * m["distance"]


paper_success = madzia.paper_success

TASK = Task(name="madzia", character="madzia", measure=madzia.measure, score=score,
            success=madzia.success, senses=madzia.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=madzia.QUALITY)
