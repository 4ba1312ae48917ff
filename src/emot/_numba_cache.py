"""Where numba caches the compiled code: a folder named by a hash of emot's compiled sources.

numba's `cache=True` checks only the source file of the cached function itself, not the
functions it calls from other files, so an edited kernel could be served stale inside another
one (seen: the fused operator kernel kept an old mutation kernel; the closed loop's callback
inlines functions of three files). Keying the cache folder on every source file of emot that
uses numba makes any such edit start a fresh cache. Set NUMBA_CACHE_DIR to choose the place
yourself.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path


def _digest() -> str:
    digest = hashlib.sha256()
    package = Path(__file__).resolve().parent
    for path in sorted(package.rglob("*.py")):
        text = path.read_bytes()
        if b"numba" in text:
            digest.update(str(path.relative_to(package)).encode())
            digest.update(text)
    return digest.hexdigest()[:16]


def configure() -> None:
    """Point numba's cache at emot's folder; call before any compiled function is defined."""
    import numba

    if os.environ.get("NUMBA_CACHE_DIR"):
        return
    base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    numba.config.CACHE_DIR = str(base / "emot" / f"numba-{_digest()}")
