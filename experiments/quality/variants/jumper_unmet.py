"""Jumper, fitness v6 (experiment, not packaged): v5 plus one more style term, the share of
the animator-grade criteria the motion misses (distance within 5 %, tilt, stillness, root
speed, chatter, sinking), so selection tells apart motions that pass more of them; six
terms × 1/6 keep style within [0, 1] (Pseudocode 3's clamp; a head hit stays the worst)."""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task


def unmet(m: Measures) -> np.ndarray:
    checks = [np.asarray(m["distance"]) <= 0.05]
    checks += [p for p in jumper.QUALITY.judge(m).values() if p is not None]
    return 1.0 - np.mean(np.array(checks, dtype=np.float64), axis=0)


def score(m: Measures, context: Context) -> np.ndarray:
    clamp, log_scale = terms.clamp, terms.log_scale
    velocity = log_scale(np.maximum(m["still"], m["root_speed"]), 0.05, 20.0)
    chatter = log_scale(m["chatter"], 1.0, 4.0)
    sinking = log_scale(m["penetration"], 0.005, 0.02)
    style = np.where(m["head_hits"] > 0, 1.0,
                     (clamp(m["timing"]) + clamp(m["angle_sum"]) + velocity + chatter
                      + sinking + unmet(m)) / 6.0)
    return m["distance"] + context.phase * style


TASK = Task(name="jumper", character="jumper", measure=jumper.measure, score=score,
            success=jumper.success, senses=jumper.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=jumper.QUALITY)
