"""Where numba caches the compiled kernels: a folder named by a hash of this package's source.

numba's `cache=True` checks only the source file of the cached function itself, not the
kernels it calls from other files, so an edited kernel could be served stale inside another
one (seen: the fused operator kernel kept an old mutation kernel). Keying the cache folder on
every source file of `emot.gep` makes any edit start a fresh cache. Set NUMBA_CACHE_DIR to
choose the place yourself.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path


def configure() -> None:
    import numba

    if os.environ.get("NUMBA_CACHE_DIR"):
        return
    here = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for path in sorted(here.glob("*.py")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    numba.config.CACHE_DIR = str(base / "emot" / f"numba-{digest.hexdigest()[:16]}")
