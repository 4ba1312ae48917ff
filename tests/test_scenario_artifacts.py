"""#18: every scenario of a run is visible: its own trajectory file (with the sites where it
put them), replayed exactly, an animation of its own in the glb, a choice in the report's
player, `emot export --scenario K`."""

from __future__ import annotations

import dataclasses
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from emot import Scenario
from emot.export import gltf, report
from emot.export.replay import replay
from emot.export.trajectory import Trajectory, scenario_count
from emot.gep.algorithm import GepConfig
from emot.run import config as cfg
from emot.run import runner
from emot.tasks.loader import load_task
from helpers import chromium

ROOT = Path(__file__).resolve().parents[1]
VALIDATOR = ROOT / "tests" / "js" / "validate_gltf.mjs"
ARTIFACTS = ROOT / "test-artifacts"
AWAY = (-1.0, 0.5, 0.005)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("scenarios") / "run"
    task = dataclasses.replace(load_task("jumper"), duration=0.6,
                               scenarios=(Scenario(), Scenario({"target": AWAY})))
    config = cfg.RunConfig(generations=2, head=5, seed=4, gep=GepConfig(population_size=8))
    runner.evolve(config, folder, task=task)
    return folder


def test_each_scenario_has_its_own_trajectory_with_its_sites(run):
    assert scenario_count(run) == 2
    first, second = Trajectory.load(run, 0), Trajectory.load(run, 1)
    target = first.model.site("target").id
    assert np.allclose(second.model.site_pos[target], AWAY)
    assert not np.allclose(first.model.site_pos[target], AWAY)
    assert not np.array_equal(first.xpos, second.xpos)  # the lamp sees another target
    assert replay(run).same  # both reproduced by the portable controller alone


def test_replay_writes_a_differing_scenario_beside_its_file(run, tmp_path):
    copy = tmp_path / "copy"
    shutil.copytree(run, copy)
    with np.load(copy / "trajectory-s1.npz") as data:
        changed = {k: data[k] for k in data.files}
    changed["qpos"] = changed["qpos"] + 1e-3
    np.savez(copy / "trajectory-s1.npz", **changed)
    outcome = replay(copy)
    assert not outcome.same and "trajectory-s1.npz" in outcome.message
    assert (copy / "replay-s1.npz").exists() and not (copy / "replay.npz").exists()


def test_the_glb_has_one_animation_per_scenario_moving_the_target(run):
    doc = gltf.build([Trajectory.load(run, k) for k in range(2)], fps=50)
    assert [a.name for a in doc.animations] == ["scenario 0", "scenario 1"]
    node = [n.name for n in doc.nodes].index("target")
    for anim, want in zip(doc.animations, (None, AWAY), strict=True):
        (ch,) = [c for c in anim.channels if c.target.node == node]
        acc = doc.accessors[anim.samplers[ch.sampler].output]
        assert ch.target.path == "translation" and acc.count == 2
        if want is not None:
            blob = doc.binary_blob()
            view = doc.bufferViews[acc.bufferView]
            start = view.byteOffset + (acc.byteOffset or 0)
            values = np.frombuffer(blob[start:start + 24], np.float32)
            assert np.allclose(values[:3], want)
    if (ROOT / "tests" / "js" / "node_modules" / "gltf-validator").exists():
        path = gltf.write(run)
        result = json.loads(subprocess.run(["node", str(VALIDATOR), str(path)],
                                           capture_output=True, text=True, check=True).stdout)
        assert result["issues"]["numErrors"] == 0, result["issues"]["messages"]
        assert result["info"]["animationCount"] == 2


def test_export_picks_a_scenario(run, tmp_path):
    def emot(*args):
        return subprocess.run([sys.executable, "-m", "emot.cli", *map(str, args)],
                              capture_output=True, text=True)

    proc = emot("export", run, "--format", "bvh", "--scenario", "1", "--out", tmp_path / "s1.bvh")
    assert proc.returncode == 0, proc.stderr
    proc = emot("export", run, "--format", "bvh", "--scenario", "1")  # beside, not over, best.bvh
    assert proc.returncode == 0 and proc.stdout.strip() == str(run / "best-s1.bvh"), proc.stderr
    assert (run / "best-s1.bvh").read_bytes() == (tmp_path / "s1.bvh").read_bytes()
    proc = emot("export", run, "--format", "bvh", "--scenario", "2", "--out", tmp_path / "x.bvh")
    assert proc.returncode == 2 and "--scenario must be 0 to 1" in proc.stderr
    assert not (tmp_path / "x.bvh").exists()


def test_the_report_player_switches_scenarios(run):
    path = report.write(run)
    with chromium(path.as_uri()) as (page, errors, _):
        page.wait_for_function("window.emotPlayer !== undefined")
        options = page.locator("#scenario option").all_inner_texts()
        before = page.evaluate("window.emotPlayer.site('target')")
        page.select_option("#scenario", "1")
        page.wait_for_timeout(100)
        after = page.evaluate("window.emotPlayer.site('target')")
        chosen = page.evaluate("window.emotPlayer.scenario()")
        ARTIFACTS.mkdir(exist_ok=True)
        page.locator("#player").screenshot(path=str(ARTIFACTS / "report-scenario1.png"))
    assert errors == []
    assert len(options) == 2 and "target at (-1, 0.5)" in options[1]
    assert chosen == 1 and np.allclose(after, AWAY) and not np.allclose(before, AWAY)
