"""`emot evolve` / `emot resume` through the real console script."""

import json
import subprocess
import sys

import pytest

from helpers import own_character

QUICK = ["--population", "6", "--generations", "2", "--duration", "0.3", "--quiet",
         "--no-video", "--no-glb", "--no-report"]


def emot(*args, cwd=None):
    proc = subprocess.run([sys.executable, "-m", "emot.cli", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd)
    return proc.returncode, proc.stdout, proc.stderr


def test_evolve_madzia_end_to_end(tmp_path):
    code, out, err = emot("evolve", "madzia", *QUICK, "--out", tmp_path / "m")
    assert code == 0, err
    assert "best fitness" in out and "leg1_yaw =" in out
    best = json.loads((tmp_path / "m" / "best.json").read_text())
    assert len(best["genes"]) == 12


def test_evolve_then_config_reproduces(tmp_path):
    code, _, err = emot("evolve", "jumper", *QUICK, "--seed", "4", "--out", tmp_path / "a")
    assert code == 0, err
    code, _, err = emot("evolve", "--config", tmp_path / "a" / "config.toml", "--quiet",
                        "--out", tmp_path / "b")
    assert code == 0, err
    a, b = ((tmp_path / x / "best.json").read_text() for x in "ab")
    assert a == b


def test_stop_on_success_is_a_setting_of_the_run(tmp_path):
    code, _, err = emot("evolve", "jumper", *QUICK, "--stop-on-success", "--out",
                          tmp_path / "a")
    assert code == 0, err
    assert "stop_on_success = true" in (tmp_path / "a" / "config.toml").read_text()
    log = [json.loads(x) for x in (tmp_path / "a" / "log.jsonl").read_text().splitlines()]
    assert all(isinstance(line["successes"], int) for line in log)
    code, _, err = emot("evolve", "--resume", "--stop-on-success", "--out", tmp_path / "a")
    assert code == 2 and "drop --stop-on-success" in err


def test_keep_fittest_is_a_setting_of_the_run(tmp_path):
    code, _, err = emot("evolve", "jumper", *QUICK, "--keep-fittest", "--out", tmp_path / "a")
    assert code == 0, err
    assert "keep_passing = false" in (tmp_path / "a" / "config.toml").read_text()
    best = json.loads((tmp_path / "a" / "best.json").read_text())
    assert best["kept"]["rule"] == "the fittest of the last generation"
    code, _, err = emot("evolve", "--resume", "--keep-fittest", "--out", tmp_path / "a")
    assert code == 2 and "drop --keep-fittest" in err


def test_lexicase_is_a_setting_of_the_run(tmp_path):
    code, _, err = emot("evolve", "jumper", *QUICK, "--targets", "3", "--selection",
                        "lexicase", "--out", tmp_path / "a")
    assert code == 0, err
    assert 'selection = "lexicase"' in (tmp_path / "a" / "config.toml").read_text()
    code, _, err = emot("evolve", "--resume", "--selection", "lexicase", "--out",
                        tmp_path / "a")
    assert code == 2 and "drop --selection" in err


def _with_success(task, rule: str):
    task.write_text(task.read_text().replace("duration=0.3)", f"duration=0.3, success={rule})"))
    return task


def test_attempts_run_new_seeds_until_one_passes(tmp_path):
    model, task = own_character(tmp_path)
    _with_success(task, "lambda m: m['tilt'] < 0")  # never: every attempt runs
    code, out, err = emot("evolve", model, "--task", task, *QUICK, "--attempts", "2",
                          "--out", tmp_path / "r")
    assert code == 0, err
    assert "attempt 1 of 2 (seed 1) did not pass the task's success; attempt 2: seed 1001" \
        in out
    assert f"run: {tmp_path / 'r-attempt2'}" in out  # the summary is the last attempt's
    assert "seed = 1001" in (tmp_path / "r-attempt2" / "config.toml").read_text()
    assert "seed = 1\n" in (tmp_path / "r" / "config.toml").read_text()

    model, task = own_character(tmp_path, task_file="always.py")
    _with_success(task, "lambda m: m['tilt'] >= 0")  # always: the first attempt passes
    code, out, err = emot("evolve", model, "--task", task, *QUICK, "--attempts", "3",
                          "--out", tmp_path / "p")
    assert code == 0, err
    assert "did not pass" not in out and not (tmp_path / "p-attempt2").exists()


def test_attempts_need_a_success_test_and_a_free_folder(tmp_path):
    model, task = own_character(tmp_path)
    code, _, err = emot("evolve", model, "--task", task, *QUICK, "--attempts", "2",
                        "--out", tmp_path / "r")
    assert code == 2 and "attempts need a task with a success test" in err
    _with_success(task, "lambda m: m['tilt'] < 0")
    (tmp_path / "r-attempt2").mkdir()
    (tmp_path / "r-attempt2" / "mine.txt").write_text("keep me")
    code, _, err = emot("evolve", model, "--task", task, *QUICK, "--attempts", "2",
                        "--out", tmp_path / "r")
    assert code == 2 and "r-attempt2 already holds a run" in err
    assert not (tmp_path / "r").exists()  # refused before the first attempt ran
    code, _, err = emot("evolve", model, "--task", task, *QUICK, "--attempts", "0",
                        "--out", tmp_path / "z")
    assert code == 2 and "attempts must be a whole number >= 1" in err


def test_a_run_that_stops_on_success_says_so(tmp_path):
    model, task = own_character(tmp_path)
    task.write_text(task.read_text().replace(
        "duration=0.3)", "duration=0.3, success=lambda m: m['tilt'] >= 0)"))
    code, out, err = emot("evolve", model, "--task", task, *QUICK, "--stop-on-success",
                          "--out", tmp_path / "r")
    assert code == 0, err
    assert "generations: 1 (stopped at the first success)" in out
    assert "success: yes" in out


def test_own_character_and_task(tmp_path):
    model, task = own_character(tmp_path)
    code, out, err = emot("evolve", model, "--task", task, *QUICK, "--out", tmp_path / "run")
    assert code == 0, err
    assert "tilt" in out and "note" not in err  # the task's own character: nothing to say


def test_the_command_line_character_wins_with_a_note(tmp_path):
    """#18: one rule: the character given on the command line runs, and it says so when
    the task names another (here one that does not even exist)."""
    model, task = own_character(tmp_path, character="models/worm.xml")
    code, _, err = emot("evolve", model, "--task", task, *QUICK, "--out", tmp_path / "run")
    assert code == 0, err
    (note,) = [x for x in err.splitlines() if x.startswith("emot: note:")]
    assert "lamp.xml (as given), not the task's own models/worm.xml" in note


@pytest.mark.parametrize("args,message", [
    (["spider"], "no character 'spider'"),
    (["jumper", "--population", "1"], "population size must be at least 2"),
    (["jumper", "--generations", "0"], "generations must be at least 1"),
    (["jumper", "--head", "0"], "head length must be at least 1"),
    (["jumper", "--duration", "-1"], "duration must be positive"),
    (["jumper", "--task", "nope.py"], "no task"),
])
def test_bad_input_is_one_line(tmp_path, args, message):
    code, _, err = emot("evolve", *args, "--quiet", "--out", tmp_path / "r")
    assert code == 2, err
    assert message in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "r").exists()


