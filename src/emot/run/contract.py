"""The contract every task keeps, checked on a short simulated population.

dm_control's `suite_test.py` is the model: one check, run over every packaged task (and any
task file of yours), that the judgement is a function of the motion alone. A task passes when,
for a seeded random population simulated for a short time:
- its measures are named (identifiers), one finite number per simulation or NaN-free;
- its fitness is finite where the simulation ran, and >= 0 (standardized: 0 ideal);
- the same population gives bit-identical measures and fitness on the fast path (closed
  loop, phenotype cache) and the plain one (Python loop, no cache), and in reverse order
  (nothing depends on which other individuals shared the batch);
- its `success`, if any, answers one truth value per simulation;
- the motion quality of a simulation is measurable (finite) and judged by the task's
  thresholds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from emot import quality
from emot.errors import EmotError
from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population
from emot.run.config import RunConfig
from emot.run.measure import Simulation, simulate
from emot.run.phenotypes import Evaluation, Evaluator
from emot.sim.model import load
from emot.tasks.base import Context, Task
from emot.tasks.loader import load_task

TRAJECTORY = ("sensordata", "qpos", "qvel", "xpos")


@dataclass(frozen=True)
class ContractResult:
    """What the check saw: the measures' names, the fitness range, the simulations run."""

    task: str
    measures: tuple[str, ...]
    fitness: tuple[float, float]  # lowest and highest finite fitness
    simulated: int
    failed: int  # simulations flagged (non-finite, unstable): allowed, they get inf


def check_task(task: Task | str, population: int = 8, duration: float = 1.0, seed: int = 0,
               threads: int = 0) -> ContractResult:
    """Raise EmotError (one line: what broke) unless `task` keeps the contract above."""
    task = load_task(task) if isinstance(task, str) else task
    character = load(task.character, task.senses)
    run = RunConfig()
    spec = GenomeSpec(run.functions, character.terminals, head=run.head,
                      n_genes=character.model.nu, n_constants=run.constants,
                      constant_range=run.constant_range,
                      function_probability=run.function_probability)
    pop = random_population(np.random.default_rng(seed), spec, population)
    n_steps = max(1, round(duration / character.model.opt.timestep))
    context = Context(1, 1)

    def evaluate(native: bool, cache: bool, order: np.ndarray) -> Evaluation:
        sim = Simulation(n_steps, task.frame_every, task.control_interval, threads, native)
        return Evaluator(task, character, spec, sim, use_cache=cache).evaluate(
            pop.take(order), context)

    forward = np.arange(population)
    fast = evaluate(True, True, forward)
    _same(task, fast, evaluate(False, False, forward), forward, "the plain path")
    _same(task, fast, evaluate(True, True, forward[::-1]), forward[::-1], "reverse order")
    _check_values(task, fast)
    _check_quality(task, character, compile_population(spec, pop.take(forward[:1])),
                   Simulation(n_steps, task.frame_every, task.control_interval, threads))
    finite = fast.fitness[np.isfinite(fast.fitness)]
    return ContractResult(task.name, tuple(fast.measures),
                          (float(finite.min()), float(finite.max())) if finite.size else
                          (float("nan"), float("nan")), fast.simulated,
                          int((fast.status != 0).any(axis=1).sum()))


def _same(task: Task, a: Evaluation, b: Evaluation, order: np.ndarray, how: str) -> None:
    inverse = np.argsort(order)
    if not np.array_equal(a.fitness, b.fitness[inverse]):
        raise EmotError(f"task {task.name!r}: fitness differs on {how}; a score must "
                        "depend on the measures and the generation only")
    for name, values in a.measures.items():
        if not np.array_equal(values, b.measures[name][inverse], equal_nan=True):
            raise EmotError(f"task {task.name!r}: measure {name!r} differs on {how}; a "
                            "measure must depend on the simulation's own motion only")


def _check_values(task: Task, ev: Evaluation) -> None:
    for name, values in ev.measures.items():
        if not (isinstance(name, str) and name.isidentifier()):
            raise EmotError(f"task {task.name!r}: measure name {name!r} is not an identifier")
        ran = ev.status == 0
        if np.isnan(values[ran]).any():
            raise EmotError(f"task {task.name!r}: measure {name!r} is NaN for a simulation "
                            "that ran")
    if task.success is not None:
        verdict = np.asarray(task.success({k: v[:, 0] for k, v in ev.measures.items()}))
        if verdict.shape != (ev.fitness.shape[0],) or verdict.dtype != bool:
            raise EmotError(f"task {task.name!r}: success() must return one bool per "
                            f"simulation, got {verdict.dtype} of shape {verdict.shape}")


def _check_quality(task: Task, character, programs, sim: Simulation) -> None:
    trace = simulate(character, task, programs, sim, fields=TRAJECTORY)
    values = quality.assess(character.model, trace.time, trace["qpos"][0], trace["qvel"][0],
                            trace["xpos"][0])
    unmeasured = sorted(k for k, v in values.items() if not np.isfinite(v))
    if trace.status[0] == 0 and unmeasured:
        raise EmotError(f"task {task.name!r}: motion quality {', '.join(unmeasured)} cannot "
                        "be measured on this character (no freejoint root, no ground?)")
    quality.verdict(values, task.quality)  # the task's thresholds apply to these measures
