"""The Python API mirrors the CLI: same names, same defaults, same run folder, same artifacts."""

import json
import subprocess
import sys

import pytest

import emot
from helpers import interrupted, own_character

QUICK = {"population": 6, "generations": 2, "duration": 0.3}
NO_ARTIFACTS = {"video": False, "glb": False, "report": False}


def test_evolve_takes_the_cli_names_and_gives_the_cli_result(tmp_path):
    api = emot.evolve("jumper", out=tmp_path / "api", seed=4, **QUICK, **NO_ARTIFACTS)
    cli = subprocess.run([sys.executable, "-m", "emot.cli", "evolve", "jumper", "--seed", "4",
                          "--population", "6", "--generations", "2", "--duration", "0.3",
                          "--quiet", "--no-video", "--no-glb", "--no-report", "--out",
                          str(tmp_path / "cli")], capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    assert api.finished and (tmp_path / "api" / "best.json").read_text() == \
        (tmp_path / "cli" / "best.json").read_text()
    assert (tmp_path / "api" / "config.toml").read_text() == \
        (tmp_path / "cli" / "config.toml").read_text()
    assert not (tmp_path / "api" / "best.mp4").exists()


def test_own_character_positional_and_task_keyword(tmp_path):
    model, task = own_character(tmp_path)
    result = emot.evolve(str(model), task=str(task),
                         out=tmp_path / "run", **QUICK, **NO_ARTIFACTS)
    assert set(result.best["fitness"]["measures"]) == {"tilt"}


def test_unknown_keyword_is_one_clear_error_listing_the_known_ones(tmp_path):
    with pytest.raises(emot.EmotError, match=r"unknown setting 'populaton'.*population"):
        emot.evolve("jumper", out=tmp_path / "x", populaton=5)
    assert not (tmp_path / "x").exists()
    with pytest.raises(emot.EmotError, match="unknown setting 'vidoe'"):
        emot.evolve("jumper", out=tmp_path / "x", vidoe=False)


def test_artifacts_progress_and_a_finished_run_completed_by_resume(tmp_path, capsys):
    folder = tmp_path / "run"
    result = emot.evolve("jumper", out=folder, progress=True, **QUICK, video=False, glb=False)
    assert "generation 2/2" in capsys.readouterr().err
    assert (folder / "report.html").exists() and not (folder / "best.glb").exists()
    (folder / "report.html").unlink()  # as if Ctrl-C hit while the artifacts were written
    again = emot.resume(folder, video=False)
    assert (folder / "report.html").exists() and (folder / "best.glb").exists()
    assert again.best == result.best and again.finished


def test_load_run_of_an_unfinished_run(tmp_path):
    from emot.run import config as cfg

    config = cfg.replace(cfg.RunConfig(), generations=3, duration=0.3, gep_population_size=6)
    folder = interrupted(config, tmp_path / "run", after=2)
    partial = emot.load_run(folder)
    assert not partial.finished and partial.best == {}
    assert [x["generation"] for x in partial.log] == [1, 2]
    done = emot.resume(folder, **NO_ARTIFACTS)
    assert done.finished and [x["generation"] for x in done.log] == [1, 2, 3]


def test_cli_resume_of_a_finished_run_says_what_to_do(tmp_path):
    folder = tmp_path / "run"
    emot.evolve("jumper", out=folder, **QUICK, **NO_ARTIFACTS)
    proc = subprocess.run([sys.executable, "-m", "emot.cli", "resume", str(folder),
                           "--no-video", "--no-glb", "--no-report"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "nothing to resume" in proc.stdout and "emot report" in proc.stdout
    log = [json.loads(x) for x in (folder / "log.jsonl").read_text().splitlines()]
    assert len(log) == 2  # nothing ran again


def test_one_name_for_the_task_in_folder_file_and_report(tmp_path, monkeypatch):
    """#18: the run folder, best.json and the report all use the Task's name."""
    monkeypatch.chdir(tmp_path)
    own_character(tmp_path, task_file="stand_task.py")
    result = emot.evolve("lamp.xml", task="stand_task.py", **QUICK, video=False, glb=False)
    assert result.folder.resolve() == (tmp_path / "runs" / "stand-seed1").resolve()
    assert result.best["task"] == "stand"
    assert "<title>emot report: stand - stand-seed1</title>" in \
        (result.folder / "report.html").read_text()


def test_attempts_through_the_api_write_the_artifacts_of_the_one_returned(tmp_path):
    from emot.tasks.base import Task

    never = Task(name="never", character="jumper", success=lambda m: m["distance"] < 0,
                 measure=lambda trace: {"distance": trace.sensor("base_pos")[:, -1, 0] * 0 + 1},
                 duration=0.3)
    result = emot.evolve(task=never, out=tmp_path / "r", attempts=2, **QUICK, video=False,
                         glb=False)
    assert result.folder == tmp_path / "r-attempt2" and result.best["fitness"]["success"] is False
    assert (tmp_path / "r-attempt2" / "report.html").exists()
    assert not (tmp_path / "r" / "report.html").exists()  # only the returned one's
    with pytest.raises(emot.EmotError, match="resume continues one run"):
        emot.evolve(out=tmp_path / "r", resume=True, attempts=2)


def test_the_character_named_runs_whatever_the_task_names(tmp_path):
    """The README's rule for a packaged name as well as an MJCF file: with another task,
    the character named is the one that runs (build notes the difference)."""
    from emot import api
    from emot.errors import EmotNote
    from emot.run import runner
    from emot.sim import model as sim_model

    _, task = own_character(tmp_path, character="models/worm.xml")
    assert api.run_config(None, "madzia", str(task)).character == "madzia"
    assert api.run_config(None, "jumper", "jumper").character == ""  # its own task
    assert api.run_config(None, "jumper", None).task == "jumper"
    with pytest.warns(EmotNote, match="the character is jumper .as given., not the task's"):
        run = runner.build(tmp_path / "r", api.run_config(None, "jumper", str(task)))
    assert run.character.xml == sim_model.load("jumper", run.task.senses).xml
    with pytest.raises(emot.EmotError, match=r"madzia\.xml: the task senses 'base_pos'"):
        runner.build(tmp_path / "r", api.run_config(None, "madzia", "jumper"))


def test_an_own_character_with_a_task_object(tmp_path):
    from emot.errors import EmotNote
    from emot.tasks.base import Task

    model, _ = own_character(tmp_path)
    stand = Task(name="stand", character="elsewhere.xml", duration=0.3,
                 measure=lambda trace: {"tilt": abs(1 - trace.sensor("base_up")[:, -1, 2])})
    with pytest.warns(EmotNote, match="lamp.xml"):
        result = emot.evolve(str(model), task=stand, out=tmp_path / "run", **QUICK,
                             **NO_ARTIFACTS)
    assert set(result.best["fitness"]["measures"]) == {"tilt"}
