"""#15's second axis: perturbed start conditions (start yaw, start-pose noise)."""

from __future__ import annotations

import json
import subprocess
import sys

import mujoco
import numpy as np
import pytest

from emot.errors import EmotError
from emot.export import replay
from emot.gep.algorithm import GepConfig
from emot.run import config as cfg
from emot.run import generalize, runner, starts
from emot.sim.model import load


@pytest.fixture(scope="module")
def model():
    return load("jumper").model


def yaw_of(quat: np.ndarray) -> float:
    """Degrees the body's x axis is turned about the world's vertical."""
    mat = np.empty(9)
    mujoco.mju_quat2Mat(mat, quat)
    return float(np.degrees(np.arctan2(mat[3], mat[0])))


def test_a_start_yaw_turns_the_root_in_place(model):
    qpos = starts.start_qpos(model, starts.StartScenario(start_yaw=30.0))
    adr = model.jnt_qposadr[starts.root_joint(model)]
    assert np.array_equal(qpos[adr:adr + 3], model.qpos0[adr:adr + 3])  # not moved
    assert yaw_of(qpos[adr + 3:adr + 7]) == pytest.approx(30.0)
    assert np.linalg.norm(qpos[adr + 3:adr + 7]) == pytest.approx(1.0)
    rest = np.r_[0:adr, adr + 7:model.nq]
    assert np.array_equal(qpos[rest], model.qpos0[rest])  # the joints as they were


def test_joint_offsets_stay_inside_each_joints_range(model):
    k1 = model.joint("k1")
    qpos = starts.start_qpos(model, starts.StartScenario(joint_offsets={"k0": 0.3, "k1": 5.0}))
    assert qpos[model.joint("k0").qposadr[0]] == pytest.approx(model.qpos0[
        model.joint("k0").qposadr[0]] + 0.3)
    assert qpos[k1.qposadr[0]] == pytest.approx(k1.range[1])  # clipped at +0.7
    with pytest.raises(EmotError, match="joint 'knee', which the character does not have"):
        starts.start_qpos(model, starts.StartScenario(joint_offsets={"knee": 0.1}))


def test_draws_come_from_the_seed_within_the_bounds(model):
    a = starts.training(model, 3, 6, 40.0, 0.2)
    assert a == starts.training(model, 3, 6, 40.0, 0.2)
    assert a != starts.training(model, 4, 6, 40.0, 0.2)
    held = starts.held_out(model, 6, 40.0, 0.2)
    assert held == starts.held_out(model, 6, 40.0, 0.2) and held != a
    for yaw, offsets in a + held:
        assert abs(yaw) <= 40.0 and set(offsets) <= {"k0", "k1", "k2", "k3"}
        assert all(abs(v) <= 0.2 for v in offsets.values())
    yaws = [yaw for yaw, _ in a]
    assert min(yaws) < 0 < max(yaws)
    # one setting's draws do not depend on the other's
    assert [y for y, _ in starts.training(model, 3, 6, 40.0, 0.0)] == yaws
    assert all(not o for _, o in starts.training(model, 3, 6, 0.0, 0.0))


def test_a_start_yaw_needs_a_free_root():
    fixed = mujoco.MjModel.from_xml_string("""<mujoco><worldbody><body>
        <joint name="h" type="hinge"/><geom size="0.1"/></body></worldbody></mujoco>""")
    with pytest.raises(EmotError, match="needs a character whose root body is free"):
        starts.training(fixed, 1, 2, 10.0, 0.0)
    assert starts.training(fixed, 1, 2, 0.0, 0.1)[0][1].keys() == {"h"}


@pytest.mark.parametrize("text, message", [
    ("start_yaw = 200", "start_yaw must be 0 to 180 degrees"),
    ("start_yaw = -1", "start_yaw must be 0 to 180 degrees"),
    ("pose_noise = 2.0", "pose_noise must be 0 to 1.0 radians"),
    ('pose_noise = "a lot"', "pose_noise must be a finite number"),
    ("starts = 0", "starts must be 1 to 1000"),
    ("starts = 4", "starts = 4 needs start_yaw or pose_noise"),
    ("starts = 2.5", "starts must be a whole number"),
    ("targets = 100\nstarts = 20\nstart_yaw = 5.0", "targets x starts must be at most 1000"),
])
def test_bad_perturbation_settings_are_one_line(text, message):
    with pytest.raises(EmotError, match=message):
        cfg.loads(text)


def test_an_integer_yaw_is_the_same_setting():
    assert cfg.loads("start_yaw = 30") == cfg.loads("start_yaw = 30.0")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("starts") / "run"
    config = cfg.RunConfig(generations=2, head=5, seed=5, duration=0.6, targets=2,
                           start_yaw=60.0, pose_noise=0.2, gep=GepConfig(population_size=8))
    runner.evolve(config, folder)
    return folder


def test_a_run_starts_each_scenario_as_drawn(run, model):
    listed = json.loads((run / "best.json").read_text())["fitness"]["scenarios"]
    drawn = starts.training(model, 5, 2, 60.0, 0.2)
    assert [(s["start_yaw"], s["joint_offsets"]) for s in listed] == drawn
    root = model.jnt_qposadr[starts.root_joint(model)]
    for k, s in enumerate(listed):
        with np.load(run / ("trajectory.npz" if k == 0 else f"trajectory-s{k}.npz")) as t:
            assert np.array_equal(t["qpos"][0], s["start_qpos"])  # frame 0: the start
            assert yaw_of(t["qpos"][0][root + 3:root + 7]) == pytest.approx(s["start_yaw"])


