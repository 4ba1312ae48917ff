"""Sweeps: cached per (config, seed), interrupted runs continue, the paper's driver end to end."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from emot.run import config as cfg
from emot.run import runner
from emot.run.sweep import key, run_sweep
from helpers import interrupted

ROOT = Path(__file__).resolve().parents[1]
TINY = cfg.replace(cfg.RunConfig(), generations=3, duration=0.5, gep_population_size=8)


def test_key_is_the_result_not_how_it_is_computed() -> None:
    assert key(TINY) == key(cfg.replace(TINY, threads=3, cache=False))
    assert key(TINY) != key(cfg.replace(TINY, seed=2))
    assert key(TINY) != key(cfg.replace(TINY, gep_mutation=0.02))


def test_another_mujoco_is_another_result(monkeypatch) -> None:
    """Other physics: the cached runs (all made with CACHED_MUJOCO) are not reused."""
    import mujoco

    from emot.run import sweep

    assert mujoco.__version__ == sweep.CACHED_MUJOCO  # pyproject pins it
    same = key(TINY)
    monkeypatch.setattr(mujoco, "__version__", "4.1.0")
    assert key(TINY) != same


def test_a_setting_added_later_keeps_the_runs_cached_before_it(tmp_path: Path) -> None:
    """keep_passing came after runs were cached: its value from before (false) is the
    identity those runs have, and a run folder's config.toml without it reads as false."""
    before = cfg.replace(TINY, keep_passing=False)
    assert key(before) != key(TINY)  # the new default is a new result
    stops = cfg.replace(TINY, stop_on_success=True)  # it keeps what it stops on either way
    assert key(stops) == key(cfg.replace(stops, keep_passing=False))
    text = cfg.dumps(before)
    old = "".join(line + "\n" for line in text.splitlines() if "keep_passing" not in line)
    assert "keep_passing" not in old and "keep_passing" in text
    (tmp_path / "config.toml").write_text(old)
    assert cfg.load_run(tmp_path) == before
    assert cfg.load(tmp_path / "config.toml") == TINY  # a config of your own: the defaults


def _same_result(a: dict, b: dict) -> None:
    assert a["key"] == b["key"]
    assert a["final"] == b["final"]
    def results(g: dict) -> dict:  # without the CPU time each generation took
        return {k: v for k, v in g.items() if k != "cpu_s"}

    assert results(a["generations"]) == results(b["generations"])


def test_cached_runs_are_not_run_again(tmp_path: Path) -> None:
    configs = [cfg.replace(TINY, seed=s) for s in (1, 2)]
    first = run_sweep(configs, tmp_path, workers=2)
    assert [s["config"]["seed"] for s in first] == [1, 2]
    assert first[0]["final"] != first[1]["final"]
    shutil.rmtree(tmp_path / "runs")  # only the summaries are needed from now on
    seen = []
    again = run_sweep(configs, tmp_path, on_done=lambda i, s: seen.append(i))
    assert sorted(seen) == [0, 1]
    assert not (tmp_path / "runs").exists()
    for a, b in zip(first, again, strict=True):
        _same_result(a, b)


def test_an_interrupted_run_continues_where_it_stopped(tmp_path: Path) -> None:
    config = cfg.replace(TINY, generations=4)
    (reference,) = run_sweep([config], tmp_path / "a", workers=1)

    def stop(line: dict) -> None:
        if line["generation"] == 2:
            raise KeyboardInterrupt

    folder = tmp_path / "b" / "runs" / key(config)
    with pytest.raises(KeyboardInterrupt):
        runner.evolve(config, folder, hooks=(stop,))
    assert not (folder / "best.json").exists()
    (continued,) = run_sweep([config], tmp_path / "b", workers=1)
    _same_result(reference, continued)


