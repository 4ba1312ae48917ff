"""The GEP loop over explicit state: `init`, `ask`, `tell`.

`Engine` holds the genome spec and the configuration (both frozen); a `GepState` holds the
population and the generation. Every random draw comes from the `np.random.Generator` passed
in, so the same seed and the same fitness values give the same populations.

One `tell` is one reproduction (Ferreira 2001, Fig. 3.4): the best `elites` individuals are
cloned unchanged; the others are selected (tournament, roulette, or lexicase over the fitness
cases' own scores) and then modified by the
operators in Ferreira's order: mutation, IS, RIS, gene transposition, one-point, two-point and
gene recombination, then the GEP-RNC operators (Dc mutation, Dc-specific IS, constant
mutation, constant tuning). Each operator runs at its own rate on the selected chromosomes.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numba
import numpy as np

from emot.errors import EmotError
from emot.gep import mutation, rand, recombination, selection, transposition
from emot.gep.fitness import adjusted, normalized
from emot.gep.genome import GenomeSpec, Population, random_population

SELECTIONS = ("tournament", "roulette", "lexicase")
TOURNAMENT, ROULETTE, LEXICASE = 0, 1, 2  # each selection's code in the compiled kernels
SELECTION_CODES = {"tournament": TOURNAMENT, "roulette": ROULETTE, "lexicase": LEXICASE}


@dataclass(frozen=True)
class GepConfig:
    """Population, selection and operator rates. Defaults: the EMOT paper's Table 2."""

    population_size: int = 100
    selection: str = "tournament"
    tournament_size: int = 6
    elites: int = 1
    mutation: float = 0.01
    is_transposition: float = 0.1
    ris_transposition: float = 0.1
    transposition_lengths: tuple[int, ...] = (1, 2, 3, 4)
    gene_transposition: float = 0.05
    one_point: float = 0.2
    two_point: float = 0.5
    gene_recombination: float = 0.1
    dc_mutation: float = 0.01
    dc_transposition: float = 0.1
    constant_mutation: float = 0.05
    constant_tuning: float = 0.9
    tuning_scale: float = 0.02

    def __post_init__(self) -> None:
        object.__setattr__(self, "transposition_lengths", tuple(self.transposition_lengths))
        check_config(self)


class Rates(NamedTuple):
    """Every operator's rate, by name, as the compiled kernels read them."""

    mutation: float
    is_transposition: float
    ris_transposition: float
    gene_transposition: float
    one_point: float
    two_point: float
    gene_recombination: float
    dc_mutation: float
    dc_transposition: float
    constant_mutation: float
    constant_tuning: float


RATE_FIELDS = Rates._fields


def check_config(c: GepConfig) -> None:
    """Raise EmotError with one line saying what is out of range."""
    for name in ("population_size", "tournament_size", "elites"):
        value = getattr(c, name)
        if not isinstance(value, int | np.integer) or isinstance(value, bool):
            raise EmotError(f"{name} must be a whole number, not {value!r}")
    for name in (*RATE_FIELDS, "tuning_scale"):
        value = getattr(c, name)
        if not isinstance(value, int | float | np.floating) or isinstance(value, bool):
            raise EmotError(f"{name} must be a number, not {value!r}")
    if not all(isinstance(v, int | np.integer) and not isinstance(v, bool)
               for v in c.transposition_lengths):
        raise EmotError("transposition lengths must be positive integers, e.g. 1,2,3")
    if c.population_size < 2:
        raise EmotError(f"population size must be at least 2, not {c.population_size}")
    if c.selection not in SELECTIONS:
        raise EmotError(f"selection must be one of {', '.join(SELECTIONS)}, not {c.selection!r}")
    if not 1 <= c.tournament_size <= c.population_size:
        raise EmotError(f"tournament size {c.tournament_size} must be within "
                         f"1..{c.population_size} (the population size)")
    if not 0 <= c.elites < c.population_size:
        raise EmotError(f"elites must be within 0..{c.population_size - 1}, not {c.elites}")
    for name in RATE_FIELDS:
        value = getattr(c, name)
        if not 0.0 <= value <= 1.0:
            raise EmotError(f"rate {name} = {value} is outside [0, 1]")
    if not c.transposition_lengths or min(c.transposition_lengths) < 1:
        raise EmotError("transposition lengths must be positive integers, e.g. 1,2,3")
    if not c.tuning_scale >= 0:
        raise EmotError(f"tuning scale must be non-negative, not {c.tuning_scale}")


