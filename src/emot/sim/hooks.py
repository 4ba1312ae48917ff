"""MuJoCo's process-global hooks — the control callback and the warning handler — under one
lock.

Both are settings of the whole process, not of a model or a batch. Two rollouts in threads of
one process (a threaded Dask worker) that swapped them unguarded could restore each other's
replacement: the quiet warning handler would then stay for good. Every swap takes the same
re-entrant lock, so swaps nest within a thread and never interleave across threads.
"""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Iterator

import mujoco

_LOCK = threading.RLock()


@contextlib.contextmanager
def mujoco_warnings_as_data() -> Iterator[None]:
    """MuJoCo prints each warning (e.g. "Nan, Inf or huge value in QACC") to stderr; during a
    rollout they are data instead (the per-simulation counters flag the individual), so its
    handler is replaced by one that keeps quiet, and restored afterwards."""
    with _LOCK:
        previous = mujoco.get_mju_user_warning()
        mujoco.set_mju_user_warning(lambda message: None)
        try:
            yield
        finally:
            mujoco.set_mju_user_warning(previous)


@contextlib.contextmanager
def control_callback(function: object) -> Iterator[None]:
    """`mjcb_control` set to a C function (a ctypes function object; quiet warnings too),
    then restored."""
    with _LOCK, mujoco_warnings_as_data():
        previous = mujoco.get_mjcb_control()
        mujoco.set_mjcb_control(function)
        try:
            yield
        finally:
            mujoco.set_mjcb_control(previous)
