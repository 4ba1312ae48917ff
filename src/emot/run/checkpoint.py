"""Checkpoints: the engine state, the RNG state and the generation, written atomically.

One file, `checkpoint/state.npz` (no pickle): the population arrays, the keeper's (the
controller a run with `keep_passing` delivers if no later generation has one that passes)
when there is one, and a JSON header. It is written to a temporary name, flushed to disk,
then renamed over the old one, so a checkpoint on disk is always whole.
"""

from __future__ import annotations

import hashlib
import json
import os
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from emot.errors import EmotError
from emot.gep.algorithm import GepState
from emot.gep.genome import SYMBOL_DTYPE, Population

FORMAT = "emot-checkpoint/1"
NAME = "state.npz"


WATCHED = ("config.toml", "model.xml")  # what the run was started with: resume checks them


@dataclass(frozen=True)
class Keeper:
    """The fittest individual that passed the task's success in the last generation that
    had one: what a run with `keep_passing` delivers if no later generation has one."""

    individual: Population  # one row
    generation: int  # scored in this generation (the task's phase depends on it)


@dataclass(frozen=True)
class Checkpoint:
    state: GepState  # the population to evaluate next and its generation index
    rng_state: dict[str, Any]
    last_log: dict[str, Any] | None  # the log line of the generation just finished
    files: dict[str, str] | None = None  # sha256 of WATCHED files when the run started
    keeper: Keeper | None = None


def digests(run: Path) -> dict[str, str]:
    """The sha256 of each WATCHED file of the run folder `run`."""
    return {name: hashlib.sha256((run / name).read_bytes()).hexdigest() for name in WATCHED}


def check_unchanged(run: Path, ck: Checkpoint) -> None:
    """Refuse to resume a run whose config.toml or model.xml changed since it started: the
    population would evolve under other settings or physics than its log says."""
    if ck.files is None:  # written before this check existed
        return
    now = digests(run)
    for name in WATCHED:
        if ck.files.get(name) != now[name]:
            raise EmotError(f"{run / name} changed since the run started; put it back as it "
                            "was, or start a new run (emot evolve --config RUN/config.toml "
                            "--out NEW)")


def write(folder: Path, checkpoint: Checkpoint) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    header = {"format": FORMAT, "generation": checkpoint.state.generation,
              "rng_state": checkpoint.rng_state, "last_log": checkpoint.last_log,
              "files": checkpoint.files}
    pop = checkpoint.state.population
    arrays = {"genes": pop.genes, "dc": pop.dc, "constants": pop.constants}
    if checkpoint.keeper is not None:
        header["keeper_generation"] = checkpoint.keeper.generation
        one = checkpoint.keeper.individual
        arrays.update(keeper_genes=one.genes, keeper_dc=one.dc, keeper_constants=one.constants)
    tmp = folder / (NAME + ".tmp")
    try:
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays, header=np.array(json.dumps(header)))
            fh.flush()
            os.fsync(fh.fileno())
    except BaseException as exc:  # a full disk: the last checkpoint stays, no half file
        tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError) and exc.filename is None and exc.errno is not None:
            raise OSError(exc.errno, exc.strerror, str(folder / NAME)) from exc
        raise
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


MAX_ELEMENTS = 10**8  # per array: far above any population emot can evolve
_ARRAYS = {"genes": "i", "dc": "i", "constants": "f", "header": "U"}
_KEEPER = {"keeper_genes": "i", "keeper_dc": "i", "keeper_constants": "f"}  # when there is one


