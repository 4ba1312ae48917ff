"""emot: evolve the motion of physically simulated characters with Gene Expression Programming.

The curated API: `evolve`, `resume`, `load_run`, and `Task` / `Scenario` / `Context` for
writing your own judgement of a motion. The GEP engine alone lives in `emot.gep`.
"""

import os as _os
import sys as _sys

# MuJoCo picks its OpenGL backend when it is first imported; a machine without a display
# renders offscreen through EGL (Mesa works in software). An explicit MUJOCO_GL wins.
if _sys.platform.startswith("linux") and not _os.environ.get("DISPLAY"):
    _os.environ.setdefault("MUJOCO_GL", "egl")

from emot.api import evolve, load_run, resume
from emot.run.config import RunConfig
from emot.run.runner import RunResult
from emot.tasks.base import Context, Scenario, Task

__version__ = "0.1.0"

__all__ = ["Context", "RunConfig", "RunResult", "Scenario", "Task", "__version__", "evolve",
           "load_run", "resume"]
