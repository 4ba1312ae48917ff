"""Many independent runs at once, cached per (config, seed): parameter sweeps and repeats.

Each run is keyed by a hash of its resolved config (seed included; the thread count and the
phenotype cache are left out, since neither changes a result). A finished run leaves
`results/KEY.json`, a small summary (per-generation fitness, final measures, success, wall
time); an unfinished one leaves its run folder `runs/KEY/` with a checkpoint, so a sweep that
was interrupted continues each run where it stopped. Runs go to worker processes on this
machine, or to any `concurrent.futures.Executor` (with Dask, `Client(address).get_executor()`),
whose workers need emot installed and the same task references.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import mujoco
import tomli_w

import emot.tasks as tasks_package
from emot.errors import EmotError
from emot.export.files import replacing
from emot.run import checkpoint, runner, start_from
from emot.run import config as cfg
from emot.sim.model import load
from emot.tasks.loader import PACKAGED, load_task

SUMMARY_FORMAT = "emot-sweep-run/1"
# the MuJoCo every cached run was made with: a run's key counts the version only when it
# differs, so those results are still found and another version's are run anew
CACHED_MUJOCO = "4.0.1"
Done = Callable[[int, dict[str, Any]], None]


def key(config: cfg.RunConfig) -> str:
    """Identity of a run's result: its config but how it is computed (threads, cache), the
    character's model text, the task's code and MuJoCo's version (when not CACHED_MUJOCO),
    so changing any of them runs it again. A run that stops on success keeps what it stops
    on either way: keep_passing changes nothing."""
    if config.stop_on_success:
        config = cfg.replace(config, keep_passing=False)
    same = cfg.to_dict(cfg.replace(config, threads=0, cache=True))
    for name, before in cfg.ADDED_LATER.items():
        if same[name] == before:
            del same[name]
    if config.start_from:  # what the run starts from, wherever its folder lies
        same.pop("start_digest", None)
        same["start_from"] = config.start_digest or start_from.digest(Path(config.start_from))
    task = load_task(config.task)
    h = hashlib.sha256(tomli_w.dumps(same).encode())
    h.update(load(config.character or task.character, task.senses).xml.encode())
    for source in _task_sources(config.task):
        h.update(source.read_bytes())
    if mujoco.__version__ != CACHED_MUJOCO:  # other physics, other results
        h.update(f"mujoco {mujoco.__version__}".encode())
    return h.hexdigest()[:16]


def _task_sources(ref: str) -> list[Path]:
    here = Path(tasks_package.__file__).parent
    own = here / f"{ref}.py" if ref in PACKAGED else Path(ref)
    return [own, here / "terms.py", here / "base.py"]


def run_one(config: cfg.RunConfig, root: str) -> dict[str, Any]:
    """Run (or continue) one run in `root/runs/KEY` and return its summary."""
    folder = Path(root) / "runs" / key(config)
    result = None
    if folder.exists() and runner.is_locked(folder):  # never touch a run another process
        raise EmotError(f"{folder} is being run by another process (the same sweep started "
                        "twice?); wait for it to end")
    if (folder / "best.json").exists():
        result = runner.load_run(folder)
    elif (folder / "checkpoint").exists():
        try:
            checkpoint.read(folder / "checkpoint")
        except EmotError:  # a checkpoint cut short by a kill before it was ever complete
            shutil.rmtree(folder)
        else:
            result = runner.resume(folder)
    if result is None:
        if folder.exists():
            shutil.rmtree(folder)
        result = runner.evolve(config, folder)
    return summarize(config, result)


def summarize(config: cfg.RunConfig, result: runner.RunResult) -> dict[str, Any]:
    log = result.log
    return {
        "format": SUMMARY_FORMAT,
        "key": key(config),
        "config": cfg.to_dict(cfg.replace(config, threads=0, cache=True)),
        "final": result.best["fitness"],
        "generations": {name: [line.get(name) for line in log]
                        for name in ("best", "best_adjusted", "mean_adjusted", "best_success",
                                     "cpu_s")},
        "best_measures": {name: [line["best_measures"][name] for line in log]
                          for name in log[0]["best_measures"]},
        "simulated": sum(line["simulated"] for line in log),
        "cache_hits": sum(line["cache_hits"] for line in log),
        "wall_s": sum(line["wall_s"] for line in log),
        "cpu_s": sum(line.get("cpu_s", 0.0) for line in log),
    }


def refresh(root: str | Path) -> int:
    """Rewrite the summaries of finished runs whose run folders are here (after the summary
    format gained fields); returns how many were rewritten."""
    root = Path(root)
    count = 0
    for path in sorted((root / "results").glob("*.json")):
        folder = root / "runs" / path.stem
        if (folder / "best.json").exists() and (folder / "config.toml").exists():
            config = cfg.load_run(folder)
            summary = summarize(config, runner.load_run(folder))
            if summary["key"] == path.stem and summary != json.loads(path.read_text()):
                _store(root, summary)
                count += 1
    return count


def rekey(root: str | Path, say: Callable[[str], None] = print) -> int:
    """File each finished run whose key changed (the task's or the model's text was edited)
    under its new key, if the code as it is now reproduces it (emot.run.verify); returns how
    many moved. A run that is not reproduced stays where it is, so the next sweep runs it
    again."""
    from emot.run.verify import reproduced

    root = Path(root)
    moved = 0
    for path in sorted((root / "results").glob("*.json")):
        folder = root / "runs" / path.stem
        if not (folder / "best.json").exists() or not (folder / "checkpoint").exists():
            continue
        new = key(cfg.load_run(folder))
        if new == path.stem:
            continue
        if (root / "results" / f"{new}.json").exists():
            say(f"{path.stem}: {new} is already there; left as it is")
            continue
        why = reproduced(folder)
        if why is not None:
            say(f"{path.stem}: not reproduced ({why}); a sweep runs it again")
            continue
        folder.rename(root / "runs" / new)
        summary = json.loads(path.read_text())
        summary["key"] = new
        summary["rekeyed_from"] = [*summary.get("rekeyed_from", []), path.stem]
        _store(root, summary)
        path.unlink()
        say(f"{path.stem} -> {new}: reproduced")
        moved += 1
    return moved


def cached(root: Path, config: cfg.RunConfig) -> dict[str, Any] | None:
    path = root / "results" / f"{key(config)}.json"
    if not path.exists():
        return None
    summary = json.loads(path.read_text())
    return summary if summary.get("format") == SUMMARY_FORMAT else None


def _store(root: Path, summary: dict[str, Any]) -> None:
    folder = root / "results"
    folder.mkdir(parents=True, exist_ok=True)
    with replacing(folder / f"{summary['key']}.json") as tmp:
        tmp.write_text(json.dumps(summary, indent=1) + "\n")


def _die_with_parent() -> None:
    """A worker ends when the sweep's process does (killed, not only interrupted): Linux's
    parent-death signal; elsewhere nothing (a worker then finishes its run first)."""
    import ctypes
    import signal
    import sys

    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGTERM))  # PR_SET_PDEATHSIG


def run_sweep(configs: Sequence[cfg.RunConfig], root: str | Path, *, workers: int = 0,
              executor: Executor | None = None, threads: int = 0,
              on_done: Done | None = None) -> list[dict[str, Any]]:
    """Summaries of every run in `configs` (same order), running only those not cached.

    Locally, `workers` processes (0: one per core) each simulate on `threads` threads (0: the
    cores shared among them). With `executor`, runs go to its workers instead.
    """
    root = Path(root).resolve()
    out: list[dict[str, Any] | None] = [cached(root, c) for c in configs]
    keys = [key(c) for c in configs]
    same: dict[str, list[int]] = {}  # a run asked for twice is run once
    for i, s in enumerate(out):
        if s is None:
            same.setdefault(keys[i], []).append(i)
        elif on_done:
            on_done(i, s)
    todo = [rows[0] for rows in same.values()]
    if not todo:
        return out  # type: ignore[return-value]
    cores = os.cpu_count() or 1
    own = executor is None
    if own:
        workers = min(workers or cores, len(todo))
        threads = threads or max(1, cores // workers)
        executor = ProcessPoolExecutor(workers, mp_context=get_context("spawn"),
                                       initializer=_die_with_parent)
    try:
        futures = {executor.submit(run_one, cfg.replace(configs[i], threads=threads),
                                   str(root)): i for i in todo}
        for future in as_completed(futures):
            summary = future.result()
            _store(root, summary)
            for i in same[keys[futures[future]]]:
                out[i] = summary
                if on_done:
                    on_done(i, summary)
    finally:
        if own:
            executor.shutdown(cancel_futures=True)
    return out  # type: ignore[return-value]
