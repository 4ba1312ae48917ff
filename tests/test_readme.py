"""The README's own examples run (#18): its Python blocks and its task file, on small settings.

Blocks are taken from README.md as written; only the run length is shrunk (a wrapper around
`emot.evolve` / `emot.resume` adds small settings and switches the video off), so an example
that stops matching the API fails here.
"""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import emot
from emot.sim.model import character_path

README = Path(__file__).resolve().parents[1] / "README.md"
SMALL = {"population": 6, "generations": 2, "duration": 0.3}


def blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README.read_text(), re.S)


def task_file() -> str:
    (block,) = [b for b in blocks("python") if b.startswith("# my_task.py")]
    return block


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    for name in ("my_character.xml", "worm.xml"):
        shutil.copy(character_path("jumper"), tmp_path / name)
    (tmp_path / "my_task.py").write_text(task_file())
    (tmp_path / "worm_task.py").write_text(task_file().replace("my_character.xml", "worm.xml"))
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_the_task_file_example_evolves_from_the_command_line(workdir):
    (command,) = [b for b in blocks("sh") if "--task my_task.py" in b]
    args = command.split()[1:]  # `.venv/bin/emot evolve ...` -> through this interpreter
    proc = subprocess.run([sys.executable, "-m", "emot.cli", *args, "--population", "6",
                           "--generations", "2", "--duration", "0.3", "--quiet", "--no-video",
                           "--no-glb", "--no-report", "--out", "run"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "distance" in proc.stdout and "falls" in proc.stdout


def test_the_python_api_example_runs(workdir, monkeypatch):
    (block,) = [b for b in blocks("python") if b.startswith("import emot")]
    evolve, resume = emot.evolve, emot.resume

    def small_evolve(*args, **kwargs):
        return evolve(*args, **{**kwargs, **SMALL, "video": False})

    monkeypatch.setattr(emot, "evolve", small_evolve)
    monkeypatch.setattr(emot, "resume", lambda *a, **k: resume(*a, **{**k, "video": False}))
    exec(compile(block, "README.md", "exec"), {})  # the example as written
    assert (workdir / "runs" / "j1" / "best.json").exists()
    assert (workdir / "runs" / "j1" / "report.html").exists()


def test_the_regressor_example_runs(capsys):
    pytest.importorskip("sklearn")
    (block,) = [b for b in blocks("python") if "GepRegressor" in b]
    exec(compile(block, "README.md", "exec"), {})  # as written: the defaults fit it
    first = capsys.readouterr().out.splitlines()[0]
    assert float(first.split()[0]) > 0.9999
