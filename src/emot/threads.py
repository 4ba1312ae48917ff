"""How many threads to use when the caller does not say: the cores this process may run on."""

from __future__ import annotations

import os


def default_threads() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
               else os.cpu_count() or 1)
