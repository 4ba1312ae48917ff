"""The curated Python API: the CLI's jobs with the CLI's names and defaults.

`emot.evolve("worm.xml", task="worm_task.py", population=30, generations=20, video=False)`
is `emot evolve worm.xml --task worm_task.py --population 30 --generations 20 --no-video`:
the same config, the same run folder, the same artifacts at the end. The CLI is a thin layer
over these functions.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path
from typing import Any

from emot.errors import EmotError
from emot.run import config as cfg
from emot.run import runner
from emot.run.runner import Hook, RunResult
from emot.tasks.base import Task
from emot.tasks.loader import PACKAGED, load_task

# the CLI's option names -> RunConfig fields (gep_ prefix: GepConfig fields)
_CLI_NAMES = {"population": "gep_population_size", "generations": "generations",
              "head": "head", "seed": "seed", "duration": "duration", "threads": "threads",
              "cache": "cache", "selection": "gep_selection"}
ARTIFACTS = {"video": "mp4", "glb": "glb", "report": "report"}  # opt-out flags -> formats


def known_settings() -> list[str]:
    """Every keyword `evolve` takes as a setting."""
    fields = {f.name for f in dataclasses.fields(cfg.RunConfig)} - {"gep", "task", "character"}
    gep = {f"gep_{f.name}" for f in dataclasses.fields(cfg.GepConfig)}
    return sorted(set(_CLI_NAMES) | fields | gep)


def settings(**given: Any) -> dict[str, Any]:
    """The CLI's names (and RunConfig / gep_ GepConfig fields) as `cfg.replace` changes;
    an unknown name is one EmotError listing the known ones."""
    known = known_settings()
    out = {}
    for name, value in given.items():
        if name not in known:
            raise EmotError(f"unknown setting {name!r}; known: {', '.join(known)}")
        out[_CLI_NAMES.get(name, name)] = value
    return out


def resolve(base: cfg.RunConfig, character: str | None, task: str | None,
            task_object: bool = False, **given: Any) -> cfg.RunConfig:
    """The run's config from the CLI's arguments: a packaged name (the character, and its
    task unless another is given) or an MJCF file (then a task is needed: a file, or
    `task_object` when it is a Task given apart); the character given is the one that runs,
    whatever the task names; paths made absolute."""
    resolved_character = None
    if character:
        if character in PACKAGED:
            if not (task or task_object):
                task = character
            elif task != character:  # another task: it runs on the character given
                resolved_character = character
        elif character.endswith(".xml"):
            if not (task or task_object):
                raise EmotError(f"{character}: a character of your own needs a task: "
                                "--task my_task.py")
            path = Path(character)
            if not path.is_file():
                raise EmotError(f"{character}: no such file (looked at {path.resolve()})")
            resolved_character = str(path.resolve())
        else:
            raise EmotError(f"no character {character!r}: give one of "
                            f"{', '.join(PACKAGED)} or an MJCF file (.xml)")
    if task and task not in PACKAGED:
        task = str(Path(task).resolve())
    return cfg.replace(base, task=task, character=resolved_character, **settings(**given))


def evolve(character: str | None = None, task: str | Task | None = None, *,
           out: str | Path | None = None, config: str | Path | cfg.RunConfig | None = None,
           force: bool = False, resume: bool = False, video: bool = True, glb: bool = True,
           report: bool = True, progress: bool = False, hooks: tuple[Hook, ...] = (),
           executor: Any = None, workers: int = 0, trust: bool = False,
           attempts: int = 1, **given: Any) -> RunResult:
    """Evolve a controller, write the run folder and its artifacts; returns the result.

    `character`: a packaged name (`"jumper"`, `"madzia"`: its own task too) or an MJCF file
    (then give `task`). `task`: a packaged task, a task file, or a `Task`. Settings take the
    CLI's names (`population`, `generations`, `head`, `seed`, `duration`, `threads`,
    `cache`) or any RunConfig field, or a GepConfig field with a `gep_` prefix. `video`,
    `glb`, `report`: the artifacts written at the end. `progress`: the CLI's progress
    output on stderr. `executor` (any concurrent.futures.Executor, e.g. a Dask client's)
    simulates on its workers, in `workers` chunks a generation (0: this machine's cores).
    `attempts`: up to this many independent runs until one passes the task's success
    (`run_attempts`); the result is the one that passed, or the last. `fixed={"k3": "-5 *
    k3"}` holds those actuators' programs as written (`--fix`). `resume=True` continues the
    run in `out` as its config.toml says (no settings beside it).
    """
    given_task = task if isinstance(task, Task) else None
    conf = run_config(config, character, None if given_task else task,
                      task_object=given_task is not None, **given)
    if given_task is not None:
        conf = cfg.replace(conf, task=given_task.name)
    folder = Path(out) if out is not None else runner.default_folder(conf, given_task)
    if resume:
        if attempts != 1:
            raise EmotError("resume continues one run; attempts apply to a new one")
        if given or config is not None:  # as the CLI's --resume: nothing given is ignored
            names = sorted(given) + (["config"] if config is not None else [])
            raise EmotError(f"resume continues the run as its config.toml says; drop "
                            f"{', '.join(names)} (or start a new run in another folder)")
        return _resume(folder, given_task, video, glb, report, progress, hooks, executor,
                       workers, trust)
    result = run_attempts(conf, folder, attempts, force, given_task, progress, hooks,
                          executor, workers)
    write_artifacts(result.folder, video=video, glb=glb, report=report)
    return result


ATTEMPT_STRIDE = 1000  # attempt k (from 0) of seed s runs seed s + ATTEMPT_STRIDE * k


def attempt_folder(folder: Path, k: int) -> Path:
    """Where attempt k (from 0) runs: the folder itself, then FOLDER-attempt2, ..."""
    return folder if k == 0 else folder.with_name(f"{folder.name}-attempt{k + 1}")


def run_attempts(config: cfg.RunConfig, folder: Path, attempts: int = 1, force: bool = False,
                 task: Task | None = None, progress: bool = False, hooks: tuple[Hook, ...] = (),
                 executor: Any = None, workers: int = 0,
                 say: Callable[[str], None] = lambda _: None) -> RunResult:
    """Up to `attempts` independent runs (seeds seed, seed + 1000, ...; folders `folder`,
    FOLDER-attempt2, ...), one after another until one passes the task's success: restarts
    buy a good motion for less CPU than a larger population (experiments/quality,
    attempts.py). Returns the run that passed, or the last one."""
    if not isinstance(attempts, int) or isinstance(attempts, bool) or attempts < 1:
        raise EmotError(f"attempts must be a whole number >= 1, not {attempts!r}")
    if attempts > 1 and (task or load_task(config.task)).success is None:
        raise EmotError("attempts need a task with a success test (Task(success=...)): "
                        "an attempt ends the search when its controller passes")
    folders = [attempt_folder(Path(folder), k) for k in range(attempts)]
    for path in folders[1:]:  # refuse before the first attempt runs, as a single run does
        if path.exists() and any(path.iterdir()) and not force:
            raise EmotError(f"{path} already holds a run; --force replaces it, or choose "
                            "another --out")
    for k, path in enumerate(folders):
        conf = cfg.replace(config, seed=config.seed + ATTEMPT_STRIDE * k)
        result = run(conf, path, force, task, progress, hooks, executor, workers)
        if result.best["fitness"]["success"] or k + 1 == attempts:
            break
        say(f"attempt {k + 1} of {attempts} (seed {conf.seed}) did not pass the task's "
            f"success; attempt {k + 2}: seed {conf.seed + ATTEMPT_STRIDE} in "
            f"{folders[k + 1]}")
    return result


def run_config(config: str | Path | cfg.RunConfig | None, character: str | None,
               task: str | None, task_object: bool = False, **given: Any) -> cfg.RunConfig:
    """The config a run would use: a config file or object (default: the paper's), the
    character and task (`task_object`: a Task is given apart), and the settings given."""
    base = cfg.load(Path(config)) if isinstance(config, str | Path) else (
        config or cfg.RunConfig())
    return resolve(base, character, task, task_object, **given)


def run(config: cfg.RunConfig, folder: Path, force: bool = False, task: Task | None = None,
        progress: bool = False, hooks: tuple[Hook, ...] = (), executor: Any = None,
        workers: int = 0) -> RunResult:
    """Evolve to the end in `folder` (no artifacts): what `evolve` does before them."""
    from emot.progress import Progress

    with Progress(config.generations, quiet=not progress) as bar:
        return runner.evolve(config, folder, force=force, hooks=(*hooks, bar.update),
                             task=task, executor=executor, workers=workers)


def resume(folder: str | Path, task: Task | None = None, *, video: bool = True,
           glb: bool = True, report: bool = True, progress: bool = False,
           hooks: tuple[Hook, ...] = (), executor: Any = None, workers: int = 0,
           trust: bool = False) -> RunResult:
    """Continue an interrupted run from its last checkpoint, then write its artifacts. A
    finished run is not run again: only the artifacts it lacks are written. A task file
    the run names is run only if you ran that very file before, or with `trust=True`."""
    return _resume(Path(folder), task, video, glb, report, progress, hooks, executor, workers,
                   trust)


def _resume(folder: Path, task: Task | None, video: bool, glb: bool, report: bool,
            progress: bool, hooks: tuple[Hook, ...], executor: Any, workers: int,
            trust: bool) -> RunResult:
    if finished(folder):  # complete what a Ctrl-C during the artifacts may have left out
        write_artifacts(folder, video=video, glb=glb, report=report, missing_only=True)
        return runner.load_run(folder)
    result = continue_run(folder, task, progress, hooks, executor, workers, trust)
    write_artifacts(result.folder, video=video, glb=glb, report=report)
    return result


def finished(folder: Path) -> bool:
    """Whether the run in `folder` has evolved to its end (best.json is written last)."""
    return (Path(folder) / "best.json").exists()


def continue_run(folder: Path, task: Task | None = None, progress: bool = False,
                 hooks: tuple[Hook, ...] = (), executor: Any = None, workers: int = 0,
                 trust: bool = False) -> RunResult:
    """Evolve an interrupted run from its checkpoint to the end (no artifacts)."""
    from emot.progress import Progress

    config = cfg.load_run(folder) if (folder / "config.toml").exists() else None
    with Progress(config.generations if config else 0, quiet=not progress) as bar:
        return runner.resume(folder, hooks=(*hooks, bar.update), task=task,
                             executor=executor, workers=workers, trust_task=trust)


def write_artifacts(folder: Path, video: bool = True, glb: bool = True, report: bool = True,
                    missing_only: bool = False,
                    announce: Callable[[Path], None] | None = None) -> list[Path]:
    """The default artifacts of a finished run (best.mp4, best.glb, report.html), unless
    switched off; with `missing_only`, only those not there yet. `announce` is told each
    path as it is written."""
    from emot.export.artifacts import default_path, export

    wanted = {"video": video, "glb": glb, "report": report}
    written = []
    for flag, fmt in ARTIFACTS.items():
        if wanted[flag] and not (missing_only and default_path(folder, fmt).exists()):
            written.append(export(folder, fmt))
            if announce is not None:
                announce(written[-1])
    return written


def load_run(folder: str | Path) -> RunResult:
    """A run's best controller and log; an unfinished run (no best.json yet) gives
    `finished=False`, its log so far and its config, and `best` empty."""
    return runner.load_run(Path(folder))
