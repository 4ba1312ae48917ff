"""Madzia: go strictly over the box without the trunk touching the floor (EMOT §4.2).

    evaluation = normalized distance + safety
- normalized distance: horizontal distance from the trunk's centre to the box's centre at the
  end, / the initial one (the box may move: the paper's spider pushed it);
- safety: 1 if the trunk touched the floor in any frame (`trunk_floor` contact sensor), else 0.
"""

from __future__ import annotations

import numpy as np

from emot.tasks import terms
from emot.tasks.base import Context, Measures, Task, TaskTrace


def measure(trace: TaskTrace) -> Measures:
    trunk = trace.sensor("trunk_pos")
    box = trace.free_body_position("box")
    start = terms.distance(trunk[:, 0], box[:, 0])
    end = terms.distance(trunk[:, -1], box[:, -1])
    return {
        "distance": end / np.maximum(start, 1e-9),
        "trunk_touches": terms.contact_frames(trace.sensor("trunk_floor")),
    }


def score(m: Measures, context: Context) -> np.ndarray:
    return m["distance"] + (m["trunk_touches"] > 0)


def success(m: Measures) -> np.ndarray:
    """The trunk ends over the box (within 5 % of the start distance) and never touched."""
    return (m["distance"] <= 0.05) & (m["trunk_touches"] == 0)


TASK = Task(name="madzia", character="madzia", measure=measure, score=score,
            success=success, description=__doc__.splitlines()[0])
