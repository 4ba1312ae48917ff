"""Jumper whose bearing has a stop (experiment for #15, not packaged): the packaged task and
fitness on jumper_bearing_stop.xml, the packaged model with the bearing k0 limited to +-pi.

Every steering controller evolved for several targets scans: its bearing turns at its
motor's limit for the whole run (5.6 rad/s on every held-out target of the eight-target seed
1; 2.9-5.7 rad/s in five of six steering population-200 runs), and the legs kick when the
target passes in front, so no steering run ever stands still. A bearing that cannot turn
round cannot scan: a command that spins it ends at the stop, where the legs kick one way
only. What steers then is a bearing that points (its command vanishing as the target comes
ahead) — the program that also stops. A lamp's bearing with a cable stop is a real design.
Measures, score and success are the packaged Jumper's.
"""

from __future__ import annotations

from emot.tasks import jumper
from emot.tasks.base import Task

TASK = Task(name="jumper", character="jumper_bearing_stop.xml", measure=jumper.measure,
            score=jumper.score, success=jumper.success, senses=jumper.SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
