"""Jumper with motor friction at 0.0025 s physics steps (experiment): the two levers that
worked on the tuning seeds alone (friction: creeping joints; half the step: sinking),
together: jumper_friction_dt0025.xml is the packaged model (with its motor friction) at half
the step with contacts twice as stiff (solref 0.005); the controller and the frames still
every 0.01 s (4 steps). Twice the physics per run."""

from __future__ import annotations

from emot.tasks import jumper
from emot.tasks.base import Task

TASK = Task(name="jumper", character="jumper_friction_dt0025.xml", measure=jumper.measure,
            score=jumper.score, success=jumper.success, senses=jumper.SENSES,
            description=__doc__.splitlines()[0], frame_every=4, control_interval=4,
            quality=jumper.QUALITY)