def test_existing_run_is_not_overwritten(tmp_path):
    code, _, err = emot("evolve", "jumper", *QUICK, "--out", tmp_path / "r")
    assert code == 0, err
    before = (tmp_path / "r" / "best.json").read_text()
    code, _, err = emot("evolve", "jumper", *QUICK, "--seed", "9", "--out", tmp_path / "r")
    assert code == 2 and "already holds a run" in err
    assert (tmp_path / "r" / "best.json").read_text() == before
    code, out, err = emot("resume", tmp_path / "r", "--no-video", "--no-glb", "--no-report")
    assert code == 0 and "finished" in out and "nothing to resume" in out, err
    assert (tmp_path / "r" / "best.json").read_text() == before


def test_malformed_config(tmp_path):
    bad = tmp_path / "c.toml"
    bad.write_text("generations = [\n")
    code, _, err = emot("evolve", "--config", bad, "--quiet", "--out", tmp_path / "r")
    assert code == 2 and "not valid TOML" in err


def test_an_integrator_other_than_implicitfast_gets_a_note(tmp_path):
    from emot.sim.model import character_path

    xml = character_path("jumper").read_text()
    assert 'integrator="implicitfast"' in xml
    model, task = own_character(tmp_path, xml=xml.replace('integrator="implicitfast"', ""))
    code, _, err = emot("evolve", model, "--task", task, *QUICK, "--out", tmp_path / "run")
    assert code == 0, err
    assert "emot: note: the character's integrator is euler" in err
