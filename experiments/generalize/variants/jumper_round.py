"""Jumper with a round base and the invariant senses (experiment for #15, not packaged):
jumper_invariant.py's task — the packaged fitness, measures and success, and senses that do
not depend on where the lamp stands or faces (t, k1–k3, the target and the base's velocity
seen from the bearing) — on jumper_round.xml, whose base is a disc. A square base tips
over when a hop is pushed along its diagonal, which a bearing that points at any target
soon does; a disc has the same edge in every direction (jumper_round.xml, hand_hop.py).
"""

from __future__ import annotations

from emot.tasks import jumper
from emot.tasks.base import Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target")

TASK = Task(name="jumper", character="jumper_round.xml", measure=jumper.measure,
            score=jumper.score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
