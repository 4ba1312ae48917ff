"""Evaluation on a cluster: a generation's new phenotypes in chunks on an Executor's workers.

Any `concurrent.futures.Executor` works; with Dask, `Client(address).get_executor()`. Each
worker rebuilds the character from the run's exact MJCF text and loads the task by the same
reference the run used (a packaged name, or a task file at the same path on every machine),
caching both per process. Simulations are independent and deterministic, so the result is
identical to a local evaluation, whatever the chunking.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from emot.gep.karva import Programs
from emot.run.measure import Simulation, measure_programs
from emot.sim.model import Character, from_xml
from emot.tasks.base import Task
from emot.tasks.loader import load_task
from emot.threads import default_threads


@dataclass(frozen=True)
class Job:
    xml: str
    task: str | Task  # a reference workers can load, or the Task itself (pickled)
    senses: tuple[str, ...] | None
    sim: Simulation
    op: np.ndarray
    arg: np.ndarray
    value: np.ndarray
    size: np.ndarray
    generation: int


@functools.lru_cache(maxsize=4)
def _character(xml: str, senses: tuple[str, ...] | None) -> Character:
    return from_xml(xml, "model.xml", senses)


@functools.lru_cache(maxsize=4)
def _task(ref: str) -> Task:
    return load_task(ref)


def run_job(job: Job) -> tuple[dict[str, np.ndarray], np.ndarray, dict[int, str]]:
    """What a worker does: simulate and measure one chunk."""
    task = _task(job.task) if isinstance(job.task, str) else job.task
    programs = Programs(job.op, job.arg, job.value, job.size)
    return measure_programs(_character(job.xml, job.senses), task, programs, job.sim,
                            job.generation)


def measure_remote(executor: Any, job: Job, programs: Programs, workers: int = 0
                   ) -> tuple[list, list[int]]:
    """`programs` measured on `executor` in `workers` chunks (0: this machine's cores), each
    a copy of `job` with its rows: (results, the first row of each chunk)."""
    n = programs.shape[0]
    chunks = np.array_split(np.arange(n), min(n, workers or default_threads()))
    jobs, offsets = [], []
    for idx in chunks:
        if idx.size == 0:
            continue
        jobs.append(dataclasses.replace(job, op=programs.op[idx], arg=programs.arg[idx],
                                        value=programs.value[idx], size=programs.size[idx]))
        offsets.append(int(idx[0]))
    futures = [executor.submit(run_job, j) for j in jobs]
    return [f.result() for f in futures], offsets
