"""Jumper with a round base and the paper's senses (experiment for #15, not packaged): the
packaged task — fitness, measures, success and Table 2's terminals — on jumper_round.xml,
whose base is a disc (the square base tips over a hop pushed along its diagonal:
jumper_round.xml, hand_hop.py). Only the base's shape differs from the packaged Jumper.
"""

from __future__ import annotations

from emot.tasks import jumper
from emot.tasks.base import Task

TASK = Task(name="jumper", character="jumper_round.xml", measure=jumper.measure,
            score=jumper.score, success=jumper.success, senses=jumper.SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
