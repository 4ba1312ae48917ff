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
    assert Context(50, 50).phase == 1.0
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


GOOD_JUMPER = {"distance": 0.03, "head_hits": 0.0, "timing": 0.1, "angle_sum": 0.2,
               "tilt": 1.0, "still": 0.01, "root_speed": 0.001, "chatter": 1.0,
               "penetration": 0.004, "airborne": 0.2}


@pytest.mark.parametrize("change", [
    {"distance": 0.073},  # the old notion's success at 7 %: no longer one
    {"tilt": 117.0},  # lying on its edge beside the target (issue: seed 1)
    {"still": 19.6},  # the bearing still spinning
    {"root_speed": 0.2},  # still sliding
    {"chatter": 6.5},  # jitter
    {"penetration": 0.023},  # sunk 2.3 cm into the floor
    {"head_hits": 1.0},
])
def test_the_jumpers_success_is_animator_grade(change):
    from emot.tasks import jumper

    m = {k: np.array([v]) for k, v in GOOD_JUMPER.items()}
    assert jumper.success(m)[0]
    bad = {**m, **{k: np.array([v]) for k, v in change.items()}}
    assert not jumper.success(bad)[0]
    if list(change) in (["tilt"], ["still"], ["chatter"], ["penetration"]):
        assert jumper.paper_success(bad)[0]  # what the old notion let through


def test_the_jumpers_style_prefers_stillness_at_every_speed():
    from emot.tasks import jumper

    m = {k: np.array([v, v, v]) for k, v in GOOD_JUMPER.items()}
    m["still"] = np.array([0.5, 13.0, 40.0])
    f = jumper.score(m, Context(50, 50))
    assert f[0] < f[1] < f[2]  # a clamp to [0, 1] of rad/s would tie 13 and 40


def test_madzias_success_needs_walking_and_standing():
    from emot.tasks import madzia

    good = {"distance": 0.02, "trunk_touches": 0.0, "tilt": 5.0, "still": 0.01,
            "root_speed": 0.01, "chatter": 0.5, "penetration": 0.003, "airborne": 0.01,
            "trunk_on_box": 0.0}
    m = {k: np.array([v]) for k, v in good.items()}
    assert madzia.success(m)[0]
    for k, v in {"airborne": 0.15, "tilt": 40.0, "still": 1.0, "trunk_touches": 3,
                 "trunk_on_box": 4}.items():
        assert not madzia.success({**m, k: np.array([v])})[0], k
    assert madzia.paper_success({**m, "airborne": np.array([0.15])})[0]


def test_madzia_lying_on_the_box_is_seen_by_her_trunk_box_sensor():
    """The trunk set down on the box (as seed 6 of experiments/quality ended) touches it;
    standing at the start, it does not."""
    import mujoco

    from emot.sim.model import character_path

    model = mujoco.MjModel.from_xml_path(str(character_path("madzia")))
    data = mujoco.MjData(model)
    sensor = model.sensor("trunk_box")
    mujoco.mj_forward(model, data)
    assert data.sensordata[sensor.adr[0]] == 0
    trunk = model.joint(model.body("trunk").jntadr[0])
    box = np.array(data.xpos[model.body("box").id])
    data.qpos[trunk.qposadr[0]:trunk.qposadr[0] + 3] = box + np.array([0, 0, 0.06 + 0.03])
    found = 0
    for _ in range(20):
        mujoco.mj_step(model, data)
        found += data.sensordata[sensor.adr[0]] > 0
    assert found > 0


@pytest.mark.parametrize("task", ["jumper", "madzia"])
def test_every_packaged_task_keeps_the_contract(task, tmp_path):
    """Same seed, same result; finite fitness >= 0; the quality measures inside the task's
    own measures agree with emot.quality on the recorded best."""
    from emot.gep.algorithm import GepConfig
    from emot.run import config as cfg
    from emot.run import runner

    c = cfg.RunConfig(task=task, generations=2, duration=0.6, head=4,
                      gep=GepConfig(population_size=6))
    a = runner.evolve(c, tmp_path / "a")
    b = runner.evolve(c, tmp_path / "b")
    assert a.best == b.best
    fit = a.best["fitness"]
    assert np.isfinite(fit["standardized"]) and fit["standardized"] >= 0
    assert isinstance(fit["success"], bool)
    q = fit["quality"]
    assert set(q["values"]) == {"tilt", "still", "root_speed", "chatter", "penetration",
                                "airborne", "jerk"}
    for name in ("tilt", "still", "root_speed", "chatter", "penetration", "airborne"):
        assert fit["measures"][name] == pytest.approx(q["values"][name], rel=1e-9, abs=1e-12)
    assert all("best_quality" in line and line["cpu_s"] >= 0 for line in a.log)
