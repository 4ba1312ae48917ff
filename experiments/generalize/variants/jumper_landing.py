"""Jumper priced for everything the animator checks, from the first generation (experiment
for #15, not packaged): the second stage of a population that already steers.

Every steering controller found so far fails more than the stop: stopped on arrival by a
gate (gate_probe.py), it still sinks deeper than 1 cm on landing on most targets, or strikes
with its head. In the packaged fitness those cost little: the style is weighted by the
phase (small early), sinking is one fifth of it, and a spinning bearing costs 0.15 of a
target. Here, for a population that steers already (`--start-from`), the whole style counts
from the first generation (phase 1), and the last second's fastest motion and the deepest
sinking are charged a second time at full weight, each saturating at the animator-grade
limit's scale:

    still   = log scale of max(fastest joint, base speed) over the last second,
              0 at 0.05 rad/s, 1 at 2 rad/s
    sinking = log scale of the deepest sinking, 0 at 5 mm, 1 at 1 cm
    evaluation = normalized distance + style (phase 1) + still + sinking

A head hit already makes the style 1. Arriving gently and standing costs nothing more than
before; a scan that lands hard costs up to two targets' worth more. Measures and success
are the packaged Jumper's.
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task


def score(m: Measures, context: Context) -> np.ndarray:
    still = terms.log_scale(np.maximum(m["still"], m["root_speed"]), 0.05, 2.0)
    sinking = terms.log_scale(m["penetration"], 0.005, 0.01)
    return jumper.score(m, Context(1, 1)) + still + sinking


TASK = Task(name="jumper", character="jumper", measure=jumper.measure, score=score,
            success=jumper.success, senses=jumper.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=jumper.QUALITY)
