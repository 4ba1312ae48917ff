"""Symbolic regression with Ferreira's fitness: the engine used on its own.

The genes of a chromosome are linked by a binary function (+ by default) into one expression;
fitness is Ferreira's sum over fitness cases of (selection range - error), so its maximum is
cases x range and a run succeeds when it reaches it. Selection reads that raw fitness
(roulette with elitism in her experiments); the engine's standardized fitness is
maximum - raw.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from emot.errors import EmotError
from emot.gep.algorithm import Engine
from emot.gep.evaluate import _cases, _link, evaluate_cases, link
from emot.gep.fitness import _ferreira, ferreira_fitness
from emot.gep.genome import Population
from emot.gep.karva import _compile, compile_population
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
            raise EmotError(f"{cases.shape[0]} fitness cases but {target.shape[0]} targets")
        if lookup(self.link).arity != 2:
            raise EmotError(f"the linking function must take two arguments: {self.link!r}")
        if not self.selection_range > 0 or not self.precision >= 0:
            raise EmotError("selection range must be positive and precision non-negative")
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


def raw_fitness_stepwise(engine: Engine, population: Population, problem: RegressionProblem
                         ) -> np.ndarray:
    """Ferreira fitness `[P]` through the public kernels one by one (the oracle)."""
    pred = predict(engine, population, problem.cases, problem.link)
    return ferreira_fitness(pred, problem.target, problem.selection_range, problem.precision,
                            problem.relative)


def raw_fitness(engine: Engine, population: Population, problem: RegressionProblem
                ) -> np.ndarray:
    """Ferreira fitness `[P]`: decode, evaluate, link and score in one compiled call."""
    spec = engine.spec
    genes = population.genes
    n_pop, n_genes, _ = genes.shape
    has_c = spec.has_constants
    dc = population.dc if has_c else np.zeros((n_pop, n_genes, 1), np.int16)
    consts = population.constants if has_c else np.zeros((n_pop, n_genes, 1))
    out = np.empty(n_pop)
    _fused_fitness(genes, dc, consts, spec.arities, spec.opcodes, spec.n_functions,
                   spec.constant_symbol, problem.cases, problem.target,
                   lookup(problem.link).opcode, problem.selection_range, problem.precision,
                   problem.relative, out)
    return out


@numba.njit(cache=True)
def _fused_fitness(genes, dc, constants, arities, opcodes, n_functions, constant_symbol,
                   cases, target, link_opcode, selection_range, precision, relative, out):
    n_pop, n_genes, length = genes.shape
    op = np.empty((1, n_genes, length), np.int32)
    arg = np.empty((1, n_genes, length), np.int32)
    value = np.empty((1, n_genes, length))
    size = np.empty((1, n_genes), np.int32)
    outputs = np.empty((1, n_genes, cases.shape[0]))
    linked = np.empty((1, cases.shape[0]))
    score = np.empty(1)
    for p in range(n_pop):
        _compile(genes[p : p + 1], dc[p : p + 1], constants[p : p + 1], arities, opcodes,
                 n_functions, constant_symbol, op, arg, value, size)
        _cases(op, arg, value, size, cases, outputs)
        _link(outputs, link_opcode, linked)
        _ferreira(linked, target, selection_range, precision, relative, score)
        out[p] = score[0]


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
