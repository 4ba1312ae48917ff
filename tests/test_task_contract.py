"""One contract over every packaged task (dm_control's suite_test is the model)."""

import dataclasses

import numpy as np
import pytest

from emot.errors import EmotError
from emot.run.contract import check_task
from emot.tasks.loader import PACKAGED, load_task


@pytest.mark.parametrize("name", PACKAGED)
def test_every_packaged_task_keeps_the_contract(name):
    result = check_task(name, population=8, duration=1.0, threads=2)
    task = load_task(name)
    assert result.simulated == 8
    assert result.failed < 8
    assert result.fitness[0] >= 0 and np.isfinite(result.fitness[1])
    assert set(result.measures) >= {"distance", "tilt", "still", "chatter", "penetration"}
    assert task.success is not None  # packaged tasks say when a motion succeeds


def test_a_measure_with_hidden_state_breaks_it():
    """A measure that counts its calls gives another value for the same motion."""
    task = load_task("jumper")
    calls = []

    def counting(trace):
        calls.append(1)
        return {"distance": trace.sensor("target")[:, -1, 0] ** 2 + len(calls)}

    with pytest.raises(EmotError, match="differs"):
        check_task(dataclasses.replace(task, measure=counting, score=None, success=None),
                   population=6, duration=0.2)


def test_a_bad_success_or_name_is_named():
    task = load_task("jumper")
    with pytest.raises(EmotError, match="one bool per simulation"):
        check_task(dataclasses.replace(task, success=lambda m: m["distance"]),
                   population=4, duration=0.2)
    with pytest.raises(EmotError, match="not an identifier"):
        check_task(dataclasses.replace(task, measure=lambda t: {"a b": t.time[-1:] * 0 + 1.0},
                                       score=None, success=None),
                   population=4, duration=0.2)
