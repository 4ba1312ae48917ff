"""#16: play.html runs the evolved controller live in Chromium on MuJoCo's WebAssembly
build, from file://, with no request: it reaches the training target as the Python run
did, dragging the target changes what the controller reads, a constant changes the motion.

The fixture is the best of experiments/quality's Jumper seed 8 (Table 2, animator-grade)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from emot.export import play
from emot.export.replay import simulate
from helpers import chromium

ROOT = Path(__file__).resolve().parents[1]
RUN = ROOT / "tests" / "data" / "jumper-seed8"
ARTIFACTS = ROOT / "test-artifacts"


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    folder = tmp_path_factory.mktemp("play") / "run"
    shutil.copytree(RUN, folder)
    path = play.write(folder)
    with chromium(path.as_uri()) as (pg, errors, requests):
        pg.wait_for_function("window.emotPlay !== undefined", timeout=120_000)
        pg.evaluate("window.emotPlay.pause()")
        yield pg, errors, requests, path


def test_loads_offline_and_names_the_mujoco_it_runs(page):
    pg, errors, requests, path = page
    version = (ROOT / "src" / "emot" / "export" / "vendor" / "mujoco-wasm.version").read_text()
    assert pg.evaluate("window.emotPlay.version") == version.strip()
    assert version.strip() in pg.locator("body").inner_text()
    assert requests == [path.as_uri()] and errors == []


def test_live_motion_reaches_the_training_target_as_the_python_run(page):
    pg, errors, _, _ = page
    pg.evaluate("window.emotPlay.reset()")
    live = []
    for _ in range(200):  # 20 s in steps of 0.1 s
        pg.evaluate("window.emotPlay.advance(0.1)")
        live.append(pg.evaluate("window.emotPlay.root()"))
    live = np.array(live)
    frames = simulate(RUN)
    at = np.searchsorted(frames["time"], np.arange(1, 201) * 0.1 - 1e-9)  # the same instants
    assert np.allclose(frames["time"][at], np.arange(1, 201) * 0.1)
    python = frames["xpos"][at, 1]
    target = np.array(pg.evaluate("window.emotPlay.site()"))
    start = np.hypot(*frames["xpos"][0, 1, :2] - target[:2])
    assert np.hypot(*(live[-1, :2] - target[:2])) < 0.10 * start
    gap = np.max(np.linalg.norm(live - python, axis=1))
    assert gap < 0.01, gap  # measured: about 1e-5 m over 20 s (MuJoCo 3.14 wasm vs 4.0.1)
    ARTIFACTS.mkdir(exist_ok=True)
    pg.evaluate("window.emotPlay.advance(0)")
    pg.wait_for_timeout(100)
    pg.locator("#view").screenshot(path=str(ARTIFACTS / "play-end.png"))
    assert errors == []


def test_dragging_the_target_changes_what_the_controller_reads(page):
    pg, errors, _, _ = page
    pg.evaluate("window.emotPlay.reset()")
    before = pg.evaluate("window.emotPlay.terminals()")
    box = pg.locator("#view canvas").bounding_box()
    pg.mouse.move(box["x"] + 0.3 * box["width"], box["y"] + 0.7 * box["height"])
    pg.mouse.down()
    pg.mouse.move(box["x"] + 0.2 * box["width"], box["y"] + 0.8 * box["height"], steps=5)
    pg.mouse.up()
    after = pg.evaluate("window.emotPlay.terminals()")
    site = pg.evaluate("window.emotPlay.site()")
    assert not np.allclose(site[:2], [1.6, 0.0])
    assert before["target[0]"] != after["target[0]"] or before["target[1]"] != after["target[1]"]
    pg.wait_for_timeout(100)
    pg.locator("#view").screenshot(path=str(ARTIFACTS / "play-dragged.png"))
    pg.evaluate("window.emotPlay.setTarget(1.6, 0)")
    assert errors == []


def test_editing_a_constant_changes_the_motion(page):
    pg, errors, _, _ = page

    def end_after(seconds):
        pg.evaluate("window.emotPlay.reset()")
        pg.evaluate(f"window.emotPlay.advance({seconds})")
        return np.array(pg.evaluate("window.emotPlay.root()"))

    same = end_after(5.0)
    gene, constants = next((g, c) for g in range(4)
                           if (c := pg.evaluate(f"window.emotPlay.constants({g})")))
    slot, value = constants[0]
    pg.evaluate(f"window.emotPlay.setConstant({gene}, {slot}, {value + 2.0})")
    changed = end_after(5.0)
    pg.evaluate(f"window.emotPlay.setConstant({gene}, {slot}, {value})")
    assert np.allclose(end_after(5.0), same)  # put back: the same motion again
    assert not np.allclose(changed, same)
    assert errors == []


def test_play_command_writes_and_never_overwrites_without_force(tmp_path):
    folder = tmp_path / "run"
    shutil.copytree(RUN, folder)
    out = tmp_path / "p.html"
    out.write_text("mine")
    proc = subprocess.run([sys.executable, "-m", "emot.cli", "play", str(folder), "--out",
                           str(out)], capture_output=True, text=True)
    assert proc.returncode == 2 and "exists; give --force" in proc.stderr
    assert out.read_text() == "mine"
    proc = subprocess.run([sys.executable, "-m", "emot.cli", "play", str(folder)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert (folder / "play.html").stat().st_size > 3_000_000  # the wasm is inside


def test_the_page_starts_where_the_recorded_scenario_did(tmp_path, page):
    """A run over several targets (or from perturbed starts) lists its scenarios in best.json
    and records the first: the page moves the target there, draws its marker there and starts
    from that pose, and its live motion is the Python replay's (emot replay's semantics)."""
    folder = tmp_path / "run"
    shutil.copytree(RUN, folder)
    best = json.loads((folder / "best.json").read_text())
    model = play.mujoco.MjModel.from_xml_path(str(folder / "model.xml"))
    z = float(model.site_pos[model.site("target").id][2])
    qpos = play.mujoco.MjData(model).qpos.copy()
    qpos[2] += 0.01  # a start a centimetre higher
    best["fitness"]["scenarios"] = [{"site_pos": {"target": [-0.7, 1.1, z]},
                                     "start_qpos": qpos.tolist()}]
    (folder / "best.json").write_text(json.dumps(best))
    python = simulate(folder)  # the scenario best.json lists, in plain MuJoCo
    data = play.page_data(folder)
    assert data["start"]["qpos"] == qpos.tolist()
    marker = next(s for s in data["shapes"] if s["name"] == "target")
    assert marker["pos"] == (-0.7, 1.1, z)
    pg = page[0].context.browser.new_page()  # the module's browser: one Playwright a thread
    errors = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.goto(play.write(folder).as_uri())
    pg.wait_for_function("window.emotPlay !== undefined", timeout=120_000)
    pg.evaluate("window.emotPlay.pause()")
    pg.evaluate("window.emotPlay.reset()")
    assert pg.evaluate("window.emotPlay.site()") == [-0.7, 1.1, z]
    assert pg.evaluate("window.emotPlay.marker()") == [-0.7, 1.1, z]
    live = [pg.evaluate("window.emotPlay.root()")]
    for _ in range(10):  # the first second, in steps of 0.1 s
        pg.evaluate("window.emotPlay.advance(0.1)")
        live.append(pg.evaluate("window.emotPlay.root()"))
    pg.close()
    assert errors == []
    at = np.searchsorted(python["time"], np.arange(11) * 0.1 - 1e-9)
    # measured: 1e-12 m (MuJoCo 3.x wasm vs 4.0.1 before the hop's chaos parts them)
    assert np.max(np.abs(np.array(live) - python["xpos"][at, 1])) < 1e-6


def test_a_push_moves_the_character(page):
    pg, errors, _, _ = page

    def after(push: bool):
        pg.evaluate("window.emotPlay.reset()")
        if push:
            pg.click("#push")
        pg.evaluate("window.emotPlay.advance(0.5)")
        return np.array(pg.evaluate("window.emotPlay.root()"))

    assert np.linalg.norm(after(True) - after(False)) > 1e-3
    assert errors == []


def test_the_pages_functions_are_the_engines_bit_for_bit(page):
    """Every primitive of emot.gep.primitives has its twin in the player's FUNCTIONS table,
    and Chromium computes what the engine does on the registration samples, near the
    guards (1e-9, 50, 1e15) and at random: the live motion is the run's only if so."""
    from emot.gep.primitives import PRIMITIVES

    text = (Path(play.__file__).parent / "play_template.html").read_text()
    table = re.search(r"const FUNCTIONS = (\{.*?\n\});", text, re.S).group(1)
    rng = np.random.default_rng(7)
    samples = [0.0, -1.0, -2.5, -1e6, 1.0, 2.5, 1e6, 1e-9, -1e-9, 2e-9, 50.0, 51.0, 1e15,
               -1e16, *rng.normal(0, 4, 40)]
    cases = [[float(rng.choice(samples)) for _ in range(3)] for _ in range(300)]
    pg, errors, _, _ = page  # the module's browser: one sync Playwright at a time
    names = pg.evaluate(f"Object.keys({table})")
    script = ("([cases, arity]) => { const F = " + table + "; return Object.keys(arity)"
              ".map((n) => cases.map((c) => F[n](...c.slice(0, arity[n])))); }")
    got = pg.evaluate(script, [cases, {p.name: p.arity for p in PRIMITIVES}])
    assert sorted(names) == sorted(p.name for p in PRIMITIVES)
    for p, values in zip(PRIMITIVES, got, strict=True):
        for c, value in zip(cases, values, strict=True):
            # playwright hands integral values over as int: compare as doubles
            assert float(value) == p.scalar(*c[: p.arity]), (p.name, c)
    assert errors == []
