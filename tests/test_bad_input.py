"""#14, round two: bad input is one line and exit 2; nothing the user had is lost."""

import json
import subprocess
import sys

import pytest

from emot.errors import EmotError
from emot.run import config as cfg
from emot.run import runner
from helpers import STAND_TASK, interrupted

QUICK = ["--population", "6", "--generations", "2", "--duration", "0.3", "--quiet",
         "--no-video", "--no-glb", "--no-report"]


def emot(*args):
    proc = subprocess.run([sys.executable, "-m", "emot.cli", *map(str, args)],
                          capture_output=True, text=True)
    return proc.returncode, proc.stdout, proc.stderr


def one_line(code: int, err: str) -> str:
    assert code == 2, err
    assert len(err.strip().splitlines()) == 1 and len(err) < 300, err
    return err


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    folder = tmp_path_factory.mktemp("runs") / "keep"
    code, _, err = emot("evolve", "jumper", *QUICK, "--out", folder)
    assert code == 0, err
    return folder


@pytest.mark.parametrize(("args", "message"), [
    (["--seed", "-1"], "seed must be >= 0"),
    (["--duration", "inf"], "finite number"),
    (["--duration", "1e9"], "would record"),
    (["--population", "10000000"], "would record"),
])
def test_force_validates_everything_before_deleting(finished, args, message):
    before = (finished / "best.json").read_text()
    code, _, err = emot("evolve", "jumper", *QUICK, *args, "--force", "--out", finished)
    assert message in one_line(code, err)
    assert (finished / "best.json").read_text() == before


def test_force_replaces_only_run_folders(tmp_path):
    site = tmp_path / "site"
    (site / "content").mkdir(parents=True)
    (site / "config.toml").write_text("title = 'my blog'\n")
    (site / "content" / "p1.md").write_text("precious")
    code, _, err = emot("evolve", "jumper", *QUICK, "--force", "--out", site)
    assert "not an emot run folder" in one_line(code, err)
    assert (site / "content" / "p1.md").read_text() == "precious"


def test_a_folder_being_written_is_refused(tmp_path):
    folder = tmp_path / "run"
    config = cfg.replace(cfg.RunConfig(), generations=2, duration=0.2, gep_population_size=6)
    seen = []

    def meanwhile(line):
        if not seen:
            with pytest.raises(EmotError, match="being written by another emot process"):
                runner.evolve(config, folder, force=True)
            seen.append(line["generation"])

    result = runner.evolve(config, folder, hooks=(meanwhile,))
    assert seen == [1] and result.finished
    assert (folder / "best.json").exists()


def test_controller_files_are_strict_json(tmp_path):
    """A run whose every fitness is infinite (its task says so) still writes JSON proper."""
    import dataclasses

    import numpy as np

    from emot.tasks.loader import load_task

    task = dataclasses.replace(load_task("jumper"), score=lambda m, c: np.full(
        m["distance"].shape, np.inf), success=None)
    folder = tmp_path / "run"
    result = runner.evolve(cfg.replace(cfg.RunConfig(), generations=1, duration=0.2,
                                       gep_population_size=6), folder, task=task)
    assert result.best["fitness"]["standardized"] == float("inf")  # in memory

    def refuse(name):
        raise AssertionError(f"{name} written")

    best = json.loads((folder / "best.json").read_text(), parse_constant=refuse)
    assert best["fitness"]["standardized"] is None
    for line in (folder / "log.jsonl").read_text().splitlines():
        assert json.loads(line, parse_constant=refuse)["best"] is None


def edit_best(folder, tmp_path, change):
    copy = tmp_path / "copy"
    subprocess.run(["cp", "-r", str(folder), str(copy)], check=True)
    best = json.loads((copy / "best.json").read_text())
    change(best)
    (copy / "best.json").write_text(json.dumps(best))
    return copy