@dataclass(frozen=True)
class GepState:
    population: Population
    generation: int = 0


@dataclass(frozen=True)
class Engine:
    """A GEP engine: a genome spec and a configuration."""

    spec: GenomeSpec
    config: GepConfig = GepConfig()

    @cached_property
    def _rates(self) -> Rates:
        return _rates(self.config)

    @cached_property
    def _lengths(self) -> np.ndarray:
        return np.asarray(self.config.transposition_lengths, np.int64)

    def init(self, rng: np.random.Generator) -> GepState:
        """A random initial population (generation 0)."""
        return GepState(random_population(rng, self.spec, self.config.population_size), 0)

    def ask(self, state: GepState) -> Population:
        """The population to evaluate now."""
        return state.population

    def tell(self, rng: np.random.Generator, state: GepState, standardized: np.ndarray,
             weights: np.ndarray | None = None, cases: np.ndarray | None = None
             ) -> GepState:
        """Reproduce from standardized fitness (lower is better; non-finite counts as worst).

        Selection reads `weights` (non-negative, higher is better) when given, e.g. Ferreira's
        raw fitness for roulette; by default the normalized adjusted fitness (EMOT eq. 4).
        Lexicase reads `cases` instead: each fitness case's standardized score [P, S], of
        which `standardized` is the aggregate (the elites are the aggregate's best).
        """
        return self._tell(_tell_kernel, rng, state, standardized, weights, cases)

    def tell_stepwise(self, rng: np.random.Generator, state: GepState,
                      standardized: np.ndarray, weights: np.ndarray | None = None,
                      cases: np.ndarray | None = None) -> GepState:
        """`tell` with the fused kernel's own source run by Python, which calls the
        selection and operator kernels one by one on one stream: the oracle of `tell`."""
        return self._tell(_tell_kernel.py_func, rng, state, standardized, weights, cases)

    def _tell(self, kernel, rng: np.random.Generator, state: GepState,
              standardized: np.ndarray, weights: np.ndarray | None,
              cases: np.ndarray | None) -> GepState:
        pop = state.population
        std = _checked_fitness(standardized, pop.size)
        if weights is None:
            weights = normalized(adjusted(std))
        c, spec = self.config, self.spec
        cases, eps = _lexicase_cases(c.selection, cases, pop.size)
        elites = np.argsort(std, kind="stable")[: c.elites]
        lo, hi = spec.constant_range
        genes, dc, consts = kernel(
            rand.seed_from(rng), pop.genes, pop.dc, pop.constants,
            np.ascontiguousarray(weights, np.float64), cases, eps, elites,
            SELECTION_CODES[c.selection], c.tournament_size, spec.head, spec.n_functions,
            spec.n_symbols, spec.head_function_probability, spec.n_constants, lo, hi,
            spec.integer_constants, self._rates, self._lengths, c.tuning_scale)
        return GepState(Population(genes, dc, consts), state.generation + 1)


def _lexicase_cases(method: str, cases: np.ndarray | None, size: int
                    ) -> tuple[np.ndarray, np.ndarray]:
    """The per-case scores and epsilons lexicase reads (empty for the other selections)."""
    if method != "lexicase":
        return np.zeros((0, 0)), np.zeros(0)
    if cases is None:
        raise EmotError("lexicase selection needs each fitness case's score (cases=...); "
                        "use tournament or roulette where there is one fitness per individual")
    cases = selection.checked_cases(cases, size)
    return cases, selection.case_epsilon(cases)


