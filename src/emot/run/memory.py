"""Give the memory a generation's simulations freed back to the system.

A generation's trace is many arrays of a few hundred kB each (one per simulation and
channel), made and dropped at once. glibc keeps freed heap memory for reuse and returns
only what lies at the top of the heap, so a long run's resident memory climbs by the
pages freed in the middle: measured with `benchmarks/memory.py` (8 targets, 25 s,
population 40), 285 MB after generation 1 and 833 MB after 8, where trimming each
generation holds it at about 210 MB; the report sweeps' workers (population 200) passed
9 GB each. `malloc_trim(0)` hands those pages back; it changes no result (only pages no
array holds). Where the C library has no malloc_trim (macOS, musl), nothing is done.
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
