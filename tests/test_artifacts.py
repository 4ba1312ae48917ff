"""Exporters on a real (tiny) run: glb (Khronos validator), bvh (FK oracle), video (read
back), report (real headless Chromium), replay from the controller file alone."""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from emot.export import bvh, gltf, report, video
from emot.export.replay import replay
from emot.export.trajectory import Trajectory
from emot.gep.algorithm import GepConfig
from emot.run import config as cfg
from emot.run import runner
from helpers import chromium

ROOT = Path(__file__).resolve().parents[1]
VALIDATOR = ROOT / "tests" / "js" / "validate_gltf.mjs"
ARTIFACTS = ROOT / "test-artifacts"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("artifacts") / "run"
    config = cfg.RunConfig(generations=2, duration=1.0, head=5, seed=3,
                           gep=GepConfig(population_size=8))
    runner.evolve(config, folder)
    return folder


def test_glb_passes_the_khronos_validator(run):
    if not (ROOT / "tests" / "js" / "node_modules" / "gltf-validator").exists():
        pytest.fail("the glTF validator is not installed: run `bash scripts/test.sh` "
                    "(it runs npm ci in tests/js)")
    path = gltf.write(run)
    out = subprocess.run(["node", str(VALIDATOR), str(path)], capture_output=True, text=True,
                         check=True).stdout
    result = json.loads(out)
    assert result["issues"]["numErrors"] == 0, result["issues"]["messages"]
    assert result["info"]["animationCount"] == 1


def test_glb_structure(run):
    traj = Trajectory.load(run)
    doc = gltf.build(traj, fps=50)
    names = [n.name for n in doc.nodes]
    bodies = [traj.model.body(b).name for b in range(1, traj.model.nbody)]
    assert set(bodies) <= set(names) and "world (Z-up)" in names
    assert doc.scenes[0].nodes == [names.index("world (Z-up)")]
    anim = doc.animations[0]
    assert len(anim.channels) == 2 * len(bodies)
    assert {c.target.path for c in anim.channels} == {"translation", "rotation"}
    times = doc.accessors[anim.samplers[0].input]
    assert times.count == len(traj.sample(50)) and times.max[0] == pytest.approx(1.0)


def _bvh_world_positions(text, model):
    """Forward kinematics of a BVH file we wrote: world positions per joint per frame."""
    lines = text.splitlines()
    joints, parents, offsets, stack = [], [], [], []
    for line in lines[: lines.index("MOTION")]:
        words = line.split()
        if words[0] in ("ROOT", "JOINT"):
            joints.append(words[1])
            parents.append(stack[-1] if stack else -1)
        elif words[0] == "OFFSET" and len(joints) > len(offsets):
            offsets.append(np.array([float(v) for v in words[1:]]))
        elif words[0] == "{":
            stack.append(len(joints) - 1)
        elif words[0] == "}":
            stack.pop()
    frames = np.array([[float(v) for v in line.split()]
                       for line in lines[lines.index("MOTION") + 3:]])
    out = []
    for row in frames:
        rot, pos, k = {}, {}, 6
        for j, p in enumerate(parents):
            if p < 0:
                pos[j], rot[j] = row[:3], bvh.rotation_zxy(*row[3:6])
            else:
                pos[j] = pos[p] + rot[p] @ offsets[j]
                rot[j] = rot[p] @ bvh.rotation_zxy(*row[k:k + 3])
                k += 3
        out.append([pos[j] for j in range(len(joints))])
    return joints, np.array(out)


def test_bvh_reproduces_the_body_positions(run):
    traj = Trajectory.load(run)
    text = bvh.build(traj, fps=30)
    joints, world = _bvh_world_positions(text, traj.model)
    assert joints == ["base", "bearing", "leg_lower", "leg_upper", "head"]
    frames = traj.sample(30)
    assert world.shape[0] == len(frames)
    expected = traj.xpos[frames][:, 1:] @ bvh.C.T  # Z-up -> Y-up
    assert np.allclose(world, expected, atol=1e-5)


def test_bvh_end_sites_keep_the_last_segment(run):
    """#18: a leaf's End Site is where its geometry ends, not at its joint."""
    traj = Trajectory.load(run)
    text = bvh.build(traj, fps=30)
    end = text.split("End Site")[1].split("OFFSET")[1].split("\n")[0].split()
    offset = np.array([float(v) for v in end])
    head = traj.model.body("head").id
    geoms = np.flatnonzero(traj.model.geom_bodyid == head)
    reach = max(np.linalg.norm(traj.model.geom_pos[g]) + traj.model.geom_rbound[g]
                for g in geoms)
    assert 0.0 < np.linalg.norm(offset) <= reach + 1e-9
    assert np.allclose(offset, bvh.C @ bvh.end_site(traj.model, head))


@pytest.mark.parametrize("suffix", [".mp4", ".gif"])
def test_video_has_the_expected_frames(run, suffix, tmp_path):
    import imageio.v3 as iio

    path = video.write(run, tmp_path / f"best{suffix}", fps=20, width=320, height=240)
    images = iio.imread(path, index=None)
    assert images.shape[0] == 21  # 1 s at 20 fps, both ends included
    assert images.shape[1:3] == (240, 320)
    assert images.std() > 5  # not a blank picture
    if suffix == ".mp4":
        meta = iio.immeta(path, plugin="pyav") if _has_pyav() else iio.immeta(path)
        assert meta["fps"] == pytest.approx(20)


