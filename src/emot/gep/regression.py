"""Symbolic regression with Ferreira's fitness: the engine used on its own.

The genes of a chromosome are linked by a binary function (+ by default) into one expression;
fitness is Ferreira's sum over fitness cases of (selection range - error), so its maximum is
cases x range and a run succeeds when it reaches it. Selection reads that raw fitness
(roulette with elitism in her experiments); the engine's standardized fitness is
maximum - raw.
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numba
import numpy as np

from emot.errors import EmotError
from emot.gep.algorithm import ROULETTE, TOURNAMENT, Engine, _tell_kernel
from emot.gep.evaluate import apply, case_work, evaluate_cases, gene_cases, link
from emot.gep.fitness import ferreira_fitness, ferreira_one
from emot.gep.genome import Population
from emot.gep.karva import compile_gene, compile_population
from emot.gep.primitives import lookup
from emot.threads import default_threads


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
    """`raw_fitness_stepwise`'s kernels one individual at a time, every buffer allocated
    once per call: the same operations in the same order, so the same bits."""
    n_pop, n_genes, length = genes.shape
    n_cases = cases.shape[0]
    op = np.empty(length, np.int32)
    arg = np.empty(length, np.int32)
    value = np.empty(length)
    work, row = case_work(cases, length)
    outputs = np.empty((n_genes, n_cases))
    linked = np.empty(n_cases)
    for p in range(n_pop):
        for g in range(n_genes):
            size = compile_gene(genes[p, g], dc[p, g], constants[p, g], arities, opcodes,
                                n_functions, constant_symbol, op, arg, value)
            gene_cases(op, arg, value, size, work, row, outputs[g])
        for j in range(n_cases):  # as _link: left to right
            acc = outputs[0, j]
            for g in range(1, n_genes):
                acc = apply(link_opcode, acc, outputs[g, j], 0.0)
            linked[j] = acc
        out[p] = ferreira_one(linked, target, selection_range, precision, relative)


@dataclass(frozen=True)
class RegressionRun:
    best: Population  # one individual
    best_fitness: float
    max_fitness: float
    success_generation: int | None  # first generation holding a perfect individual
    generations: int  # generations evaluated (the initial one included)
    evaluations: int
    best_per_generation: tuple[float, ...]


def _check_selection(engine: Engine) -> None:
    if engine.config.selection not in ("tournament", "roulette"):
        raise EmotError(f"symbolic regression selects by tournament or roulette over Ferreira's "
                        f"fitness, not {engine.config.selection!r}")


def run_regression(rng: np.random.Generator, engine: Engine, problem: RegressionProblem,
                   generations: int, stop_on_success: bool = True) -> RegressionRun:
    """Evolve for `generations` reproductions (generation 0 is the initial population).

    The whole run is one compiled call (`run_regression_stepwise`, one Python step per
    generation, is its oracle): the same draws from `rng`, the same result, and `rng` left
    where the stepwise run leaves it."""
    _check_selection(engine)
    state = engine.init(rng)
    saved = rng.bit_generator.state
    seeds = np.asarray(rng.bit_generator.random_raw(max(generations, 1)), np.uint64)
    spec, c, pop = engine.spec, engine.config, state.population
    lo, hi = spec.constant_range
    history = np.empty(generations + 1)
    best = pop.take(np.array([0]))
    evaluated, success = _run_kernel(
        seeds, pop.genes.copy(), pop.dc.copy(), pop.constants.copy(), spec.has_constants,
        generations, stop_on_success,
        problem.max_fitness, 1e-9 * problem.max_fitness, spec.arities, spec.opcodes,
        spec.n_functions, spec.constant_symbol, problem.cases, problem.target,
        lookup(problem.link).opcode, problem.selection_range, problem.precision,
        problem.relative, c.elites, c.selection == "tournament", c.tournament_size, spec.head,
        spec.n_symbols, spec.head_function_probability, spec.n_constants, lo, hi,
        spec.integer_constants, engine._rates, engine._lengths, c.tuning_scale,
        history, best.genes, best.dc, best.constants)
    rng.bit_generator.state = saved  # as many draws as the stepwise run made: one per tell
    if evaluated > 1:
        rng.bit_generator.random_raw(evaluated - 1)
    hist = tuple(float(v) for v in history[:evaluated])
    return RegressionRun(best, float(np.max(history[:evaluated])), problem.max_fitness,
                         None if success < 0 else int(success), evaluated,
                         evaluated * pop.size, hist)


@numba.njit(cache=True, nogil=True)  # nogil: run_regressions runs many at once
def _run_kernel(seeds, genes, dc, constants, has_constants, generations, stop_on_success,
                max_fitness,
                tolerance, arities, opcodes, n_functions, constant_symbol, cases, target,
                link_opcode, selection_range, precision, relative, n_elites, tournament,
                tournament_size, head, n_symbols, fprob, n_constants, lo, hi, integer, rates,
                lengths, tuning_scale, history, best_genes, best_dc, best_constants):
    """run_regression_stepwise's loop, generation for generation: returns (generations
    evaluated, first successful generation or -1); writes history and the best."""
    fit = np.empty(genes.shape[0])
    selection_code = TOURNAMENT if tournament else ROULETTE
    no_cases, no_eps = np.zeros((0, 0)), np.zeros(0)  # lexicase's, unused here
    no_dc = np.zeros((genes.shape[0], genes.shape[1], 1), np.int16)  # fitness needs one slot
    no_constants = np.zeros((genes.shape[0], genes.shape[1], 1))
    best_fit, success = -np.inf, -1
    for generation in range(generations + 1):
        fdc, fconstants = (dc, constants) if has_constants else (no_dc, no_constants)
        _fused_fitness(genes, fdc, fconstants, arities, opcodes, n_functions, constant_symbol,
                       cases, target, link_opcode, selection_range, precision, relative, fit)
        i = np.argmax(fit)
        history[generation] = fit[i]
        if fit[i] > best_fit:
            best_fit = fit[i]
            best_genes[0] = genes[i]
            best_dc[0] = dc[i]
            best_constants[0] = constants[i]
        if success < 0 and fit[i] >= max_fitness - tolerance:
            success = generation
            if stop_on_success:
                return generation + 1, success
        if generation < generations:
            std = max_fitness - fit
            elites = np.argsort(std, kind="mergesort")[:n_elites]  # stable, as tell's
            state = np.array([seeds[generation]], np.uint64)
            genes, dc, constants = _tell_kernel(
                state, genes, dc, constants, fit.copy(), no_cases, no_eps, elites,
                selection_code, tournament_size, head, n_functions, n_symbols, fprob,
                n_constants, lo, hi, integer, rates, lengths, tuning_scale)
    return generations + 1, success


def run_regressions(seeds: Sequence[np.random.SeedSequence], engine: Engine,
                    problem: RegressionProblem, generations: int,
                    stop_on_success: bool = True, threads: int | None = None
                    ) -> list[RegressionRun]:
    """`run_regression` once per seed, on `threads` threads at once (default: every core).

    A run depends only on its seed, so the results, in the seeds' order, are the same at any
    thread count; the compiled run releases the GIL, so the threads run on their own cores."""
    def one(seed: np.random.SeedSequence) -> RegressionRun:
        return run_regression(np.random.default_rng(seed), engine, problem, generations,
                              stop_on_success)

    n = min(len(seeds), threads or default_threads())
    if n <= 1:
        return [one(s) for s in seeds]
    with ThreadPoolExecutor(n) as pool:
        return list(pool.map(one, seeds))


def run_regression_stepwise(rng: np.random.Generator, engine: Engine,
                            problem: RegressionProblem, generations: int,
                            stop_on_success: bool = True) -> RegressionRun:
    """One Python step per generation through the engine's public ask/tell (the oracle of
    `run_regression`)."""
    _check_selection(engine)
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
