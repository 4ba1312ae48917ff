"""Checkpoints: the engine state, the RNG state and the generation, written atomically.

One file, `checkpoint/state.npz` (no pickle): the population arrays and a JSON header. It is
written to a temporary name, flushed to disk, then renamed over the old one, so a checkpoint
on disk is always whole.
"""

from __future__ import annotations

import json
import os
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from emot.errors import EmotError
from emot.gep.algorithm import GepState
from emot.gep.genome import Population

FORMAT = "emot-checkpoint/1"
NAME = "state.npz"


@dataclass(frozen=True)
class Checkpoint:
    state: GepState  # the population to evaluate next and its generation index
    rng_state: dict[str, Any]
    last_log: dict[str, Any] | None  # the log line of the generation just finished


def write(folder: Path, checkpoint: Checkpoint) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    header = {"format": FORMAT, "generation": checkpoint.state.generation,
              "rng_state": checkpoint.rng_state, "last_log": checkpoint.last_log}
    pop = checkpoint.state.population
    tmp = folder / (NAME + ".tmp")
    with open(tmp, "wb") as fh:
        np.savez(fh, genes=pop.genes, dc=pop.dc, constants=pop.constants,
                 header=np.array(json.dumps(header)))
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, folder / NAME)
    _fsync_dir(folder)


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def read(folder: Path) -> Checkpoint:
    path = folder / NAME
    if not path.exists():
        raise EmotError(f"{folder}: no checkpoint ({NAME}); is this a run folder?")
    try:
        with np.load(path, allow_pickle=False) as data:
            header = json.loads(str(data["header"]))
            pop = Population(data["genes"], data["dc"], data["constants"])
    except (OSError, ValueError, KeyError, zipfile.BadZipFile, EOFError) as exc:
        raise EmotError(f"{path}: the checkpoint is corrupt ({exc}); it cannot be resumed") \
            from None
    if header.get("format") != FORMAT:
        raise EmotError(f"{path}: checkpoint format {header.get('format')!r}, this emot reads "
                        f"{FORMAT!r}")
    return Checkpoint(GepState(pop, int(header["generation"])), header["rng_state"],
                      header.get("last_log"))