def test_paper_experiments_quick_mode(tmp_path: Path) -> None:
    """Every experiment of experiments/paper on tiny settings: runs, tables, figures."""
    script = ROOT / "experiments" / "paper" / "paper.py"
    out = subprocess.run([sys.executable, str(script), "--quick", "--root", str(tmp_path)],
                         capture_output=True, text=True, timeout=600, check=True).stdout
    for title in ("Fig. 7", "Figs. 8-9", "Fig. 10", "Phase", "Madzia", "Search budget"):
        assert f"### {title}" in out
    assert "not run" not in out
    assert "Test: one success rate along the row (3, 10): permutation test p = " in out
    assert "against the paper's 10/10: Fisher's exact p = " in out
    for name in ("fig7", "heads", "population", "phase", "madzia", "budget"):
        png = (tmp_path / "figures" / f"{name}.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    # 2 seeds x 5 distinct configurations: fig7's is also head 10, population 10 and P = 3
    assert len(list((tmp_path / "results").glob("*.json"))) == 10
    rerun = subprocess.run([sys.executable, str(script), "--quick", "--root", str(tmp_path),
                            "report"], capture_output=True, text=True, timeout=120, check=True)
    assert rerun.stdout.strip() == out[out.index("\n###"):].strip()


def test_runs_on_dask_workers_give_the_local_results(tmp_path: Path) -> None:
    import distributed

    configs = [cfg.replace(TINY, seed=s, head=4) for s in (3, 4)]
    local = run_sweep(configs, tmp_path / "local", workers=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = run_sweep(configs, tmp_path / "dask", executor=client.get_executor(),
                           threads=1)
    for a, b in zip(local, remote, strict=True):
        _same_result(a, b)
    assert len(list((tmp_path / "dask" / "results").glob("*.json"))) == 2


def test_a_run_asked_for_twice_runs_once(tmp_path: Path) -> None:
    seen = []
    out = run_sweep([TINY, cfg.replace(TINY, threads=2), cfg.replace(TINY, seed=9)], tmp_path,
                    workers=2, on_done=lambda i, s: seen.append(i))
    assert sorted(seen) == [0, 1, 2]
    assert out[0] is out[1] and out[0]["key"] != out[2]["key"]
    assert len(list((tmp_path / "runs").iterdir())) == 2


def test_ferreira_experiments_quick_mode() -> None:
    script = ROOT / "experiments" / "paper" / "ferreira.py"
    out = subprocess.run([sys.executable, str(script), "--quick"], capture_output=True,
                         text=True, timeout=300, check=True).stdout
    rows = [line.split("|") for line in out.splitlines() if line.startswith("| S")]
    assert [r[1].strip() for r in rows] == ["SR", "SI", "SI*"]
    for r in rows:
        assert r[2].strip() == "10"
        assert 0.0 <= float(r[3].split()[0]) <= 1.0
    assert float(rows[0][3].split()[0]) >= 0.8  # SR: Ferreira's 1.00, easily reached


JUMPER_COPY = "from emot.tasks.jumper import *  # noqa\n"


def test_rekey_files_a_reproduced_run_under_its_new_key_and_only_then(tmp_path: Path) -> None:
    from emot.run.sweep import rekey

    task = tmp_path / "hop.py"
    task.write_text(JUMPER_COPY)
    config = cfg.replace(TINY, task=str(task))
    first = run_sweep([config], tmp_path)[0]
    task.write_text("# a comment changes the key, not the result\n" + JUMPER_COPY)
    assert key(config) != first["key"]
    assert rekey(tmp_path, say=lambda _: None) == 1
    assert not (tmp_path / "results" / f"{first['key']}.json").exists()
    assert (tmp_path / "runs" / key(config) / "best.json").exists()
    again = run_sweep([config], tmp_path)[0]  # found, not run again
    assert again["rekeyed_from"] == [first["key"]]
    _same_result({**first, "key": key(config)}, again)

    moved_key = key(config)  # a score that changes the result: not reproduced, stays put
    task.write_text(JUMPER_COPY + "import dataclasses\n"
                    "TASK = dataclasses.replace(TASK, score=lambda m, c: 2 * m['distance'])\n")
    said = []
    assert rekey(tmp_path, say=said.append) == 0
    assert "not reproduced" in said[0]
    assert (tmp_path / "results" / f"{moved_key}.json").exists()


def test_a_sweep_never_touches_a_run_another_process_is_writing(tmp_path):
    """A second sweep over the same root (e.g. time_to_motion while quality.py runs) must
    not resume, delete or restart a run whose folder another process holds."""
    from emot.errors import EmotError
    from emot.run.runner import FolderLock
    from emot.run.sweep import run_one

    folder = interrupted(TINY, tmp_path / "runs" / key(TINY))
    before = {p.name: p.read_bytes() for p in folder.rglob("*") if p.is_file()}
    with FolderLock(folder), pytest.raises(EmotError, match="being run by another process"):
        run_one(TINY, str(tmp_path))
    assert {p.name: p.read_bytes() for p in folder.rglob("*") if p.is_file()} == before
