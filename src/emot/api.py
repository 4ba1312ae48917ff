"""The curated Python API: evolve, resume, load_run."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from emot.run import config as cfg
from emot.run import runner
from emot.run.runner import Hook, RunResult
from emot.tasks.base import Task


def evolve(task: str | Task = "jumper", out: str | Path | None = None, *,
           config: cfg.RunConfig | None = None, force: bool = False,
           hooks: tuple[Hook, ...] = (), executor: Any = None, workers: int = 0,
           **overrides: Any) -> RunResult:
    """Evolve a controller and write a run folder; returns the result.

    `task` is a packaged task (`"jumper"`, `"madzia"`), a path to a task file, or a `Task`.
    `overrides` are RunConfig fields (`generations=20`, `seed=3`) or GepConfig fields with a
    `gep_` prefix (`gep_population_size=50`). `executor` (any concurrent.futures.Executor,
    e.g. `distributed.Client(address).get_executor()`) runs the simulations on its workers,
    each generation cut into `workers` chunks (say how many it has; 0: this machine's cores).
    """
    base = config or cfg.RunConfig()
    name = task.name if isinstance(task, Task) else str(task)
    config = cfg.replace(base, task=name, **overrides)
    folder = Path(out) if out is not None else runner.default_folder(config)
    return runner.evolve(config, folder, force=force, hooks=hooks,
                         task=task if isinstance(task, Task) else None, executor=executor,
                         workers=workers)


def resume(folder: str | Path, task: Task | None = None, hooks: tuple[Hook, ...] = (),
           executor: Any = None, workers: int = 0) -> RunResult:
    """Continue an interrupted run from its last checkpoint."""
    return runner.resume(Path(folder), hooks=hooks, task=task, executor=executor,
                         workers=workers)


def load_run(folder: str | Path) -> RunResult:
    """A finished run: its best controller (best.json content) and its log."""
    return runner.load_run(Path(folder))
