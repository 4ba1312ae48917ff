"""A run's `log.jsonl`: one JSON object per generation, appended as the run goes."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from emot.errors import EmotError


def read(path: Path) -> list[dict[str, Any]]:
    """Every line of a log, in order; [] when there is none yet."""
    path = Path(path)
    if not path.exists():
        return []
    lines = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        try:
            entry = json.loads(line)
        except json.JSONDecodeError as exc:
            raise EmotError(f"{path}, line {number}: not JSON ({exc.msg}); the run folder "
                            "is damaged") from None
        if not isinstance(entry, dict) or not isinstance(entry.get("generation"), int):
            raise EmotError(f"{path}, line {number}: not a log entry (no generation)")
        lines.append(entry)
    return lines