def test_each_target_is_trained_from_its_own_starts(tmp_path, model):
    config = cfg.RunConfig(seed=7, targets=2, starts=3, start_yaw=30.0, pose_noise=0.1)
    built = runner.build(tmp_path / "run", config).task.scenarios
    assert len(built) == 6
    trained = cfg.replace(config, starts=1)  # the same targets, one start each
    points = [s.site_pos["target"] for s in runner.build(tmp_path / "b", trained).task.scenarios]
    assert [s.site_pos["target"] for s in built] == [p for p in points for _ in range(3)]
    assert [starts.of(s) for s in built] == starts.training(model, 7, 6, 30.0, 0.1)
    assert len({starts.of(s)[0] for s in built}) == 6  # six draws, not one per target


def test_a_run_from_before_starts_existed_is_one_start_per_scenario(tmp_path):
    from emot.run.sweep import key

    plain = cfg.RunConfig(seed=3, start_yaw=5.0)
    assert key(cfg.replace(plain, starts=2)) != key(plain)
    old = "".join(line + "\n" for line in cfg.dumps(plain).splitlines()
                  if not line.startswith("starts"))
    assert "starts" in cfg.dumps(plain) and "starts =" not in old
    (tmp_path / "config.toml").write_text(old)
    assert cfg.load_run(tmp_path) == plain


def test_the_portable_replay_starts_where_the_run_did(run):
    outcome = replay.replay(run)
    assert outcome.same, outcome.message


def test_evaluate_from_a_training_start_reproduces_the_recorded_motion(run):
    loaded, best = generalize.load(run)
    points, begin = generalize.training_points(loaded), generalize.training_starts(loaded)
    motion = generalize.motions(loaded, best, points[1:2], begin[1:2])
    with np.load(run / "trajectory-s1.npz") as recorded:
        for field in runner.TRAJECTORY_FIELDS:
            assert np.array_equal(motion[field][0], recorded[field]), field


def emot(*args):
    proc = subprocess.run([sys.executable, "-m", "emot.cli", *map(str, args)],
                          capture_output=True, text=True)
    return proc.returncode, proc.stdout, proc.stderr


def test_evaluate_perturbs_the_held_out_starts(run, tmp_path, model):
    """The held-out starts are the held-out draws whatever else is judged: a target of the
    user's own draws its start from a stream of its own."""
    out = tmp_path / "ev.json"
    code, stdout, err = emot("evaluate", run, "--start-yaw", "90", "--pose-noise", "0.05",
                             "--target", "1,1", "--out", out)
    assert code == 0, err
    assert sum("start turned" in line for line in stdout.splitlines()) == 21
    assert "successes, held-out: " in stdout and "successes, yours: " in stdout
    result = json.loads(out.read_text())["targets"]
    drawn = [(r["start_yaw"], r["joint_offsets"]) for r in result]
    assert drawn == starts.held_out(model, 20, 90.0, 0.05) + starts.yours(model, 1, 90.0, 0.05)
    code, _, err = emot("evaluate", run, "--pose-noise", "3", "--no-held-out",
                        "--target", "1,0")
    assert code == 2 and "pose_noise must be 0 to 1.0 radians" in err


def test_evaluate_judges_one_target_from_many_starts(run, tmp_path, model):
    out = tmp_path / "starts.json"
    code, _, err = emot("evaluate", run, "--no-held-out", "--target", "1.6,0",
                             "--starts", "3", "--start-yaw", "30", "--pose-noise", "0.1",
                             "--out", out)
    assert code == 0, err
    result = json.loads(out.read_text())["targets"]
    assert [r["target"][:2] for r in result] == [[1.6, 0.0]] * 3
    assert [(r["start_yaw"], r["joint_offsets"]) for r in result] == starts.yours(
        model, 3, 30.0, 0.1)
    assert len({r["measures"]["distance"] for r in result}) == 3  # three motions
    code, _, err = emot("evaluate", run, "--no-held-out", "--target", "1.6,0", "--starts",
                        "3", "--start-yaw", "0", "--pose-noise", "0")
    assert code == 2 and "--starts N needs --start-yaw or --pose-noise" in err


def test_evolve_takes_the_flags(tmp_path):
    out = tmp_path / "run"
    code, _, err = emot("evolve", "jumper", "--generations", "1", "--population", "6",
                        "--duration", "0.2", "--start-yaw", "15", "--out", out, "--no-video",
                        "--no-glb", "--no-report")
    assert code == 0, err
    loaded = cfg.load(out / "config.toml")
    assert loaded.start_yaw == 15.0 and loaded.pose_noise == 0.0
    code, _, err = emot("evolve", "jumper", "--start-yaw", "720", "--out", tmp_path / "b")
    assert code == 2 and "start_yaw must be 0 to 180 degrees" in err
    code, _, err = emot("evolve", "jumper", "--starts", "3", "--out", tmp_path / "c")
    assert code == 2 and "needs start_yaw or pose_noise" in err


def test_the_report_names_each_scenarios_start(run):
    from emot.export import report

    page = report.render(run)
    assert page.count("start turned") >= 2  # both scenarios' labels


def test_evaluate_may_judge_unperturbed_a_run_evolved_from_several_starts():
    """A run's own `starts` is how it was trained, not what evaluate judges: --start-yaw 0
    --pose-noise 0 on it is no error."""
    import argparse

    from emot.commands.evaluate_commands import _perturbation

    config = cfg.RunConfig(targets=2, starts=3, start_yaw=20.0)
    given = argparse.Namespace(start_yaw=0.0, pose_noise=0.0)
    assert _perturbation(given, config) == (0.0, 0.0)
    assert _perturbation(argparse.Namespace(start_yaw=None, pose_noise=None), config) == \
        (20.0, 0.0)