@pytest.mark.parametrize(("change", "message"), [
    (lambda b: b.update(timestep=0), "timestep must be a positive"),
    (lambda b: b.update(duration=float("inf")), "duration must be a positive"),
    (lambda b: b.update(control_interval=0), "control_interval must be a whole number"),
    (lambda b: b.update(genes=[]), "genes must be a list"),
    (lambda b: b["genes"][0].update(expression=5), "genes must be a list"),
    (lambda b: b["genes"][0].update(actuator="nope"), "no actuator 'nope'"),
    (lambda b: b["genes"][0].update(expression="add(t)"), "is not allowed"),
    (lambda b: b["terminals"].update({"t": {"kind": "bogus"}}), "must be {kind: time}"),
    (lambda b: next(t for t in b["terminals"].values() if t["kind"] == "sensor").update(
        index=9999), "channels, not 10000"),
    (lambda b: b.update(duration=1e9), "would record"),
    (lambda b: b.update(files=5), "files must map file names"),
    # found by tests/test_fuzz_loaders.py: a dict as the model's name was an OSError
    (lambda b: b.update(model={"a" * 300: None}), "model must be the file name"),
    (lambda b: b.update(model="../model.xml"), "model must be the file name"),
])
def test_a_damaged_controller_file_is_named_on_replay(finished, tmp_path, change, message):
    copy = edit_best(finished, tmp_path, change)
    before = (copy / "trajectory.npz").read_bytes()
    code, _, err = emot("replay", copy, "--formats", "")
    assert message in one_line(code, err)
    assert (copy / "trajectory.npz").read_bytes() == before


def test_a_controller_is_refused_on_a_model_that_changed_since(finished, tmp_path):
    """best.json records the sha256 of the model.xml it was evolved on."""
    copy = edit_best(finished, tmp_path, lambda b: None)
    assert set(json.loads((copy / "best.json").read_text())["files"]) == {"model.xml"}
    model = copy / "model.xml"
    model.write_text(model.read_text().replace('rgba="', 'rgba=" ', 1))
    before = {p.name: p.read_bytes() for p in copy.iterdir() if p.is_file()}
    for command in (["replay", copy, "--formats", ""], ["report", copy, "--force"]):
        code, _, err = emot(*command)
        assert "changed since best.json was written" in one_line(code, err)
    assert before == {p.name: p.read_bytes() for p in copy.iterdir() if p.is_file()}


@pytest.mark.parametrize(("toml", "message"), [
    ('seed = "abc"', "seed must be a whole number"),
    ("seed = 1.5", "seed must be a whole number"),
    ("gep = 5", "gep must be a table"),
    ("[gep]\npopulation_size = 20.5", "population_size must be a whole number"),
    ("constants = 100000000", "the limits are"),
    ("head = " + "[" * 100_000 + "]" * 100_000, "nests too deep"),
])
def test_bad_settings_in_a_config_file(tmp_path, toml, message):
    (tmp_path / "c.toml").write_text(toml)
    code, _, err = emot("evolve", "--config", tmp_path / "c.toml", "--quiet", "--out",
                        tmp_path / "r")
    assert message in one_line(code, err)
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize(("args", "message"), [
    (["--workers", "0"], "--workers must be at least 1"),
    (["--resume", "--generations", "10", "--seed", "9"], "drop --generations, --seed"),
])
def test_flags_are_never_silently_ignored(finished, args, message):
    code, _, err = emot("evolve", "jumper", "--quiet", "--out", finished, *args)
    assert message in one_line(code, err)


def test_a_torn_last_log_line_does_not_block_resume(tmp_path):
    config = cfg.replace(cfg.RunConfig(), generations=3, duration=0.2, gep_population_size=6)
    folder = interrupted(config, tmp_path / "run", after=2)
    log = folder / "log.jsonl"
    log.write_text(log.read_text()[:-40])  # the kill cut the last line short
    result = runner.resume(folder)
    assert [x["generation"] for x in result.log] == [1, 2, 3]


@pytest.mark.parametrize(("csv", "message"), [
    ("x,y\n1,2\nnan,3\n", "line 3: a value is not finite"),
    ("x,y\n1,inf\n", "line 2: a value is not finite"),
    (",".join(f"c{i}" for i in range(40_000)) + ",y\n" + ",".join(["1"] * 40_001) + "\n",
     "do not fit the genome's int16 symbols"),
])
def test_bad_regression_data(tmp_path, csv, message):
    (tmp_path / "d.csv").write_text(csv)
    code, _, err = emot("regress", tmp_path / "d.csv", "--target", "y", "--runs", "1",
                        "--generations", "1")
    assert message in one_line(code, err)


