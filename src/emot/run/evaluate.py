"""A population's fitness: compile, simulate (once per new phenotype), measure, score.

The phenotype cache: GEP offspring often express exactly the programs of an individual
already simulated (non-coding regions, clones, the elite). Physics is deterministic and every
simulation starts from the same state, so such an individual's measures are known; they are
reused and only the score (which may depend on the generation) is recomputed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from emot.errors import EmotError, UserTaskError
from emot.gep.genome import GenomeSpec, Population
from emot.gep.karva import Programs, compile_population, expressed_key
from emot.run import program_loop
from emot.sim.model import Character
from emot.sim.rollout import Recording, Trace
from emot.tasks.base import Context, Task, TaskTrace, check_fitness, check_measures


@dataclass(frozen=True)
class Simulation:
    """How to simulate: steps, frames, threads, control interval."""

    n_steps: int
    frame_every: int
    control_interval: int = 1
    threads: int = 0
    native: bool = True  # controllers inside MuJoCo's threads (same result, faster)


@dataclass
class Evaluation:
    fitness: np.ndarray  # [P] standardized, inf for failed individuals
    measures: dict[str, np.ndarray]  # [P, S]
    status: np.ndarray  # [P, S]
    simulated: int  # individuals simulated this generation
    cache_hits: int
    warnings: dict[str, int] = field(default_factory=dict)  # MuJoCo warning -> simulations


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

    def setup(batch, rows: np.ndarray) -> None:
        for name, pos in sites.items():
            batch.site(name).pos = pos[rows]

    recording = Recording(tuple(fields or task.record), sim.frame_every)
    args = (character, batch_programs, sim.n_steps, recording, sim.control_interval,
            sim.threads or None, setup if sites else None)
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


@dataclass
class Evaluator:
    """Fitness of populations; new phenotypes are simulated locally or, given an
    `executor` (e.g. a Dask client's), in chunks on its workers."""

    task: Task
    character: Character
    spec: GenomeSpec
    sim: Simulation
    use_cache: bool = True
    cache: dict[bytes, tuple[dict[str, np.ndarray], np.ndarray]] = field(default_factory=dict)
    executor: Any = None  # a concurrent.futures.Executor
    task_ref: str = ""  # how workers find the task: a packaged name or a file path

    def __post_init__(self) -> None:
        if self.spec.n_genes != self.character.model.nu:
            raise EmotError(f"{self.spec.n_genes} genes for {self.character.model.nu} "
                             "actuators: one gene drives one actuator")

    def evaluate(self, population: Population, context: Context) -> Evaluation:
        programs = compile_population(self.spec, population)
        self._last_warnings: dict[str, int] = {}
        keys = [expressed_key(programs, i) for i in range(population.size)]
        cache = self.cache if self.use_cache else {}
        first: dict[bytes, int] = {}
        for i, k in enumerate(keys):
            if k not in cache and k not in first:
                first[k] = i
        new = list(first.values())
        if new:
            self._simulate(take_programs(programs, np.array(new)), [keys[i] for i in new],
                           cache, context.generation)
        n_scen = len(self.task.scenarios)
        rows = [cache[k] for k in keys]
        names = list(rows[0][0])
        measures = {n: np.concatenate([r[0][n] for r in rows]) for n in names}
        status = np.concatenate([r[1] for r in rows])
        try:
            raw_fitness = self.task.standardized(measures, context)
        except Exception as exc:
            raise UserTaskError(f"task {self.task.name!r}, generation {context.generation}: "
                                f"score() raised {type(exc).__name__}: {exc}") from exc
        fitness = check_fitness(self.task, raw_fitness, status == 0, context.generation)
        fitness = fitness.reshape(-1, n_scen).mean(axis=1)
        if not self.use_cache:
            cache.clear()
        return Evaluation(fitness, {n: v.reshape(-1, n_scen) for n, v in measures.items()},
                          status.reshape(-1, n_scen), len(new), population.size - len(new),
                          self._last_warnings)

    def _simulate(self, programs: Programs, keys: list[bytes], cache: dict,
                  generation: int) -> None:
        n_scen = len(self.task.scenarios)
        if self.executor is None:
            results = [measure_programs(self.character, self.task, programs, self.sim,
                                        generation)]
            offsets = [0]
        else:
            from emot.run.distributed import measure_remote

            results, offsets = measure_remote(self, programs, generation)
        for (measures, status, warnings), offset in zip(results, offsets, strict=True):
            for text in warnings.values():
                for name in text.split(", "):
                    self._last_warnings[name] = self._last_warnings.get(name, 0) + 1
            for i in range(status.shape[0] // n_scen):
                rows = slice(i * n_scen, (i + 1) * n_scen)
                cache[keys[offset + i]] = ({n: v[rows].copy() for n, v in measures.items()},
                                           status[rows].copy())
