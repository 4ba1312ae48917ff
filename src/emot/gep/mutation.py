"""Point mutation of symbols, Dc symbols and constants; constant tuning.

Rates of `mutate`, `mutate_dc` and `mutate_constants` are probabilities per position;
`tune_constants` picks chromosomes with its rate. A mutated position always changes: a head
symbol becomes another symbol (a function with the spec's function probability), a tail
symbol another terminal, a Dc symbol another Dc index, a constant a new random constant.

The kernels are numba functions that draw from the `np.random.Generator` passed in (numba
shares its bit generator, so the stream is the same as numpy's) and work in place; the public
functions copy and return a new Population.
"""

from __future__ import annotations

import numba
import numpy as np

from emot.gep import rand
from emot.gep.genome import GenomeSpec, Population


@numba.njit(cache=True)
def head_symbol(state, n_functions, n_symbols, function_probability):
    """A random head symbol: a function with `function_probability`, else a terminal."""
    if n_functions > 0 and (rand.random(state) < function_probability or n_symbols == n_functions):
        return rand.integers(state, 0, n_functions)
    return rand.integers(state, n_functions, n_symbols)


@numba.njit(cache=True)
def _other(state, old, lo, n):
    """A uniformly drawn value of lo..lo+n-1 other than `old` (n >= 2)."""
    return lo + (old - lo + rand.integers(state, 1, n)) % n


@numba.njit(cache=True)
def _gap(state, rate):
    """Positions to the next hit when each is hit independently with `rate`: geometric, so
    the kernels draw once per hit instead of once per position (same distribution)."""
    if rate >= 1.0:
        return 1
    return rand.geometric(state, rate)


@numba.njit(cache=True)
def mutate_kernel(state, genes, head, n_functions, n_symbols, function_probability, rate):
    if rate <= 0.0:
        return
    length = genes.shape[2]
    n_terminals = n_symbols - n_functions
    flat = genes.reshape(-1)
    pos = _gap(state, rate) - 1
    while pos < flat.shape[0]:
        k = pos % length
        old = flat[pos]
        if k < head:
            new = old
            for _ in range(1000):  # rejection; bounded for degenerate alphabets
                new = head_symbol(state, n_functions, n_symbols, function_probability)
                if new != old:
                    break
            flat[pos] = new
        elif n_terminals >= 2:
            flat[pos] = _other(state, old, n_functions, n_terminals)
        pos += _gap(state, rate)


@numba.njit(cache=True)
def mutate_dc_kernel(state, dc, n_constants, rate):
    if rate <= 0.0 or n_constants < 2:
        return
    flat = dc.reshape(-1)
    pos = _gap(state, rate) - 1
    while pos < flat.shape[0]:
        flat[pos] = _other(state, flat[pos], 0, n_constants)
        pos += _gap(state, rate)


@numba.njit(cache=True)
def random_constant(state, lo, hi, integer):
    if integer:
        return float(rand.integers(state, int(np.ceil(lo)), int(np.floor(hi)) + 1))
    return rand.uniform(state, lo, hi)


@numba.njit(cache=True)
def mutate_constants_kernel(state, constants, lo, hi, integer, rate):
    if rate <= 0.0:
        return
    flat = constants.reshape(-1)
    pos = _gap(state, rate) - 1
    while pos < flat.shape[0]:
        flat[pos] = random_constant(state, lo, hi, integer)
        pos += _gap(state, rate)


@numba.njit(cache=True)
def tune_constants_kernel(state, constants, lo, hi, integer, rate, scale):
    n_pop, n_genes, n_const = constants.shape
    if integer:
        lo, hi = np.ceil(lo), np.floor(hi)
    for i in range(n_pop):
        if rand.random(state) >= rate or n_const == 0:
            continue
        g = rand.integers(state, 0, n_genes)
        k = rand.integers(state, 0, n_const)
        if integer:
            step = 1.0 if rand.random(state) < 0.5 else -1.0
        else:
            step = rand.normal(state, 0.0, scale * (hi - lo))
        constants[i, g, k] = min(max(constants[i, g, k] + step, lo), hi)


def mutate(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
           ) -> Population:
    """Point mutations of the genes: head any symbol, tail terminals only."""
    genes = pop.genes.copy()
    mutate_kernel(rand.seed_from(rng), genes, spec.head, spec.n_functions, spec.n_symbols,
                  spec.head_function_probability, rate)
    return Population(genes, pop.dc, pop.constants)


def mutate_dc(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
              ) -> Population:
    """Point mutations of the Dc domains: each hit index becomes another index."""
    if not spec.has_constants:
        return pop
    dc = pop.dc.copy()
    mutate_dc_kernel(rand.seed_from(rng), dc, spec.n_constants, rate)
    return Population(pop.genes, dc, pop.constants)


def mutate_constants(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
                     ) -> Population:
    """Each constant, with `rate`, is replaced by a new random constant in the range."""
    if not spec.has_constants:
        return pop
    constants = pop.constants.copy()
    lo, hi = spec.constant_range
    mutate_constants_kernel(rand.seed_from(rng), constants, lo, hi, spec.integer_constants,
                            rate)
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
    lo, hi = spec.constant_range
    tune_constants_kernel(rand.seed_from(rng), constants, lo, hi, spec.integer_constants, rate,
                          scale)
    return Population(pop.genes, pop.dc, constants)