def _has_pyav():
    try:
        import av  # noqa: F401
    except ImportError:
        return False
    return True


def test_replay_from_the_controller_file_alone(run, tmp_path):
    copy = tmp_path / "run"
    copy.mkdir()
    for name in ("model.xml", "best.json", "trajectory.npz"):
        shutil.copy(run / name, copy / name)
    assert replay(copy).same


def test_replay_that_differs_never_overwrites(run, tmp_path):
    """#14: a replay that does not reproduce trajectory.npz is kept beside it."""
    import json
    import subprocess
    import sys

    copy = tmp_path / "run"
    shutil.copytree(run, copy)
    best = json.loads((copy / "best.json").read_text())
    best["genes"][0]["expression"] = "3.0"  # another controller: another motion
    (copy / "best.json").write_text(json.dumps(best))
    before = {p.name: p.read_bytes() for p in copy.iterdir() if p.is_file()}
    proc = subprocess.run([sys.executable, "-m", "emot.cli", "replay", str(copy)],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and "differs from trajectory.npz" in proc.stdout, proc.stderr
    assert {p.name: p.read_bytes() for p in copy.iterdir() if p.is_file()
            and p.name != "replay.npz"} == before
    assert (copy / "replay.npz").exists()
    proc = subprocess.run([sys.executable, "-m", "emot.cli", "export", str(copy), "--format",
                           "bvh", "--out", str(copy / "best.json")], capture_output=True,
                          text=True)
    assert proc.returncode == 2 and "exists; give --force" in proc.stderr
    assert (copy / "best.json").read_bytes() == before["best.json"]


def test_report_in_headless_chromium(run):
    path = report.write(run)
    with chromium(path.as_uri()) as (page, errors, requests):
        page.wait_for_function("window.emotPlayer !== undefined")
        duration = page.evaluate("window.emotPlayer.duration")
        t1 = page.evaluate("window.emotPlayer.time()")
        page.wait_for_timeout(400)
        t2 = page.evaluate("window.emotPlayer.time()")
        badges = page.locator(".badge").all()
        shown = {b.get_attribute("data-measure"): (b.get_attribute("class"), b.inner_text())
                 for b in badges}
        typeset = page.locator(".tex .katex").count()  # KaTeX rendered each formula
        fonts = page.evaluate("document.fonts.check('16px KaTeX_Main')")
        ARTIFACTS.mkdir(exist_ok=True)
        shot = page.locator("#player").screenshot(path=str(ARTIFACTS / "report-player.png"))
        page.screenshot(path=str(ARTIFACTS / "report.png"), full_page=True)
    assert errors == []
    assert requests == [path.as_uri()]  # the page itself, nothing else (fonts inlined)
    assert typeset == len(json.loads((run / "best.json").read_text())["genes"])
    assert fonts
    quality = json.loads((run / "best.json").read_text())["fitness"]["quality"]
    assert set(shown) == set(quality["values"])  # a badge per measure, pass/fail as judged
    for name, passed in quality["passed"].items():
        kind = {True: "pass", False: "fail", None: "info"}[passed]
        assert shown[name][0] == f"badge {kind}", name
    assert "cm" in shown["penetration"][1] and "°" in shown["tilt"][1]
    assert (t2 - t1) % duration > 0.1  # the animation plays (it loops at the end)
    import imageio.v3 as iio

    pixels = iio.imread(shot)
    assert pixels[..., :3].std() > 10  # the canvas shows something


def test_the_report_says_when_individuals_first_passed():
    line = {"best_adjusted": 0.5, "mean_adjusted": 0.4, "best": 1.0}
    log = [{**line, "generation": g, "successes": n} for g, n in ((1, 0), (2, 3), (3, 1))]
    assert report.passing_note(log) == (" Individuals passing the task's success: first at "
                                        "generation 2; 1 in the last generation.")
    assert "first at generation 2" in report.fitness_chart(log)
    assert "No individual passed" in report.passing_note([{**log[0]}])
    assert report.passing_note([{**line, "generation": 1}]) == ""  # a log without the count


def test_the_report_says_how_the_controller_was_kept():
    from emot.run import runner

    kept = {"generation": 37, "passes": True, "rule": runner.LAST_PASSING,
            "last_fittest": {"generation": 50, "passes": False, "standardized": 0.0123}}
    rows = dict(report.kept_rows({"kept": kept}))
    assert rows["kept"] == f"generation 37: {runner.LAST_PASSING}"
    assert rows["the last generation's fittest"] == ("fitness 0.0123 at generation 50: fails "
                                                     "the task's success")
    plain = {"generation": 50, "passes": True, "rule": runner.FITTEST}
    assert report.kept_rows({"kept": plain}) == [("kept", f"generation 50: {runner.FITTEST}")]
    assert report.kept_rows({}) == []  # a run from before "kept" was recorded
