"""The GEP loop over explicit state: `init`, `ask`, `tell`.

`Engine` holds the genome spec and the configuration (both frozen); a `GepState` holds the
population and the generation. Every random draw comes from the `np.random.Generator` passed
in, so the same seed and the same fitness values give the same populations.

One `tell` is one reproduction (Ferreira 2001, Fig. 3.4): the best `elites` individuals are
cloned unchanged; the others are selected (tournament or roulette) and then modified by the
operators in Ferreira's order: mutation, IS, RIS, gene transposition, one-point, two-point and
gene recombination, then the GEP-RNC operators (Dc mutation, Dc-specific IS, constant
mutation, constant tuning). Each operator runs at its own rate on the selected chromosomes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from emot.gep import mutation, recombination, selection, transposition
from emot.gep.fitness import adjusted, normalized
from emot.gep.genome import GenomeSpec, Population, random_population, validate

SELECTIONS = ("tournament", "roulette")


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


RATE_FIELDS = ("mutation", "is_transposition", "ris_transposition", "gene_transposition",
               "one_point", "two_point", "gene_recombination", "dc_mutation",
               "dc_transposition", "constant_mutation", "constant_tuning")


def check_config(c: GepConfig) -> None:
    """Raise ValueError with one line saying what is out of range."""
    if c.population_size < 2:
        raise ValueError(f"population size must be at least 2, not {c.population_size}")
    if c.selection not in SELECTIONS:
        raise ValueError(f"selection must be one of {', '.join(SELECTIONS)}, not {c.selection!r}")
    if not 1 <= c.tournament_size <= c.population_size:
        raise ValueError(f"tournament size {c.tournament_size} must be within "
                         f"1..{c.population_size} (the population size)")
    if not 0 <= c.elites < c.population_size:
        raise ValueError(f"elites must be within 0..{c.population_size - 1}, not {c.elites}")
    for name in RATE_FIELDS:
        value = getattr(c, name)
        if not 0.0 <= value <= 1.0:
            raise ValueError(f"rate {name} = {value} is outside [0, 1]")
    if not c.transposition_lengths or min(c.transposition_lengths) < 1:
        raise ValueError("transposition lengths must be positive integers, e.g. 1,2,3")
    if not c.tuning_scale >= 0:
        raise ValueError(f"tuning scale must be non-negative, not {c.tuning_scale}")


@dataclass(frozen=True)
class GepState:
    population: Population
    generation: int = 0


@dataclass(frozen=True)
class Engine:
    """A GEP engine: a genome spec and a configuration."""

    spec: GenomeSpec
    config: GepConfig = GepConfig()

    def init(self, rng: np.random.Generator) -> GepState:
        """A random initial population (generation 0)."""
        return GepState(random_population(rng, self.spec, self.config.population_size), 0)

    def ask(self, state: GepState) -> Population:
        """The population to evaluate now."""
        return state.population

    def tell(self, rng: np.random.Generator, state: GepState, standardized: np.ndarray,
             weights: np.ndarray | None = None) -> GepState:
        """Reproduce from standardized fitness (lower is better; non-finite counts as worst).

        Selection reads `weights` (non-negative, higher is better) when given, e.g. Ferreira's
        raw fitness for roulette; by default the normalized adjusted fitness (EMOT eq. 4).
        """
        pop = state.population
        std = _checked_fitness(standardized, pop.size)
        if weights is None:
            weights = normalized(adjusted(std))
        order = np.argsort(std, kind="stable")
        elites = pop.take(order[: self.config.elites])
        n = pop.size - self.config.elites
        if self.config.selection == "tournament":
            parents = selection.tournament(rng, weights, n, self.config.tournament_size)
        else:
            parents = selection.roulette(rng, weights, n)
        offspring = modify(rng, self.spec, self.config, pop.take(parents))
        genes, dc, consts = (np.concatenate([getattr(elites, f), getattr(offspring, f)])
                             for f in ("genes", "dc", "constants"))
        return GepState(Population(genes, dc, consts), state.generation + 1)


def _checked_fitness(standardized: np.ndarray, size: int) -> np.ndarray:
    std = np.asarray(standardized, dtype=np.float64)
    if std.shape != (size,):
        raise ValueError(f"fitness has shape {std.shape}, expected ({size},)")
    return np.where(np.isfinite(std), std, np.inf)


def modify(rng: np.random.Generator, spec: GenomeSpec, c: GepConfig, pop: Population
           ) -> Population:
    """Apply every operator at its rate, in Ferreira's order."""
    lengths = c.transposition_lengths
    pop = mutation.mutate(rng, spec, pop, c.mutation)
    pop = transposition.transpose_is(rng, spec, pop, c.is_transposition, lengths)
    pop = transposition.transpose_ris(rng, spec, pop, c.ris_transposition, lengths)
    pop = transposition.transpose_gene(rng, spec, pop, c.gene_transposition)
    pop = recombination.recombine_one_point(rng, spec, pop, c.one_point)
    pop = recombination.recombine_two_point(rng, spec, pop, c.two_point)
    pop = recombination.recombine_genes(rng, spec, pop, c.gene_recombination)
    if spec.has_constants:
        pop = mutation.mutate_dc(rng, spec, pop, c.dc_mutation)
        pop = transposition.transpose_dc_is(rng, spec, pop, c.dc_transposition, lengths)
        pop = mutation.mutate_constants(rng, spec, pop, c.constant_mutation)
        pop = mutation.tune_constants(rng, spec, pop, c.constant_tuning, c.tuning_scale)
    return pop


__all__ = ["Engine", "GepConfig", "GepState", "check_config", "modify", "validate"]
