"""Two stages: a run that starts from a finished run's last population (`start_from`)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from emot.errors import EmotError
from emot.run import config as cfg
from emot.run import runner, start_from
from emot.run.sweep import key
from helpers import interrupted

TINY = cfg.replace(cfg.RunConfig(), generations=3, duration=0.5, gep_population_size=8,
                   keep_passing=False)


@pytest.fixture(scope="module")
def source(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("stage1") / "run"
    runner.evolve(TINY, folder)
    return folder


def _log(folder: Path) -> list[dict]:
    return [json.loads(line) for line in (folder / "log.jsonl").read_text().splitlines()]


def test_the_first_generation_is_the_sources_last(source, tmp_path):
    """One generation from the source's last population, under the same context (phase 1):
    the same fitness figures and the same delivered controller as the source's end."""
    second = tmp_path / "stage2"
    runner.evolve(cfg.replace(TINY, generations=1, start_from=str(source)), second)
    theirs, ours = _log(source)[-1], _log(second)[0]
    for name in ("best", "mean", "median", "best_normalized"):
        assert ours[name] == theirs[name], name
    a, b = (json.loads((f / "best.json").read_text()) for f in (source, second))
    assert a["genes"] == b["genes"]
    assert cfg.load_run(second).start_from == str(source)


def test_a_second_stage_is_deterministic_and_resumes_exactly(source, tmp_path):
    config = cfg.replace(TINY, seed=5, start_from=str(source), gep_mutation=0.05)
    whole = tmp_path / "whole"
    runner.evolve(config, whole)
    cut = interrupted(config, tmp_path / "cut", after=1)
    runner.resume(cut)
    assert (whole / "best.json").read_text() == (cut / "best.json").read_text()
    figures = ("generation", "best", "mean", "median", "best_measures")
    assert [{k: line[k] for k in figures} for line in _log(whole)] == \
        [{k: line[k] for k in figures} for line in _log(cut)]
    # the cut run's checkpoint after generation 1 holds its own state: the source's file
    # is not read again on resume
    assert cfg.load_run(cut).start_from == str(source)


def test_a_second_stage_needs_its_source_only_to_begin(source, tmp_path):
    """Resumed, found by its key and re-keyed after the source is gone: the run recorded
    what it started from (start_digest)."""
    copy = tmp_path / "copy"
    shutil.copytree(source, copy)
    config = cfg.replace(TINY, seed=7, start_from=str(copy))
    before = key(config)
    cut = interrupted(config, tmp_path / "cut", after=1)
    shutil.rmtree(copy)
    runner.resume(cut)
    stored = cfg.load_run(cut)
    assert stored.start_digest and key(stored) == before
    whole = tmp_path / "whole"
    runner.evolve(cfg.replace(TINY, seed=7, start_from=str(source)), whole)
    assert (whole / "best.json").read_text() == (cut / "best.json").read_text()
    shutil.copytree(whole, copy)  # another run where the source was: not the start recorded
    with pytest.raises(EmotError, match="not the one this config started from"):
        runner.evolve(stored, tmp_path / "again")


def test_function_symbols_are_the_same_functions(source, tmp_path):
    run = runner.build(tmp_path / "x", cfg.replace(TINY, functions=("+", "-", "*", "/", "I")))
    assert start_from.population(source, run.engine.spec, 8).size == 8


def test_what_does_not_fit_is_one_clear_error(source, tmp_path):
    def refused(**changes) -> str:
        with pytest.raises(EmotError) as err:
            runner.evolve(cfg.replace(TINY, **{"start_from": str(source), **changes}),
                          tmp_path / "never")
        assert not (tmp_path / "never").exists()  # refused before the folder is made
        return str(err.value)

    assert "its population 8, this run's 10" in refused(gep_population_size=10)
    assert "its functions (add, sub, mul, div, ifneg) are not this run's" in refused(
        functions=("add", "sub", "mul"))
    assert "its genomes do not fit this run's: its head 10, this run's 7" in refused(head=7)
    assert "constants per gene 10, this run's 4" in refused(constants=4)
    assert "no such folder" in refused(start_from=str(tmp_path / "nowhere"))
    assert "is the run's own folder" in refused(start_from=str(tmp_path / "never"))
    unfinished = interrupted(TINY, tmp_path / "unfinished", after=1)
    with pytest.raises(EmotError, match="not a finished run"):
        runner.evolve(cfg.replace(TINY, start_from=str(unfinished)), tmp_path / "never")


def test_the_command_line_takes_a_start(source, tmp_path):
    out = tmp_path / "cli"
    proc = subprocess.run([sys.executable, "-m", "emot.cli", "evolve", "jumper",
                           "--start-from", str(source), "--population", "9", "--out", str(out),
                           "--quiet"], capture_output=True, text=True)
    assert proc.returncode == 2 and "its population 8, this run's 9" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and not out.exists()


def test_the_sweep_key_is_what_it_starts_from_not_where(source, tmp_path):
    """The key counts the source's population, not its folder's path or its files: a copy,
    or a rerun on another thread count, is the same start; another population is not."""
    moved = tmp_path / "elsewhere"
    shutil.copytree(source, moved)
    here, there = (key(cfg.replace(TINY, start_from=str(f))) for f in (source, moved))
    assert here == there != key(TINY)
    rerun = tmp_path / "rerun"
    runner.evolve(cfg.replace(TINY, threads=1), rerun)
    assert key(cfg.replace(TINY, start_from=str(rerun))) == here
    other = tmp_path / "other"
    runner.evolve(cfg.replace(TINY, seed=3), other)
    assert key(cfg.replace(TINY, start_from=str(other))) != here


def test_runs_from_before_start_from_read_as_a_random_start(source, tmp_path):
    text = (source / "config.toml").read_text()
    old = tmp_path / "old"
    old.mkdir()
    (old / "config.toml").write_text("\n".join(line for line in text.splitlines()
                                               if not line.startswith("start_from")))
    assert cfg.load_run(old).start_from == "" and key(cfg.load_run(old)) == key(TINY)
