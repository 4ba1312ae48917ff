"""kill -9 at a random moment of a real `emot evolve`; `emot resume` ends where an
uninterrupted run with the same seed ends."""

import json
import random
import signal
import subprocess
import sys
import time

import pytest

ARGS = ["evolve", "jumper", "--population", "12", "--generations", "6", "--duration", "1.0",
        "--seed", "5", "--quiet", "--no-video", "--no-glb", "--no-report", "--threads", "1"]


def emot(*args):
    return subprocess.run([sys.executable, "-m", "emot.cli", *map(str, args)],
                          capture_output=True, text=True)


def test_kill_9_then_resume_gives_the_same_best(tmp_path):
    straight = emot(*ARGS, "--out", tmp_path / "straight")
    assert straight.returncode == 0, straight.stderr
    expected = json.loads((tmp_path / "straight" / "best.json").read_text())
    wall = sum(json.loads(x)["wall_s"] for x in
               (tmp_path / "straight" / "log.jsonl").read_text().splitlines())
    folder = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "emot.cli", *ARGS, "--out", str(folder)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    # wait for the first checkpoint, then kill at a random moment of the evolution
    deadline = time.time() + 120
    while not (folder / "checkpoint" / "state.npz").exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(random.Random(7).uniform(0.0, wall * 0.8))
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    if (folder / "best.json").exists():
        pytest.skip("the run finished before the kill; nothing to resume")
    resumed = emot("resume", folder, "--quiet", "--no-video", "--no-glb", "--no-report")
    assert resumed.returncode == 0, resumed.stderr
    assert json.loads((folder / "best.json").read_text()) == expected
    log = [json.loads(x)["generation"] for x in (folder / "log.jsonl").read_text().splitlines()]
    assert log == list(range(1, 7))
