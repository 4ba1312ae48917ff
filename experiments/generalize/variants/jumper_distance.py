"""Jumper that senses how far the target is (experiment for #15, not packaged): the packaged
task, fitness and success on jumper_distance.xml, the packaged model plus one sense,
`distance` (a force-free tendon's length from the base's underside to the target marker).

Every steering controller evolved for several targets scans (its bearing turning at its
motor's limit, the legs kicking as the target passes), and none stops: to stop on arrival a
program must make every command fade as the lamp reaches the target, which the packaged
terminals allow only through the norm of the target's coordinates (several nodes: `abs` and
`sqrt` in the function set changed nothing, experiments/generalize/RESULTS.md). With the
distance as a terminal, one multiplication (`distance * command`) is such a program.
Measures, score and success are the packaged Jumper's.
"""

from __future__ import annotations

from emot.tasks import jumper
from emot.tasks.base import Task

TASK = Task(name="jumper", character="jumper_distance.xml", measure=jumper.measure,
            score=jumper.score, success=jumper.success,
            senses=(*jumper.SENSES, "distance"), description=__doc__.splitlines()[0],
            frame_every=2, control_interval=2, quality=jumper.QUALITY)
