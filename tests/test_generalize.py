"""#15: training and held-out targets, and `emot evaluate` on a finished run."""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from emot.errors import EmotError
from emot.gep.algorithm import GepConfig
from emot.quality import Thresholds, describe, failing
from emot.run import config as cfg
from emot.run import generalize, runner, targets
from emot.sim.model import load

ROOT = Path(__file__).resolve().parents[1]


def load_xml(xml: str):
    import mujoco

    return mujoco.MjModel.from_xml_string(xml)


@pytest.fixture(scope="module")
def model():
    return load("jumper").model


def test_held_out_targets_are_never_trained_on(model):
    held = targets.held_out(model)
    assert held.shape == (20, 3)
    for seed in range(1, 11):
        for n in (1, 4, 16):
            train = targets.training(model, seed, n)
            gaps = np.linalg.norm(train[:, None, :2] - held[None, :, :2], axis=2)
            assert train.shape == (n, 3) and gaps.min() > targets.CLEARANCE


def test_same_seed_same_targets_on_the_ring(model):
    a, b = targets.training(model, 7, 8), targets.training(model, 7, 8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, targets.training(model, 8, 8))
    assert np.array_equal(targets.held_out(model), targets.held_out(model))
    centre, z = targets.centre(model)
    for p in (a, targets.held_out(model)):
        r = np.linalg.norm(p[:, :2] - centre, axis=1)
        assert (r >= 1.0).all() and (r <= 2.0).all() and np.allclose(p[:, 2], z)
    angles = np.arctan2(a[:, 1] - centre[1], a[:, 0] - centre[0])
    assert (angles < -np.pi / 2).any() or (angles > np.pi / 2).any()  # behind the lamp too
    with pytest.raises(EmotError, match="no site 'nope'"):
        targets.training(model, 1, 2, site="nope")


PROP = ('<body name="goalpost" pos="5 0 1"><geom size=".05"/><site name="flag" pos="0 0 .2"/>'
        '</body>')


def test_the_ring_is_around_the_character_and_its_site_in_the_world():
    """A fixed prop listed before the character is not the ring's centre, and a site on a
    body (whose position is in that body's frame, and which may move) is refused."""
    xml = (ROOT / "src" / "emot" / "characters" / "jumper.xml").read_text()
    with_prop = load_xml(xml.replace("<worldbody>", "<worldbody>" + PROP, 1))
    assert np.allclose(targets.centre(with_prop)[0], targets.centre(load("jumper").model)[0])
    assert np.array_equal(targets.held_out(with_prop), targets.held_out(load("jumper").model))
    with pytest.raises(EmotError, match="site 'flag' is on body 'goalpost'; a target to move"):
        targets.centre(with_prop, "flag")


def test_a_ring_too_small_for_the_training_targets_is_an_error_not_a_hang(model):
    with pytest.raises(EmotError, match="leaves no room for 4 training targets"):
        targets.training(model, 1, 4, radius=(0.0, 0.05))


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("generalize") / "run"
    config = cfg.RunConfig(generations=2, head=5, seed=2, duration=0.6, targets=3,
                           gep=GepConfig(population_size=8))
    runner.evolve(config, folder)
    return folder


def test_a_run_trains_on_its_seeds_targets(run, model):
    best = json.loads((run / "best.json").read_text())
    trained = [s["site_pos"]["target"] for s in best["fitness"]["scenarios"]]
    assert np.allclose(trained, targets.training(model, 2, 3))
    assert cfg.load(run / "config.toml").targets == 3


def test_evaluate_on_a_training_target_reproduces_the_recorded_motion(run):
    loaded, best = generalize.load(run)
    train = generalize.training_points(loaded)
    motion = generalize.motions(loaded, best, train[2:3])
    with np.load(run / "trajectory-s2.npz") as recorded:
        for field in runner.TRAJECTORY_FIELDS:
            assert np.array_equal(motion[field][0], recorded[field]), field
    result = generalize.evaluate(loaded, best, train)
    listed = json.loads((run / "best.json").read_text())["fitness"]["scenarios"]
    assert [r["measures"] for r in result] == [s["measures"] for s in listed]


def emot(*args):
    proc = subprocess.run([sys.executable, "-m", "emot.cli", *map(str, args)],
                          capture_output=True, text=True)
    return proc.returncode, proc.stdout, proc.stderr


def test_evaluate_command_writes_the_result_and_a_top_view(run, tmp_path):
    out = tmp_path / "ev.json"
    code, stdout, err = emot("evaluate", run, "--target", "1.2,-0.8", "--out", out)
    assert code == 0, err
    lines = stdout.splitlines()
    assert sum(line.startswith("held-out target") for line in lines) == 20
    assert any(line.startswith("yours target (1.20, -0.80)") for line in lines)
    result = json.loads(out.read_text())
    assert result["format"] == "emot-evaluation/1" and len(result["targets"]) == 21
    assert result["judged"] == 21 and result["held_out"] == 20
    limits = generalize.load(run)[0].task.quality
    for line, r in zip([x for x in lines if " target (" in x], result["targets"],
                       strict=True):  # why each failing target fails, by the task's limits
        bad = failing(r["measures"], limits) if r["success"] is False else {}
        assert ("motion quality fails: " + describe(bad, {}) in line) == bool(bad), line
    assert any("motion quality fails: " in line for line in lines)  # the fixture's do
    assert "motion quality, how many of the 21 fail each measure: " in stdout
    root = ET.fromstring(out.with_suffix(".svg").read_text())  # well-formed SVG
    assert len(root.findall("{http://www.w3.org/2000/svg}circle")) == 22  # + the start
    code, _, err = emot("evaluate", run, "--target", "1.2,-0.8", "--out", out)
    assert code == 2 and "exists; give --force" in err
    mine = tmp_path / "mine.json"
    mine.with_suffix(".svg").write_text("my figure")  # the top view beside it is checked too
    code, _, err = emot("evaluate", run, "--target", "1,1", "--no-held-out", "--out", mine)
    assert code == 2 and "mine.svg exists; give --force" in err
    assert mine.with_suffix(".svg").read_text() == "my figure" and not mine.exists()
    code, _, err = emot("evaluate", run, "--target", "1,1", "--out", tmp_path / "v.svg")
    assert code == 2 and "name the JSON" in err
    code, _, err = emot("evaluate", run, "--target", "east", "--no-held-out")
    assert code == 2 and "--target wants X,Y" in err


