"""Jumper with senses that do not depend on where it stands or which way it faces
(experiment for #15, not packaged): the packaged task, fitness and success on
jumper_invariant.xml, sensing time, the leg's and head's joint angles, the target seen from
the bearing and the base's velocity seen from the bearing (`base_vel_b`), without the
paper's world-frame base coordinates and velocity, and without the bearing's angle `k0`
(the direction the bearing faces on the base, which for a bearing that points at the target
is the target's direction: another world-frame sense). Made for pinned_bearing.py, whose
bearing gene reads only `target[1]`.

A controller for one target may read where the base is (`base_pos[0]`: stop at x = 1.6);
for targets all round those senses mean something else on every target, and the runs that
fit four training targets with them reach none of the held-out ones
(experiments/generalize/RESULTS.md, the pinned bearing at population 200). Seen from the
bearing, a hop toward a target ahead is the same program in every direction. Measures,
score and success are the packaged Jumper's (they read every sensor, the senses are only
what the programs see).
"""

from __future__ import annotations

from emot.tasks import jumper
from emot.tasks.base import Task

SENSES = ("k1", "k2", "k3", "base_vel_b", "target")

TASK = Task(name="jumper", character="jumper_invariant.xml", measure=jumper.measure,
            score=jumper.score, success=jumper.success, senses=SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
