"""Jumper with the whole style from the first generation (experiment for #15, not
packaged): the packaged fitness with the phase at 1, for the second stage of a population
that already steers.

The packaged score weights the style (idleness, pose, the last second's motion, chatter,
sinking; 1 after a head hit) by the phase, sqrt(generation / generations), so that early
generations learn to move before they are judged on how. A population that steers already
(`--start-from`) has learnt to move; here it is judged on how from the start, for as many
generations again — the packaged fitness's last generation, held. The prices are the
packaged ones (a steering run's style costs it about a third of a target, not the two
targets of variants/jumper_landing.py). Measures and success are the packaged Jumper's.
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper
from emot.tasks.base import Context, Measures, Task


def score(m: Measures, context: Context) -> np.ndarray:
    return jumper.score(m, Context(1, 1))


TASK = Task(name="jumper", character="jumper", measure=jumper.measure, score=score,
            success=jumper.success, senses=jumper.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=jumper.QUALITY)
