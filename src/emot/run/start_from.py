"""Two stages: a run whose first generation is a finished run's last population
(`RunConfig.start_from`, `emot evolve --start-from RUN`).

The population is taken as the source's checkpoint holds it — the one its last generation
evaluated (a controller delivered from an earlier generation, keep_passing's, is not added)
— and must fit the new run's genome exactly: the same functions and terminals in the same
order (they are what the symbols mean), the same head, gene count (one per actuator) and
constants per gene, and the same population size. Everything else may change: the task,
its fitness, the targets, the generations (the phase starts again at generation 1), the
operators' rates. The run records what it started from (`start_digest`, the population's
digest): its checkpoints hold its own state, so it resumes, is found by the sweep and is
re-keyed without the source.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from emot.errors import EmotError
from emot.gep.genome import GenomeSpec, Population, validate
from emot.run import checkpoint
from emot.run import config as cfg


def population(source: Path, spec: GenomeSpec, size: int) -> Population:
    """The last population of the finished run in `source`, checked against `spec`."""
    source = Path(source)
    where = f"--start-from {source}"
    content = _controller(source)
    _same(where, "functions", tuple(content["functions"]),
          tuple(p.name for p in spec.primitives))
    _same(where, "terminals", tuple(content["terminals"]), spec.terminals)
    pop = last_population(source)
    theirs = cfg.load_run(source)
    differ = [f"{name} {a}, this run's {b}" for name, a, b in (
        ("head", theirs.head, spec.head), ("genes (one per actuator)", pop.genes.shape[1],
                                           spec.n_genes),
        ("constants per gene", theirs.constants, spec.n_constants),
        ("population", pop.size, size)) if a != b]
    if differ:
        raise EmotError(f"{where}: its genomes do not fit this run's: its {'; its '.join(differ)}"
                        " (--head, --population, constants: the same as the source's)")
    try:
        validate(spec, pop)
    except EmotError as exc:
        raise EmotError(f"{where}: its genomes do not fit this run's: {exc}") from None
    return pop


def last_population(source: Path) -> Population:
    try:
        return checkpoint.read(Path(source) / "checkpoint").state.population
    except EmotError as exc:
        raise EmotError(f"--start-from {source}: {exc}") from None


def digest(source: Path) -> str:
    """What a run starting from `source` starts with: its last population's genes, Dc and
    constants (not the files around them, so a rerun with other threads is the same)."""
    pop = last_population(source)
    h = hashlib.sha256()
    for a in (pop.genes, pop.dc, pop.constants):
        a = np.ascontiguousarray(a)
        h.update(f"{a.dtype.str}{a.shape}".encode())
        h.update(a.tobytes())
    return h.hexdigest()[:16]


def _controller(source: Path) -> dict:
    if not source.is_dir():
        raise EmotError(f"--start-from {source}: no such folder")
    best = source / "best.json"
    if not best.exists():
        raise EmotError(f"--start-from {source}: not a finished run (no best.json); give a "
                        "run folder that evolved to its end")
    try:
        content = json.loads(best.read_text())
        functions, terminals = list(content["functions"]), list(content["terminals"])
    except (OSError, ValueError, KeyError, TypeError):
        raise EmotError(f"--start-from {source}: best.json is not a controller file") from None
    return {"functions": functions, "terminals": terminals}


def _same(where: str, what: str, theirs: tuple[str, ...], ours: tuple[str, ...]) -> None:
    if theirs != ours:
        raise EmotError(f"{where}: its {what} ({', '.join(theirs)[:80]}) are not this "
                        f"run's ({', '.join(ours)[:80]}); the symbols would mean other things")