def read(folder: Path) -> Checkpoint:
    """The checkpoint in `folder`, its arrays' shapes and kinds checked before they are
    loaded and its header's fields before they are used (the genomes themselves are checked
    against the run's spec by the runner: `genome.validate`)."""
    path = folder / NAME
    if not path.exists():
        raise EmotError(f"{folder}: no checkpoint ({NAME}); is this a run folder?")
    try:
        has_keeper = _check_members(path)
        with np.load(path, allow_pickle=False) as data:
            header = json.loads(str(data["header"]))
            pop = _population(data, "")
            one = _population(data, "keeper_") if has_keeper else None
    except (OSError, ValueError, KeyError, zipfile.BadZipFile, EOFError,
            RecursionError) as exc:
        raise EmotError(f"{path}: the checkpoint is corrupt ({_short(exc)}); it cannot be "
                        "resumed") from None
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        got = header.get("format") if isinstance(header, dict) else type(header).__name__
        raise EmotError(f"{path}: checkpoint format {got!r}, this emot reads {FORMAT!r}")
    generation, rng_state = header.get("generation"), header.get("rng_state")
    if not isinstance(generation, int) or isinstance(generation, bool) or generation < 0:
        raise EmotError(f"{path}: the checkpoint's generation is {generation!r}, not a count")
    _check_rng_state(path, rng_state)
    last = header.get("last_log")
    if last is not None and not isinstance(last, dict):
        raise EmotError(f"{path}: the checkpoint's last log line is not an object")
    files = header.get("files")
    if files is not None and not (isinstance(files, dict) and all(
            isinstance(v, str) for v in files.values())):
        raise EmotError(f"{path}: the checkpoint's file digests are damaged")
    keeper = None if one is None else _keeper(path, one, header, generation)
    return Checkpoint(GepState(pop, generation), rng_state, last, files, keeper)


def _population(data: Any, prefix: str) -> Population:
    return Population(_symbols(data[prefix + "genes"]), _symbols(data[prefix + "dc"]),
                      np.asarray(data[prefix + "constants"], np.float64))


def _keeper(path: Path, one: Population, header: dict[str, Any], generation: int) -> Keeper:
    """The keeper's generation is one already evaluated, and it is one individual (its genome
    is checked against the run's spec by the runner, as the population's)."""
    kept = header.get("keeper_generation")
    if (not isinstance(kept, int) or isinstance(kept, bool) or not 1 <= kept <= generation
            or one.size != 1):
        raise EmotError(f"{path}: the checkpoint's keeper is damaged (generation {kept!r}, "
                        f"{one.size} individuals)")
    return Keeper(one, kept)


def _check_members(path: Path) -> bool:
    """Each array's dtype kind and size from its .npy header, before reading its data;
    whether the checkpoint holds a keeper."""
    with zipfile.ZipFile(path) as archive:
        names = {n.removesuffix(".npy") for n in archive.namelist()}
        expected = {**_ARRAYS, **_KEEPER} if names > set(_ARRAYS) else _ARRAYS
        if names != set(expected):
            raise ValueError(f"arrays {sorted(names)}, expected {sorted(_ARRAYS)} (and "
                             f"{sorted(_KEEPER)} with a keeper)")
        for name, kind in expected.items():
            with archive.open(name + ".npy") as fh:
                version = np.lib.format.read_magic(fh)
                read_header = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                               else np.lib.format.read_array_header_2_0)
                shape, _, dtype = read_header(fh)
            if dtype.kind != kind or dtype.hasobject:
                raise ValueError(f"{name} holds {dtype}, not {kind!r} values")
            if int(np.prod(shape, dtype=np.float64)) > MAX_ELEMENTS:
                raise ValueError(f"{name} claims shape {shape}, over {MAX_ELEMENTS} elements")
    return len(expected) > len(_ARRAYS)


def _symbols(array: np.ndarray) -> np.ndarray:
    """Symbols as the engine stores them (int16), refusing values that would wrap."""
    info = np.iinfo(SYMBOL_DTYPE)
    if array.size and (array.min() < info.min or array.max() > info.max):
        raise ValueError(f"a symbol is outside {info.min}..{info.max}")
    return array.astype(SYMBOL_DTYPE)


def _check_rng_state(path: Path, state: Any) -> None:
    try:
        np.random.default_rng().bit_generator.state = state
    except (TypeError, ValueError, KeyError, OverflowError) as exc:
        raise EmotError(f"{path}: the checkpoint's RNG state is not numpy's PCG64 state "
                        f"({_short(exc)})") from None


def _short(exc: BaseException, limit: int = 160) -> str:
    text = " ".join(str(exc).split())
    return text if len(text) <= limit else text[:limit] + "…"
