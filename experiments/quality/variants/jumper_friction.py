"""Jumper with dry friction in its motors (experiment, not packaged): the packaged task and
fitness on jumper_friction.xml (frictionloss 1 N m on k0..k3). A lever against the joint
that creeps on the spot at 0.08-0.16 rad/s (the only failure of population 600's seeds 7
and 8): a geared motor holds its joint against small torques, so a velocity command under
kv x 0.1 rad/s = 1 N m leaves it still. The same physics step and cost as the package."""

from __future__ import annotations

from emot.tasks import jumper
from emot.tasks.base import Task

TASK = Task(name="jumper", character="jumper_friction.xml", measure=jumper.measure,
            score=jumper.score, success=jumper.success, senses=jumper.SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=jumper.QUALITY)
