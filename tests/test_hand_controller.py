"""A hand-written controller hops the Jumper to the target: the physics supports the task."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "examples"))

from hop_by_hand import hop


def test_hand_written_controller_hops_to_the_target():
    character, trace = hop(20.0)
    data = trace["sensordata"][0]
    base = data[:, character.sensor_slice("base_pos")]
    target = character.model.site("target").pos
    start = np.hypot(*(base[0, :2] - target[:2]))
    end = np.hypot(*(base[-1, :2] - target[:2]))
    assert end < 0.1 * start  # within 10 % of the initial distance
    assert not (data[:, character.sensor_slice("head_hit")] > 0).any()
    assert base[:, 2].max() > base[0, 2] + 0.02  # it left the floor: hops, not slides
