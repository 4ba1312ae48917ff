"""Jumper on the round base with the distance sense and filtered motors, hearing a metronome
(experiment for #15, not packaged): jumper_round_head_distance_filter.py's task on
jumper_round_distance_filter_clock.xml, whose only addition is a sense `clock` =
-cos(2 pi t / 0.5 s), a metronome the controller hears (the lamp's physics unchanged). Its
score written again here (a task file is loaded on its own, and a run's key hashes this
file, not what it would import):

    evaluation = packaged evaluation + (1 - phase) * [the head hit anything]

Why: the hand-written hops that reach held-out targets keep a 0.5-0.6 s cycle, which a
program of the present senses cannot keep and `sin(c t)` within the constants' range
(|c| <= 6) cannot give; a clock at that period is one terminal here, the way a central
pattern generator is an input of evolved locomotion elsewhere (Sims 1994).
"""

from __future__ import annotations

import numpy as np

from emot.tasks import jumper
from emot.tasks.base import Context, Measures, Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target", "distance", "clock")


def score(m: Measures, context: Context) -> np.ndarray:
    struck = (np.asarray(m["head_hits"]) > 0).astype(np.float64)
    return jumper.score(m, context) + (1.0 - context.phase) * struck


TASK = Task(name="jumper", character="jumper_round_distance_filter_clock.xml",
            measure=jumper.measure, score=score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
