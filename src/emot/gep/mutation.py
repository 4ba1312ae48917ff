"""Point mutation of symbols, Dc symbols and constants; constant tuning.

Rates of `mutate`, `mutate_dc` and `mutate_constants` are probabilities per position;
`tune_constants` picks chromosomes with its rate. A mutated position always changes: a head
symbol becomes another symbol (a function with the spec's function probability), a tail
symbol another terminal, a Dc symbol another Dc index, a constant a new random constant.
"""

from __future__ import annotations

import numpy as np

from emot.gep.genome import (
    GenomeSpec,
    Population,
    random_constants,
    random_head_symbols,
)


def _other_in_range(rng: np.random.Generator, old: np.ndarray, lo: int, n: int) -> np.ndarray:
    """For each entry of `old` (in lo..lo+n-1), a uniformly drawn different value."""
    if n < 2:
        return old.copy()
    shift = rng.integers(1, n, old.shape)
    return (lo + (old.astype(np.int64) - lo + shift) % n).astype(old.dtype)


def _other_head_symbols(rng: np.random.Generator, spec: GenomeSpec, old: np.ndarray
                        ) -> np.ndarray:
    new = random_head_symbols(rng, spec, old.shape)
    same = new == old
    while same.any() and spec.n_symbols > 1:
        new[same] = random_head_symbols(rng, spec, (int(same.sum()),))
        same = new == old
    return new


def mutate(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
           ) -> Population:
    """Point mutations of the genes: head any symbol, tail terminals only."""
    genes = pop.genes.copy()
    hit = rng.random(genes.shape) < rate
    head = np.zeros(genes.shape[2], dtype=bool)
    head[: spec.head] = True
    in_head = hit & head
    in_tail = hit & ~head
    genes[in_head] = _other_head_symbols(rng, spec, genes[in_head])
    genes[in_tail] = _other_in_range(rng, genes[in_tail], spec.n_functions, spec.n_terminals)
    return Population(genes, pop.dc, pop.constants)


def mutate_dc(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
              ) -> Population:
    """Point mutations of the Dc domains: each hit index becomes another index."""
    if not spec.has_constants:
        return pop
    dc = pop.dc.copy()
    hit = rng.random(dc.shape) < rate
    dc[hit] = _other_in_range(rng, dc[hit], 0, spec.n_constants)
    return Population(pop.genes, dc, pop.constants)


def mutate_constants(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
                     ) -> Population:
    """Each constant, with `rate`, is replaced by a new random constant in the range."""
    if not spec.has_constants:
        return pop
    constants = pop.constants.copy()
    hit = rng.random(constants.shape) < rate
    constants[hit] = random_constants(rng, spec, (int(hit.sum()),))
    return Population(pop.genes, pop.dc, constants)


def tune_constants(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float,
                   scale: float = 0.02) -> Population:
    """In each chromosome chosen with `rate`, one random constant takes a small step.

    The step is normal with a standard deviation of `scale` times the range's width (integer
    constants step by -1 or +1); the result is clipped to the range.
    """
    if not spec.has_constants:
        return pop
    constants = pop.constants.copy()
    n_pop, n_genes, n_const = constants.shape
    chosen = np.flatnonzero(rng.random(n_pop) < rate)
    genes = rng.integers(0, n_genes, chosen.size)
    slots = rng.integers(0, n_const, chosen.size)
    lo, hi = spec.constant_range
    if spec.integer_constants:
        step = rng.choice(np.array([-1.0, 1.0]), chosen.size)
        lo, hi = np.ceil(lo), np.floor(hi)
    else:
        step = rng.normal(0.0, scale * (hi - lo), chosen.size)
    constants[chosen, genes, slots] = np.clip(constants[chosen, genes, slots] + step, lo, hi)
    return Population(pop.genes, pop.dc, constants)
