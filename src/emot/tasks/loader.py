"""Find a task: a packaged one by name, or a user's Python file that defines `TASK`.

A task file is the one place emot runs user code, and only the file the user names.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib
import importlib.util
import sys
from pathlib import Path

from emot.errors import EmotError
from emot.packaged import PACKAGED
from emot.tasks.base import Task


def load_task(name_or_path: str) -> Task:
    """`jumper`, `madzia`, or a path to a .py file defining `TASK = Task(...)`. A file is
    run once per process for each version of it (its path and content)."""
    if name_or_path in PACKAGED:
        return importlib.import_module(f"emot.tasks.{name_or_path}").TASK
    path = Path(name_or_path)
    if path.suffix != ".py" or not path.is_file():
        raise EmotError(f"no task {name_or_path!r}: give a packaged task "
                        f"({', '.join(PACKAGED)}) or a Python file that defines TASK")
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    return _load_file(str(path.resolve()), digest)


@functools.lru_cache(maxsize=32)
def _load_file(resolved: str, digest: str) -> Task:
    path = Path(resolved)
    module_name = f"emot_user_task_{abs(hash(str(path.resolve())))}"
    spec = importlib.util.spec_from_file_location(module_name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as exc:
        raise EmotError(f"{path}: the task file raised {type(exc).__name__}: {exc}") from None
    task = getattr(module, "TASK", None)
    if not isinstance(task, Task):
        raise EmotError(f"{path}: defines no TASK = emot.Task(...)")
    beside = path.parent / task.character
    if task.character.endswith(".xml") and beside.is_file():
        task = dataclasses.replace(task, character=str(beside.resolve()))
    return task
