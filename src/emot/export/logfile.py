"""A run's `log.jsonl`: one JSON object per generation, appended as the run goes."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from emot.errors import EmotError


def strict(value: Any) -> Any:
    """`value` with every non-finite float as null: JSON proper (JSON.parse, jq and every
    other reader refuse Python's Infinity and NaN)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: strict(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [strict(v) for v in value]
    return value


def number(value: Any) -> float:
    """A number written by `strict`: null (a failed simulation's fitness) reads as inf."""
    return float("inf") if value is None else float(value)


def dumps(value: Any, **options: Any) -> str:
    return json.dumps(strict(value), allow_nan=False, **options)


def append(path: Path, line: dict[str, Any]) -> None:
    with open(path, "a") as fh:
        fh.write(dumps(line) + "\n")


def write(path: Path, lines: list[dict[str, Any]]) -> None:
    from emot.export.files import replacing

    with replacing(path) as tmp:
        tmp.write_text("".join(dumps(x) + "\n" for x in lines))


def read(path: Path, torn_tail: bool = False) -> list[dict[str, Any]]:
    """Every line of a log, in order; [] when there is none yet. With `torn_tail`, a last
    line cut short (a kill while it was appended) is dropped instead of refused."""
    path = Path(path)
    if not path.exists():
        return []
    lines = []
    rows = path.read_text().splitlines()
    for number, line in enumerate(rows, 1):
        if not line.strip():
            continue
        try:
            entry = json.loads(line)
        except json.JSONDecodeError as exc:
            if torn_tail and number == len(rows):
                break
            raise EmotError(f"{path}, line {number}: not JSON ({exc.msg}); the run folder "
                            "is damaged") from None
        if not isinstance(entry, dict) or not isinstance(entry.get("generation"), int):
            raise EmotError(f"{path}, line {number}: not a log entry (no generation)")
        lines.append(entry)
    return lines
