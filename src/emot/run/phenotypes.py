"""A population's fitness: compile, simulate (once per new phenotype), measure, score.

The phenotype cache: GEP offspring often express exactly the programs of an individual
already simulated (non-coding regions, clones, the elite). Physics is deterministic and every
simulation starts from the same state, so such an individual's measures are known; they are
reused and only the score (which may depend on the generation) is recomputed. This is the
coordinator's side; simulating and measuring (`emot.run.measure`) runs here or on workers.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from emot.errors import EmotError, UserTaskError
from emot.gep.genome import GenomeSpec, Population
from emot.gep.karva import Programs, compile_population, expressed_key
from emot.run.config import AGGREGATES
from emot.run.distributed import Job, measure_remote
from emot.run.measure import Simulation, measure_programs, take_programs
from emot.sim.model import Character
from emot.tasks.base import Context, Task, check_fitness


def aggregate(cases: np.ndarray, how: str) -> np.ndarray:
    """One fitness per individual from its scenarios' (`cases`, [P, S], lower is better),
    as RunConfig.aggregate names: `mean`; `worst` (the largest); `mean+worst`, the average
    of the two. Why the third: under the mean a controller may leave some targets alone if
    it does well enough on the others; under the worst, getting closer to any target but
    the worst one gains nothing. Their average prices both (inf stays inf)."""
    if how == "mean":
        return cases.mean(axis=1)
    if how == "worst":
        return cases.max(axis=1)
    if how == "mean+worst":
        return 0.5 * (cases.mean(axis=1) + cases.max(axis=1))
    raise EmotError(f"aggregate must be one of {', '.join(AGGREGATES)}, not {how!r}")


@dataclass
class Evaluation:
    fitness: np.ndarray  # [P] standardized, inf for failed individuals
    measures: dict[str, np.ndarray]  # [P, S]
    status: np.ndarray  # [P, S]
    simulated: int  # individuals simulated this generation
    cache_hits: int
    warnings: dict[str, int] = field(default_factory=dict)  # MuJoCo warning -> simulations
    passed: np.ndarray | None = None  # who passes the task's success: runner.successes, once
    cases: np.ndarray | None = None  # [P, S] each scenario's standardized fitness (lexicase)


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
    workers: int = 0  # chunks per generation on the executor (0: this machine's cores)
    aggregate: str = "mean"  # one fitness from the scenarios' (RunConfig.aggregate)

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
        cases = fitness.reshape(-1, n_scen)
        fitness = aggregate(cases, self.aggregate)
        if not self.use_cache:
            cache.clear()
        return Evaluation(fitness, {n: v.reshape(-1, n_scen) for n, v in measures.items()},
                          status.reshape(-1, n_scen), len(new), population.size - len(new),
                          self._last_warnings, cases=cases)

    def _job_template(self, generation: int) -> Job:
        """What every worker needs besides its chunk of programs."""
        empty = np.zeros(0)
        return Job(self.character.xml, self.task_ref or self.task, self.task.senses, self.sim,
                   empty, empty, empty, empty, generation)

    def _simulate(self, programs: Programs, keys: list[bytes], cache: dict,
                  generation: int) -> None:
        n_scen = len(self.task.scenarios)
        if self.executor is None:
            results = [measure_programs(self.character, self.task, programs, self.sim,
                                        generation)]
            offsets = [0]
        else:
            results, offsets = measure_remote(self.executor, self._job_template(generation),
                                              programs, self.workers)
        for (measures, status, warnings), offset in zip(results, offsets, strict=True):
            for text in warnings.values():
                for name in text.split(", "):
                    self._last_warnings[name] = self._last_warnings.get(name, 0) + 1
            for i in range(status.shape[0] // n_scen):
                rows = slice(i * n_scen, (i + 1) * n_scen)
                cache[keys[offset + i]] = ({n: v[rows].copy() for n, v in measures.items()},
                                           status[rows].copy())
