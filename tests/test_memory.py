"""emot.run.memory: the pages of freed arrays go back to the system, live arrays untouched."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from emot.run import memory


def resident_mb() -> float:
    pages = int(Path(f"/proc/{os.getpid()}/statm").read_text().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


@pytest.mark.skipif(not memory.available(), reason="no malloc_trim in this C library")
def test_release_gives_back_the_pages_of_freed_arrays() -> None:
    # 100 kB arrays sit on the heap (under glibc's mmap threshold); one made after them
    # pins the heap's top, so freeing the others leaves their pages resident until released
    arrays = [np.ones(12_500) for _ in range(2_000)]  # 200 MB
    pin = np.ones(12_500)
    del arrays
    before = resident_mb()
    assert memory.release()
    after = resident_mb()
    assert before - after > 100, (before, after)
    assert pin.sum() == 12_500  # what is still held stays intact

