"""The worker side of a generation: simulate programs in every scenario and measure them.

The same functions run in this process and on Dask workers (`emot.run.distributed`); the
coordinator side (the phenotype cache, the score) is `emot.run.phenotypes`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from emot.errors import UserTaskError
from emot.gep.karva import Programs
from emot.run import memory, program_loop, starts
from emot.sim.model import Character
from emot.sim.rollout import Recording, Trace
from emot.tasks.base import Task, TaskTrace, check_measures


@dataclass(frozen=True)
class Simulation:
    """How to simulate: steps, frames, threads, control interval."""

    n_steps: int
    frame_every: int
    control_interval: int = 1
    threads: int = 0
    native: bool = True  # controllers inside MuJoCo's threads (same result, faster)


def take_programs(programs: Programs, index: np.ndarray) -> Programs:
    return Programs(programs.op[index], programs.arg[index], programs.value[index],
                    programs.size[index])


def simulate(character: Character, task: Task, programs: Programs, sim: Simulation,
             fields: tuple[str, ...] | None = None) -> Trace:
    """Every individual of `programs` in every scenario of the task (individual-major).

    The controllers run inside MuJoCo's threads (emot.run.program_loop) when the recording allows;
    `sim.native=False` (or other recorded fields) takes the Python loop: the same Trace."""
    n_scen = len(task.scenarios)
    batch_programs = take_programs(programs, np.repeat(np.arange(programs.shape[0]), n_scen))
    sites = {}
    for name in {n for s in task.scenarios for n in s.site_pos}:
        base = np.array(character.model.site(name).pos)
        pos = np.array([s.site_pos.get(name, base) for s in task.scenarios], np.float64)
        sites[name] = np.tile(pos, (programs.shape[0], 1))  # one row per simulation
    qpos = None
    if any(starts.is_perturbed(s) for s in task.scenarios):
        per = np.array([starts.start_qpos(character.model, s) for s in task.scenarios])
        qpos = np.tile(per, (programs.shape[0], 1))

    def setup(batch, rows: np.ndarray) -> None:
        for name, pos in sites.items():
            batch.site(name).pos = pos[rows]
        if qpos is not None:
            batch.bind("qpos")[:] = qpos[rows]

    recording = Recording(tuple(fields or task.record), sim.frame_every)
    args = (character, batch_programs, sim.n_steps, recording, sim.control_interval,
            sim.threads or None, setup if sites or qpos is not None else None)
    if sim.native:
        return program_loop.rollout_programs(*args)
    return program_loop.rollout_python(*args)


def measure_programs(character: Character, task: Task, programs: Programs, sim: Simulation,
                     generation: int) -> tuple[dict[str, np.ndarray], np.ndarray, dict[int, str]]:
    """Simulate `programs` in every scenario and measure: (measures, status, warnings), one
    row per simulation. The same function runs locally and on Dask workers.

    `measure` sees one individual (its scenarios) at a time: numpy's reductions can differ
    in the last bit with an array's shape, so measuring the whole batch at once would make a
    value depend on which other individuals shared the batch (the cache, the chunking).
    """
    measured = _measured(character, task, programs, sim, generation)
    memory.release()  # the trace is gone: give its pages back (emot.run.memory)
    return measured


def _measured(character: Character, task: Task, programs: Programs, sim: Simulation,
              generation: int) -> tuple[dict[str, np.ndarray], np.ndarray, dict[int, str]]:
    n_scen = len(task.scenarios)
    trace = simulate(character, task, programs, sim)
    parts = []
    for i in range(programs.shape[0]):
        rows = slice(i * n_scen, (i + 1) * n_scen)
        one = Trace(trace.time, {k: v[rows] for k, v in trace.data.items()},
                    trace.status[rows], trace.failed_step[rows])
        try:
            raw = task.measure(TaskTrace(character, one, task.scenarios, 1))
        except Exception as exc:
            raise UserTaskError(f"task {task.name!r}, generation {generation}: measure() "
                                f"raised {type(exc).__name__}: {exc}") from exc
        parts.append(check_measures(task, raw, n_scen, generation))
    measures = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    return measures, trace.status, trace.warnings