def test_a_byte_order_mark_is_not_part_of_a_column_name(tmp_path):
    (tmp_path / "d.csv").write_text("\ufeffx,y\n1,2\n2,4\n3,6\n", encoding="utf-8")
    code, out, err = emot("regress", tmp_path / "d.csv", "--target", "y", "--runs", "1",
                          "--generations", "2", "--json")
    assert code == 0, err
    assert "\ufeff" not in out


def test_resume_runs_only_task_files_this_user_ran(tmp_path):
    """#14: a run folder names a task file; resuming someone else's would run their code.
    Your own task file, fixed since the run started, is yours: resume runs it."""
    import shutil

    text = STAND_TASK.replace("{character}", "jumper")
    mine = tmp_path / "mine" / "stand.py"
    mine.parent.mkdir()
    mine.write_text(text)
    config = cfg.replace(cfg.RunConfig(), task=str(mine), generations=3,
                         gep_population_size=6)
    folder = interrupted(config, tmp_path / "run")
    # someone else's folder: the same run, but naming a task file you never ran
    theirs = tmp_path / "theirs"
    shutil.copytree(folder, theirs)
    (theirs / "stand.py").write_text(text + "print('code someone else wrote')\n")
    toml = theirs / "config.toml"
    toml.write_text(toml.read_text().replace(str(mine), str(theirs / "stand.py")))
    from emot.run import checkpoint  # their checkpoint was written with their config

    ck = checkpoint.read(theirs / "checkpoint")
    checkpoint.write(theirs / "checkpoint", checkpoint.Checkpoint(
        ck.state, ck.rng_state, ck.last_log, checkpoint.digests(theirs)))
    code, _, err = emot("resume", theirs, "--quiet", "--no-video", "--no-glb", "--no-report")
    assert "have not run as it is now" in one_line(code, err) and "--trust" in err
    code, out, err = emot("resume", theirs, "--trust", "--quiet", "--no-video", "--no-glb",
                          "--no-report")
    assert code == 0 and "code someone else wrote" in out, err
    mine.write_text(text.replace("duration=0.3", "duration=0.3, description='fixed'"))
    code, _, err = emot("resume", folder, "--quiet", "--no-video", "--no-glb", "--no-report")
    assert code == 0, err


def _small_files(limit: int):
    """In the child: files may not grow past `limit` bytes (as a full disk refuses writes);
    SIGXFSZ ignored, so a write fails with an OSError instead of killing the process."""
    import resource
    import signal

    def apply():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    return apply


def test_a_full_disk_is_one_line_leaves_no_half_file_and_resume_completes(tmp_path):
    folder, clean = tmp_path / "full", tmp_path / "clean"
    args = ["evolve", "jumper", "--population", "6", "--generations", "2", "--duration", "1",
            "--quiet", "--no-video", "--no-glb", "--no-report"]  # trajectory.npz: ~70 kB
    proc = subprocess.run([sys.executable, "-m", "emot.cli", *args, "--out", str(folder)],
                          capture_output=True, text=True, preexec_fn=_small_files(50_000))
    err = one_line(proc.returncode, proc.stderr)
    assert "File too large" in err and str(folder) in err and "emot resume" in err
    assert not list(folder.glob(".tmp-*")) and not list(folder.glob("*.tmp"))
    assert not (folder / "best.json").exists()  # trajectory.npz failed: not finished
    code, _, err = emot("resume", folder, "--no-video", "--no-glb", "--no-report", "--quiet")
    assert code == 0, err
    code, _, err = emot(*args, "--out", clean)
    assert code == 0, err
    assert (folder / "best.json").read_text() == (clean / "best.json").read_text()


@pytest.mark.parametrize(("args", "message"), [
    (["regress", "data.csv", "--target", "y", "--mutation", "2"], "2 is not a rate in [0, 1]"),
    (["evolve", "jumper", "--generatons", "5"], "unrecognized arguments: --generatons"),
    (["export", "runs/x"], "--format"),
])
def test_bad_flags_are_one_line_too(tmp_path, args, message):
    code, out, err = emot(*args)
    assert message in one_line(code, err) and "--help" in err and out == ""
