"""Give the memory a generation's simulations freed back to the system.

A generation's simulations make and drop hundreds of MB of arrays at once. glibc keeps
freed heap memory for reuse and gives back only what lies at the top of the heap, so a run's
resident memory climbed by the pages freed beneath: `benchmarks/memory.py` (the Jumper, 8
training targets, 25 s, population 40) measured 282 MB after generation 1 and 829 MB after
8 without this, 204-240 MB throughout with it; a report sweep's workers (population 200)
had passed 9 GB each. `malloc_trim(0)` hands those pages back (about 17 ms a generation
there, against 8-25 s of simulation) and changes no result: it touches only pages no array
holds. Where the C library has no malloc_trim (macOS, musl), nothing is done.
"""

from __future__ import annotations

import ctypes
import functools
import sys
from typing import Any


@functools.cache
def _malloc_trim() -> Any:
    """glibc's malloc_trim, or None where the process's C library has none."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        trim = ctypes.CDLL(None).malloc_trim  # the C library this process already uses
    except (OSError, AttributeError):
        return None
    trim.argtypes = [ctypes.c_size_t]
    trim.restype = ctypes.c_int
    return trim


def available() -> bool:
    """Whether `release` can give memory back here."""
    return _malloc_trim() is not None


def release() -> bool:
    """Return the freed heap pages to the system; True where some were returned."""
    trim = _malloc_trim()
    return bool(trim(0)) if trim is not None else False
