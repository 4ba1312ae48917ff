"""Which task files this user has run: `resume` runs the code a run folder names only then.

A task file is Python and runs with the user's rights. `emot evolve --task FILE` is the user
choosing to run FILE; a run folder from someone else, resumed, would run whatever file its
config.toml names. So every task file a run starts with is remembered, by its path and its
content's hash (in $XDG_STATE_HOME/emot/trusted-tasks, default ~/.local/state), and `resume`
loads a task file only if this user ran that path (their own file, perhaps fixed since) or
that very content before, or says `--trust`.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path


def _store() -> Path:
    base = Path(os.environ.get("XDG_STATE_HOME") or Path.home() / ".local" / "state")
    return base / "emot" / "trusted-tasks"


def _digest(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def remember(path: Path) -> None:
    """Record that this user ran the task file at `path` (as it is now)."""
    digest, where = _digest(path), str(Path(path).resolve())
    store = _store()
    try:
        if store.exists() and f"{digest} {where}" in store.read_text().splitlines():
            return
        store.parent.mkdir(parents=True, exist_ok=True)
        with open(store, "a") as fh:
            fh.write(f"{digest} {Path(path).resolve()}\n")
    except OSError:
        pass  # no place to remember: resume will then ask for --trust


def trusted(path: Path) -> bool:
    """Whether this user has run this file (its path) or this very content before."""
    try:
        lines = _store().read_text().splitlines()
        digest, where = _digest(path), str(Path(path).resolve())
    except OSError:
        return False
    return any(line.split(" ", 1)[0] == digest or line.split(" ", 1)[-1] == where
               for line in lines)
