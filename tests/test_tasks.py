"""Fitness terms on hand-made frames: each says exactly what it measures."""

import numpy as np
import pytest

from emot.tasks import terms
from emot.tasks.base import Context


def line(xs):
    """Frames [1, F, 3] of a body moving along x."""
    return np.array([[[x, 0.0, 0.03] for x in xs]])


def test_normalized_distance():
    target = np.array([[2.0, 0.0, 0.0]])
    assert terms.normalized_distance(line([0.0, 1.0, 1.5]), target)[0] == pytest.approx(0.25)


def test_idleness_counts_standing_away_from_the_goal_only():
    time = np.arange(5) * 1.0
    target = np.array([[2.0, 0.0, 0.0]])
    waits_then_goes = line([0, 0, 0, 1, 2])  # idle at frames 0 (no speed yet), 1, 2
    assert terms.idleness(waits_then_goes, target, time)[0] == pytest.approx(3 / 5)
    goes_then_stands_at_goal = line([0, 1, 2, 2, 2])  # idle only at frame 0
    assert terms.idleness(goes_then_stands_at_goal, target, time)[0] == pytest.approx(1 / 5)


def test_collisions_count_onsets():
    contact = np.array([[[0], [1], [1], [0], [2], [0]]], float)
    assert terms.collisions(contact)[0] == 2
    assert terms.contact_frames(contact)[0] == 3


def test_angle_and_velocity_sums():
    angles = np.zeros((1, 3, 2))
    angles[0, -1] = [0.5, -0.3]
    assert terms.angle_sum(angles)[0] == pytest.approx(0.4)
    time = np.array([0.0, 1.0, 2.0])
    speeds = np.zeros((1, 3, 2))
    speeds[0, 2] = [1.0, 3.0]
    assert terms.velocity_sum(speeds, time, window=0.5)[0] == pytest.approx(2.0)


def test_phase_is_eq_5():
    assert Context(25, 100).phase == pytest.approx(0.5)
    assert terms.phase(50, 50) == 1.0
    assert terms.clamp(np.array([-1.0, 0.5, 3.0])).tolist() == [0.0, 0.5, 1.0]


def test_unlimited_joints_are_wrapped():
    from emot.sim.model import load
    from emot.sim.rollout import Trace
    from emot.tasks.base import Scenario, TaskTrace

    ch = load("jumper")
    qpos = np.zeros((1, 2, ch.model.nq))
    k0 = ch.model.jnt_qposadr[ch.model.joint("k0").id]
    k1 = ch.model.jnt_qposadr[ch.model.joint("k1").id]
    qpos[0, 1, k0] = 2 * np.pi + 0.25  # the bearing spun a full turn and a bit
    qpos[0, 1, k1] = 0.5
    trace = Trace(np.array([0.0, 1.0]), {"qpos": qpos}, np.zeros(1, np.int8), np.zeros(1))
    angles = TaskTrace(ch, trace, (Scenario(),), 1).joint_angles()
    assert angles[0, 1, 0] == pytest.approx(0.25) and angles[0, 1, 1] == pytest.approx(0.5)
