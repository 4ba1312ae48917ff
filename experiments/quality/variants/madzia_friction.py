"""Madzia with dry friction in her motors (experiment): the packaged task and fitness on
madzia_friction.xml (frictionloss 1.5 N m on the twelve leg joints, the free trunk and box
untouched). The Jumper's shipped lever carried over: with kv 15, a velocity command under
0.1 rad/s no longer turns a joint against 1.5 N m (12.5 % of her 12 N m force limit), as a
geared motor holds its shaft; against the joints that creep at 0.09 rad/s while she stands
over the box (seeds 6 and 9)."""

from __future__ import annotations

from emot.tasks import madzia
from emot.tasks.base import Task

TASK = Task(name="madzia", character="madzia_friction.xml", measure=madzia.measure,
            score=madzia.score, success=madzia.success, senses=madzia.SENSES,
            description=__doc__.splitlines()[0], frame_every=2, control_interval=2,
            quality=madzia.QUALITY)
