"""Every exporter behind one name each: what `emot export`, `emot report`, `emot replay` and
the end of `emot evolve` call. Heavy and GL-dependent imports stay inside the exporters."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from emot.errors import EmotError

FORMATS = ("mp4", "gif", "glb", "bvh", "report")
DEFAULT = ("mp4", "glb", "report")  # what `emot evolve` writes at the end
_NAMES = {"mp4": "best.mp4", "gif": "best.gif", "glb": "best.glb", "bvh": "best.bvh",
          "report": "report.html"}


def default_path(run: Path, fmt: str, scenario: int = 0) -> Path:
    """Where `export` writes `fmt` unless given a path: RUN/best.FORMAT, or for scenario K >
    0, RUN/best-sK.FORMAT (as trajectory-sK.npz), so that best.FORMAT stays scenario 0's."""
    if fmt not in _NAMES:
        raise EmotError(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")
    path = Path(run) / _NAMES[fmt]
    return path.with_stem(f"{path.stem}-s{scenario}") if scenario else path


def export(run: Path, fmt: str, path: Path | None = None, **options) -> Path:
    """Write one artifact of a finished run; returns its path."""
    if path is None and fmt in ("mp4", "gif", "bvh"):
        path = default_path(run, fmt, options.get("scenario", 0))
    writers: dict[str, Callable[..., Path]] = {
        "mp4": lambda: _video().write(run, path, **options),
        "gif": lambda: _video().write(run, path, **options),
        "glb": lambda: _module("gltf").write(run, path, **options),
        "bvh": lambda: _module("bvh").write(run, path, **options),
        "report": lambda: _module("report").write(run, path),
    }
    if fmt not in writers:
        raise EmotError(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")
    return writers[fmt]()


def _video():
    return _module("video")


def _module(name: str):
    import importlib

    return importlib.import_module(f"emot.export.{name}")
