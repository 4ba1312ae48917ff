"""Jumper at 0.0025 s physics steps (experiment, not packaged): the packaged task and fitness
on jumper_dt0025.xml (the packaged model with half the step and contacts twice as stiff,
solref 0.005), the controller still every 0.01 s (4 steps) and frames every 0.01 s, so the
quality measures read the same frame rate. A lever against sinking: a landing base sinks
about one step of its fall before its contact exists (benchmarks/RESULTS.md, "Contacts and
the timestep"), at twice the physics per run."""

from __future__ import annotations

from emot.tasks import jumper
from emot.tasks.base import Task

TASK = Task(name="jumper", character="jumper_dt0025.xml", measure=jumper.measure,
            score=jumper.score, success=jumper.success, senses=jumper.SENSES,
            description=__doc__.splitlines()[0], frame_every=4, control_interval=4,
            quality=jumper.QUALITY)