def _checked_fitness(standardized: np.ndarray, size: int) -> np.ndarray:
    std = np.asarray(standardized, dtype=np.float64)
    if std.shape != (size,):
        raise EmotError(f"fitness has shape {std.shape}, expected ({size},)")
    finite = np.isfinite(std)
    return std if finite.all() else np.where(finite, std, np.inf)


def modify(rng: np.random.Generator, spec: GenomeSpec, c: GepConfig, pop: Population
           ) -> Population:
    """Apply every operator at its rate, in Ferreira's order, in one compiled call.

    Equivalent to `modify_stepwise` draw for draw (tested); one compiled call instead of one
    per operator is what makes a small population's generation cheap.
    """
    return _modify(_modify_kernel, rng, spec, c, pop)


def modify_stepwise(rng: np.random.Generator, spec: GenomeSpec, c: GepConfig, pop: Population
                    ) -> Population:
    """`modify` with the fused kernel's own source run by Python, calling each operator
    kernel in turn on one stream (the oracle of the fused kernel)."""
    return _modify(_modify_kernel.py_func, rng, spec, c, pop)


def _modify(kernel, rng: np.random.Generator, spec: GenomeSpec, c: GepConfig,
            pop: Population) -> Population:
    out = pop.copy()
    lo, hi = spec.constant_range
    kernel(rand.seed_from(rng), out.genes, out.dc, out.constants, spec.head,
           spec.n_functions, spec.n_symbols, spec.head_function_probability,
           spec.n_constants, lo, hi, spec.integer_constants, _rates(c),
           np.asarray(c.transposition_lengths, np.int64), c.tuning_scale)
    return out


@numba.njit(cache=True)
def _tell_kernel(state, genes, dc, constants, weights, cases, eps, elites, selection_code,
                 tournament_size, head, n_functions, n_symbols, fprob, n_constants, lo, hi,
                 integer, rates, lengths, tuning_scale):
    n_pop = genes.shape[0]
    n = n_pop - elites.shape[0]
    if selection_code == TOURNAMENT:
        parents = selection.tournament_kernel(state, weights, n, tournament_size)
    elif selection_code == ROULETTE:
        parents = selection.roulette_kernel(state, weights, n)
    else:
        parents = selection.lexicase_kernel(state, cases, eps, n)
    order = np.concatenate((elites, parents))
    new_genes, new_dc, new_constants = genes[order], dc[order], constants[order]
    k = elites.shape[0]
    _modify_kernel(state, new_genes[k:], new_dc[k:], new_constants[k:], head, n_functions,
                   n_symbols, fprob, n_constants, lo, hi, integer, rates, lengths,
                   tuning_scale)
    return new_genes, new_dc, new_constants


def _rates(c: GepConfig) -> Rates:
    return Rates(*(float(getattr(c, name)) for name in RATE_FIELDS))


@numba.njit(cache=True)
def _modify_kernel(state, genes, dc, constants, head, n_functions, n_symbols, fprob,
                   n_constants, lo, hi, integer, rates, lengths, tuning_scale):
    mutation.mutate_kernel(state, genes, head, n_functions, n_symbols, fprob, rates.mutation)
    transposition.transpose_is_kernel(state, genes, head, rates.is_transposition, lengths)
    transposition.transpose_ris_kernel(state, genes, head, n_functions,
                                       rates.ris_transposition, lengths)
    transposition.transpose_gene_kernel(state, genes, dc, constants, rates.gene_transposition)
    recombination.recombine_kernel(state, genes, dc, constants, rates.one_point, 1)
    recombination.recombine_kernel(state, genes, dc, constants, rates.two_point, 2)
    recombination.recombine_genes_kernel(state, genes, dc, constants, rates.gene_recombination)
    if n_constants > 0:
        mutation.mutate_dc_kernel(state, dc, n_constants, rates.dc_mutation)
        transposition.transpose_dc_is_kernel(state, dc, rates.dc_transposition, lengths)
        mutation.mutate_constants_kernel(state, constants, lo, hi, integer,
                                         rates.constant_mutation)
        mutation.tune_constants_kernel(state, constants, lo, hi, integer,
                                       rates.constant_tuning, tuning_scale)