def test_failing_names_the_quality_measures_over_their_limits():
    measures = {"distance": 0.4, "still": 6.3, "tilt": 3.0, "penetration": 0.014,
                "chatter": 2.0}
    assert failing(measures, Thresholds()) == {"still": 6.3, "penetration": 0.014,
                                               "chatter": 2.0}  # at the limit fails
    assert failing(measures, Thresholds(still=None, penetration=0.02, chatter=None)) == {}
    assert describe(failing(measures, Thresholds(chatter=None)), {}) == \
        "still 6.300 rad/s, penetration 1.40 cm"


def test_the_report_shows_an_evaluation(run):
    from emot.export import report

    code, _, err = emot("evaluate", run, "--no-held-out", "--target", "1.6,0")
    assert code == 0, err
    page = report.render(run)
    assert "Other targets (emot evaluate)" in page and "of 1 targets reached" in page
    code, _, err = emot("evaluate", run, "--force")  # the held-out set: some fail quality
    assert code == 0, err
    ev = json.loads((run / "evaluation.json").read_text())
    limits = generalize.load(run)[0].task.quality
    counts = {}
    for r in ev["targets"]:
        assert r["quality_failed"] == (failing(r["measures"], limits)
                                       if r["success"] is False else {})
        for k in r["quality_failed"]:
            counts[k] = counts.get(k, 0) + 1
    assert counts
    line = ", ".join(f"{k} {n}" for k, n in sorted(counts.items(), key=lambda kv: -kv[1]))
    assert f"Motion quality, how many of the 20 fail each measure: {line}." in report.render(run)


def test_worst_aggregate_scores_a_controller_by_its_worst_target(tmp_path):
    from emot.run.sweep import key
    from emot.tasks.base import Context

    config = cfg.RunConfig(head=5, seed=2, duration=0.3, targets=3, aggregate="worst",
                           gep=GepConfig(population_size=6))
    run = runner.build(tmp_path / "r", config)
    pop = run.engine.init(np.random.default_rng(0)).population
    context = Context(1, 1)
    worst = run.evaluator.evaluate(pop, context)
    flat = {k: v.reshape(-1) for k, v in worst.measures.items()}
    each = run.task.standardized(flat, context).reshape(-1, 3)  # [individual, target]
    assert np.isfinite(each).all() and np.array_equal(worst.fitness, each.max(axis=1))
    mean = runner.build(tmp_path / "m", cfg.replace(config, aggregate="mean"))
    assert np.allclose(mean.evaluator.evaluate(pop, context).fitness, each.mean(axis=1))
    assert (each.max(axis=1) > each.mean(axis=1)).any()  # the two do differ here
    plain = cfg.replace(config, aggregate="mean")
    assert key(config) != key(plain) and cfg.loads(cfg.dumps(config)) == config
    old = "".join(line + "\n" for line in cfg.dumps(plain).splitlines()
                  if not line.startswith("aggregate"))  # a config.toml from before it
    assert "aggregate" in cfg.dumps(plain) and cfg.loads(old) == plain
    both = runner.build(tmp_path / "b", cfg.replace(config, aggregate="mean+worst"))
    assert np.allclose(both.evaluator.evaluate(pop, context).fitness,
                       (each.mean(axis=1) + each.max(axis=1)) / 2)
    with pytest.raises(EmotError, match="aggregate must be one of mean, worst, mean\\+worst"):
        cfg.replace(config, aggregate="median")


def test_the_average_of_mean_and_worst_prices_a_target_left_alone():
    """The case it is for: reaching two targets of four and leaving two alone beats even
    progress under the mean; under mean+worst even progress wins, as under the worst, but
    closing on one target that isn't the worst still counts (under the worst it doesn't)."""
    from emot.run.phenotypes import aggregate

    cases = np.array([[0.05, 0.05, 1.0, 1.0],   # half reached, half left alone
                      [0.6, 0.6, 0.6, 0.6],     # even progress everywhere
                      [0.5, 0.6, 0.6, 0.6],     # and closer to one
                      [0.0, 0.0, 0.0, np.inf]])  # a failed simulation
    mean, worst, both = (aggregate(cases, h) for h in ("mean", "worst", "mean+worst"))
    assert mean[0] < mean[1] and worst[1] < worst[0] and both[1] < both[0]
    assert worst[2] == worst[1] and both[2] < both[1]
    assert np.isinf(mean[3]) and np.isinf(worst[3]) and np.isinf(both[3])
    with pytest.raises(EmotError, match="aggregate must be one of"):
        aggregate(cases, "median")


def test_the_cli_names_every_aggregate():
    from emot.cli import build_parser

    evolve = build_parser()._subparsers._group_actions[0].choices["evolve"]
    choices = next(a.choices for a in evolve._actions if a.dest == "aggregate")
    assert tuple(choices) == cfg.AGGREGATES
