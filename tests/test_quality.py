"""emot.quality against hand-built motions with known answers: a tipped base, a spinning
joint, a jittering joint, a sinking box, a hop; and the in-loop sensor measures of the
packaged Jumper against collision detection on the recorded trajectory."""

import mujoco
import numpy as np
import pytest

from emot import quality
from emot.quality import Thresholds

# a 0.4 m box (root, free) with an arm on a hinge, on a floor
XML = """
<mujoco>
  <option timestep="0.01"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="box" pos="0 0 0.05">
      <freejoint/>
      <geom type="box" size="0.2 0.2 0.05" mass="5"/>
      <body name="arm" pos="0 0 0.05">
        <joint name="j" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.3" size="0.02" mass="0.3"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
F = 301  # 3 s at 0.01 s


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_string(XML)


def resting(model, z=0.05):
    """A box resting on the floor at height z, arm upright, nothing moving."""
    time = np.arange(F) * 0.01
    qpos = np.tile(np.r_[0, 0, z, 1, 0, 0, 0, 0.0], (F, 1))
    qvel = np.zeros((F, model.nv))
    return time, qpos, qvel


def test_a_box_at_rest_passes_everything(model):
    q = quality.assess(model, *resting(model))
    assert q["tilt"] == pytest.approx(0, abs=1e-9)
    assert q["still"] == 0 and q["root_speed"] == 0 and q["chatter"] == 0
    assert q["penetration"] == pytest.approx(0, abs=1e-9)
    assert q["airborne"] == 0  # it touches the floor in every frame (dist 0 counts)
    assert q["jerk"] == 0
    assert quality.verdict(q, Thresholds())["all_passed"]


def test_a_base_tipped_onto_its_edge(model):
    time, qpos, qvel = resting(model)
    angle = np.radians(117)  # the lamp: lying on its edge
    qpos[-1, 3:7] = [np.cos(angle / 2), np.sin(angle / 2), 0, 0]  # about x
    qpos[-1, 2] = 0.3  # out of the floor, so only the tilt changes
    q = quality.assess(model, time, qpos, qvel)
    assert q["tilt"] == pytest.approx(117, abs=1e-6)
    assert Thresholds().judge(q)["tilt"] is False


def test_a_spinning_joint_is_not_still(model):
    time, qpos, qvel = resting(model)
    qvel[:, 6] = 19.6  # the hinge (dof 6 after the free joint's 6) spins all along
    q = quality.assess(model, time, qpos, qvel)
    assert q["still"] == pytest.approx(19.6)
    assert q["chatter"] == 0  # fast but smooth
    qvel[:, 6] = 0
    qvel[-50, 6] = 0.07  # 0.5 s before the end: within the last second
    qvel[-150, 6] = 5.0  # 1.5 s before the end: outside it
    assert quality.assess(model, time, qpos, qvel)["still"] == pytest.approx(0.07)


def test_a_jittering_joint_chatters(model):
    time, qpos, qvel = resting(model)
    # 60 sign changes at +-0.8 rad/s over 3 s = 20 per second, then 10 slow ones (< 0.5)
    qvel[:61, 6] = 0.8 * (-1.0) ** np.arange(61)
    qvel[100:111, 6] = 0.3 * (-1.0) ** np.arange(11)
    q = quality.assess(model, time, qpos, qvel)
    assert q["chatter"] == pytest.approx(60 / 3.0)
    rates = quality.reversals(qvel[None, :, 6:7], time)
    assert rates.shape == (1, 1) and rates[0, 0] == pytest.approx(20.0)


def test_a_sinking_box(model):
    time, qpos, qvel = resting(model)
    qpos[100:120, 2] = 0.05 - 0.023  # sunk 2.3 cm for 0.2 s
    qpos[200:230, 2] = 0.5  # lifted: airborne for 30 frames
    q = quality.assess(model, time, qpos, qvel)
    assert q["penetration"] == pytest.approx(0.023, abs=1e-6)
    assert q["airborne"] == pytest.approx(30 / F)
    assert Thresholds().judge(q)["penetration"] is False


def test_root_speed_and_jerk_of_a_sliding_box(model):
    time, qpos, qvel = resting(model)
    qvel[:, 0] = 0.2  # sliding at 0.2 m/s
    qpos[:, 0] = 0.2 * time
    q = quality.assess(model, time, qpos, qvel)
    assert q["root_speed"] == pytest.approx(0.2)
    assert q["jerk"] == pytest.approx(0, abs=1e-6)  # constant velocity
    x = np.zeros((1, F, 3))
    x[0, :, 0] = time**3  # x = t^3: jerk 6 everywhere
    assert quality.jerk(x, time)[0] == pytest.approx(6.0, rel=1e-6)


def test_judge_works_on_arrays_and_skips_what_it_does_not_judge():
    t = Thresholds(airborne=0.05)
    got = t.judge({"tilt": np.array([5.0, 30.0]), "airborne": np.array([0.01, 0.2]),
                   "jerk": np.array([1.0, 2.0])})
    assert got["tilt"].tolist() == [True, False]
    assert got["airborne"].tolist() == [True, False]
    assert got["jerk"] is None


def test_log_scale_keeps_a_gradient_over_decades():
    from emot.tasks.terms import log_scale

    x = np.array([0.01, 0.05, 0.5, 1.0, 13.0, 40.0, 400.0])
    y = log_scale(x, 0.05, 20.0)
    assert y[0] == 0 and y[1] == 0 and y[-1] == 1 and y[-2] == 1
    assert np.all(np.diff(y[1:-1]) > 0)  # 13 rad/s costs more than 1 rad/s


def test_the_jumper_sensors_agree_with_collision_detection():
    """The packaged Jumper's in-loop measures (contact sensor) equal emot.quality.assess
    on the recorded frames of the same motion (a hand-made hop)."""
    from emot.sim import model as sim_model
    from emot.sim.rollout import Recording, rollout
    from emot.tasks.base import Scenario, TaskTrace
    from emot.tasks.terms import motion_quality

    character = sim_model.load("jumper")
    col = {name: i for i, name in enumerate(character.terminals)}

    def policy(x, out):
        out[:] = 0.0
        out[:, 1] = 12 * np.sign(np.sin(7.0 * x[:, col["t"]]))
        out[:, 2] = -12 * np.sign(np.sin(7.0 * x[:, col["t"]] + 1.0))

    steps = round(4.0 / character.model.opt.timestep)
    trace = rollout(character, policy, 1, steps, Recording(("sensordata", "qpos", "qvel"), 2),
                    control_interval=2)
    inloop = motion_quality(TaskTrace(character, trace, (Scenario(),), 1))
    offline = quality.assess(character.model, trace.time, trace["qpos"][0], trace["qvel"][0])
    assert offline["penetration"] > 0.001  # it did land on the floor
    for name in ("tilt", "still", "root_speed", "chatter", "penetration", "airborne"):
        assert inloop[name][0] == pytest.approx(offline[name], rel=1e-9, abs=1e-12), name
