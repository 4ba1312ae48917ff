"""Symbolic regression with Ferreira's fitness: the engine used on its own.

The genes of a chromosome are linked by a binary function (+ by default) into one expression;
fitness is Ferreira's sum over fitness cases of (selection range - error), so its maximum is
cases x range and a run succeeds when it reaches it. Selection reads that raw fitness
(roulette with elitism in her experiments); the engine's standardized fitness is
maximum - raw.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from emot.gep.algorithm import Engine
from emot.gep.evaluate import evaluate_cases, link
from emot.gep.fitness import ferreira_fitness
from emot.gep.genome import Population
from emot.gep.karva import compile_population
from emot.gep.primitives import lookup


@dataclass(frozen=True)
class RegressionProblem:
    """Fitness cases `[N, C]` (columns in the spec's terminal order) and targets `[N]`."""

    cases: np.ndarray
    target: np.ndarray
    selection_range: float = 100.0
    precision: float = 0.01
    relative: bool = False
    link: str = "add"

    def __post_init__(self) -> None:
        cases = np.atleast_2d(np.asarray(self.cases, dtype=np.float64))
        target = np.asarray(self.target, dtype=np.float64).reshape(-1)
        if cases.shape[0] != target.shape[0]:
            raise ValueError(f"{cases.shape[0]} fitness cases but {target.shape[0]} targets")
        if lookup(self.link).arity != 2:
            raise ValueError(f"the linking function must take two arguments: {self.link!r}")
        if not self.selection_range > 0 or not self.precision >= 0:
            raise ValueError("selection range must be positive and precision non-negative")
        object.__setattr__(self, "cases", cases)
        object.__setattr__(self, "target", target)

    @property
    def max_fitness(self) -> float:
        return self.target.shape[0] * self.selection_range


def predict(engine: Engine, population: Population, cases: np.ndarray, link_name: str
            ) -> np.ndarray:
    """Linked output of every individual on the cases: `[P, N]`."""
    outputs = evaluate_cases(compile_population(engine.spec, population), cases)
    return link(outputs, lookup(link_name).opcode)


def raw_fitness(engine: Engine, population: Population, problem: RegressionProblem
                ) -> np.ndarray:
    pred = predict(engine, population, problem.cases, problem.link)
    return ferreira_fitness(pred, problem.target, problem.selection_range, problem.precision,
                            problem.relative)


@dataclass(frozen=True)
class RegressionRun:
    best: Population  # one individual
    best_fitness: float
    max_fitness: float
    success_generation: int | None  # first generation holding a perfect individual
    generations: int  # generations evaluated (the initial one included)
    evaluations: int
    best_per_generation: tuple[float, ...]


def run_regression(rng: np.random.Generator, engine: Engine, problem: RegressionProblem,
                   generations: int, stop_on_success: bool = True) -> RegressionRun:
    """Evolve for `generations` reproductions (generation 0 is the initial population)."""
    state = engine.init(rng)
    best, best_fit, success, history, evaluations = None, -np.inf, None, [], 0
    tolerance = 1e-9 * problem.max_fitness
    for generation in range(generations + 1):
        pop = engine.ask(state)
        fit = raw_fitness(engine, pop, problem)
        evaluations += pop.size
        i = int(np.argmax(fit))
        history.append(float(fit[i]))
        if fit[i] > best_fit:
            best, best_fit = pop.take(np.array([i])), float(fit[i])
        if success is None and fit[i] >= problem.max_fitness - tolerance:
            success = generation
            if stop_on_success:
                break
        if generation < generations:
            state = engine.tell(rng, state, problem.max_fitness - fit, weights=fit)
    return RegressionRun(best, best_fit, problem.max_fitness, success, len(history),
                         evaluations, tuple(history))
