"""emot: evolve the motion of physically simulated characters with Gene Expression Programming.

The curated API: `evolve`, `resume`, `load_run` (the CLI's jobs, with its names), `Task` /
`Scenario` / `Context` for writing your own judgement of a motion, `check_task` to test one,
and `EmotError`, what bad input raises. The GEP engine alone lives in `emot.gep`.

The names load on first use (PEP 562), so `import emot.gep` pulls in numpy and numba only,
never MuJoCo.
"""

import importlib as _importlib
import os as _os
import sys as _sys
from typing import Any as _Any

# MuJoCo picks its OpenGL backend when it is first imported; a machine without a display
# renders offscreen through EGL (Mesa works in software). An explicit MUJOCO_GL wins.
if _sys.platform.startswith("linux") and not _os.environ.get("DISPLAY"):
    _os.environ.setdefault("MUJOCO_GL", "egl")

__version__ = "0.1.0"

_WHERE = {"evolve": "emot.api", "load_run": "emot.api", "resume": "emot.api",
          "RunConfig": "emot.run.config", "RunResult": "emot.run.runner",
          "Context": "emot.tasks.base", "Scenario": "emot.tasks.base", "Task": "emot.tasks.base",
          "EmotError": "emot.errors", "check_task": "emot.run.contract"}

__all__ = sorted([*_WHERE, "__version__"])


def __getattr__(name: str) -> _Any:
    if name not in _WHERE:
        raise AttributeError(f"module 'emot' has no attribute {name!r}")
    value = getattr(_importlib.import_module(_WHERE[name]), name)
    globals()[name] = value  # later lookups skip this function
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_WHERE})
