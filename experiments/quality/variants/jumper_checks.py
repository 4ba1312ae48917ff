"""Jumper with the success checks in its style term (experiment, not packaged): the packaged
task, and a sixth style term, the share of the success checks the motion fails. A lever
against runs that end one check short (a joint creeping at 0.054-0.13 rad/s, sinking
1.1 cm): the package's terms are smooth and weigh a check just missed little (sinking at
1.1 cm against 0.9 cm is 0.03 of fitness, what 3 % of the distance costs); here each
check passed is worth 1/36 more at the end, so selection sees the line that success draws.

    checks = the share of failed checks among: distance <= 5 %, tilt, still, root speed,
             chatter, sinking (the package's success; a head hit is the safety rule)
    style  = 1 if the head hit the scene, else the mean of the six terms (the five of the
             package and checks), each in [0, 1]
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper, terms
from emot.tasks.base import Context, Measures, Task


def failed_checks(m: Measures) -> np.ndarray:
    checks = [m["distance"] <= 0.05]
    checks += [passed for passed in jumper.QUALITY.judge(m).values() if passed is not None]
    return 1.0 - np.mean(np.asarray(checks, np.float64), axis=0)


def score(m: Measures, context: Context) -> np.ndarray:
    clamp, log_scale = terms.clamp, terms.log_scale
    velocity = log_scale(np.maximum(m["still"], m["root_speed"]), 0.05, 20.0)
    chatter = log_scale(m["chatter"], 1.0, 4.0)
    sinking = log_scale(m["penetration"], 0.005, 0.02)
    style = np.where(m["head_hits"] > 0, 1.0,
                     (clamp(m["timing"]) + clamp(m["angle_sum"]) + velocity + chatter
                      + sinking + failed_checks(m)) / 6.0)
    return m["distance"] + context.phase * style


TASK = Task(name="jumper", character="jumper", measure=jumper.measure, score=score,
            success=jumper.success, senses=jumper.SENSES, description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=jumper.QUALITY)
