"""Two stages: a run whose first generation is a finished run's last population
(`RunConfig.start_from`, `emot evolve --start-from RUN`).

The population is taken as the source's checkpoint holds it — the one its last generation
evaluated — and must fit the new run's genome exactly: the same functions and terminals in
the same order (they are what the symbols mean), the same head, genes and constants, and
the same population size. Everything else may change: the task, its fitness, the targets,
the generations, the operators' rates. The new run is then a run like any other: its
checkpoints hold its own state, so it resumes without the source.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from emot.errors import EmotError
from emot.gep.genome import GenomeSpec, Population, validate
from emot.run import checkpoint


def population(source: Path, spec: GenomeSpec, size: int) -> Population:
    """The last population of the finished run in `source`, checked against `spec`."""
    source = Path(source)
    best = source / "best.json"
    if not best.exists():
        raise EmotError(f"--start-from {source}: not a finished run (no best.json); give a "
                        "run folder that evolved to its end")
    try:
        content = json.loads(best.read_text())
        functions, terminals = tuple(content["functions"]), tuple(content["terminals"])
    except (OSError, ValueError, KeyError, TypeError):
        raise EmotError(f"--start-from {source}: best.json is not a controller file") from None
    _same(source, "functions", functions, spec.functions)
    _same(source, "terminals", terminals, spec.terminals)
    pop = checkpoint.read(source / "checkpoint").state.population
    if pop.size != size:
        raise EmotError(f"--start-from {source}: its population is {pop.size}, this run's "
                        f"{size}; give --population {pop.size}")
    try:
        validate(spec, pop)
    except EmotError as exc:
        raise EmotError(f"--start-from {source}: its genomes do not fit this run's (head, "
                        f"genes or constants differ): {exc}") from None
    return pop


def digest(source: Path) -> str:
    """The identity of what a run starting from `source` starts with (its checkpoint, where
    the population is, and its controller file), not of where the folder lies."""
    h = hashlib.sha256()
    for path in (Path(source) / "checkpoint" / checkpoint.NAME, Path(source) / "best.json"):
        try:
            h.update(path.read_bytes())
        except OSError:
            raise EmotError(f"--start-from {source}: not a finished run (no {path.name})"
                            ) from None
    return h.hexdigest()


def _same(source: Path, what: str, theirs: tuple[str, ...], ours: tuple[str, ...]) -> None:
    if theirs != ours:
        raise EmotError(f"--start-from {source}: its {what} ({', '.join(theirs)[:80]}) are "
                        f"not this run's ({', '.join(ours)[:80]}); the symbols would mean "
                        "other things")
