"""What several tests set up the same way: a user's own character and task, an interrupted
run, a Python snippet in a fresh interpreter, a page in headless Chromium."""

import contextlib
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from emot.sim import model as sim_model

STAND_TASK = ("from emot import Task\n"
              "def measure(trace):\n"
              "    return {'tilt': abs(1 - trace.sensor('base_up')[:, -1, 2])}\n"
              "TASK = Task(name='stand', character='{character}', measure=measure, "
              "duration=0.3)\n")


def filtered(name: str, tau: float = 0.02) -> sim_model.Character:
    """A packaged character with every motor's command low-passed (a servo's bandwidth)."""
    return sim_model.compile_spec(sim_model.low_pass(sim_model.load_spec(name), tau),
                                  f"{name}, filtered")


def own_character(folder: Path, task_file: str = "stand.py", character: str = "lamp.xml",
                  xml: str | None = None) -> tuple[Path, Path]:
    """A copy of the Jumper as the user's own MJCF (or `xml`) and a task file naming
    `character`: (character path, task path)."""
    model = folder / "lamp.xml"
    model.write_text(sim_model.character_path("jumper").read_text() if xml is None else xml)
    task = folder / task_file
    task.write_text(STAND_TASK.replace("{character}", character))
    return model, task


def interrupted(config, folder: Path, after: int = 1) -> Path:
    """`folder` holding a run stopped (as by Ctrl-C) after generation `after`."""
    from emot.run import runner

    def stop(line):
        if line["generation"] == after:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        runner.evolve(config, folder, hooks=(stop,))
    return folder


def fresh_python(code: str) -> str:
    """What `code` prints in a new interpreter (stripped)."""
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True).stdout.strip()


@contextlib.contextmanager
def chromium(url: str | None = None, viewport=(1100, 900)):
    """A page in headless Chromium (the real browser, software GL): yields (page, errors,
    requests), every console error and page error and every URL requested; opens `url`."""
    from playwright.sync_api import sync_playwright

    executable = shutil.which("chromium") or shutil.which("chromium-browser")
    if executable is None:
        pytest.fail("chromium is not installed: run `bash scripts/test.sh` (it installs it)")
    errors, requests = [], []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=executable, args=[
            "--no-sandbox", "--disable-gpu", "--disable-background-networking",
            "--use-angle=swiftshader", "--enable-unsafe-swiftshader"])
        page = browser.new_page(viewport={"width": viewport[0], "height": viewport[1]})
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("request", lambda r: requests.append(r.url))
        if url is not None:
            page.goto(url)
        try:
            yield page, errors, requests
        finally:
            browser.close()
