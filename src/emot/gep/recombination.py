"""One-point, two-point and gene recombination (Ferreira 2001, §3.3.3).

Chromosomes are chosen with the operator's rate (a probability per chromosome), shuffled and
paired; an odd one out is left unchanged. Both parents are cut at the same bonds of the
chromosome read gene by gene, each gene as head, tail, then Dc, and the two offspring replace
the parents. A gene's constant array travels with the first position of its Dc domain, the
part that indexes it. Gene recombination exchanges whole genes (with Dc and constants).
"""

from __future__ import annotations

import numba
import numpy as np

from emot.gep import rand
from emot.gep.genome import GenomeSpec, Population


@numba.njit(cache=True)
def _pairs(state, n, rate):
    """Chosen chromosomes, shuffled (Fisher-Yates), as consecutive pairs."""
    chosen = np.empty(n, np.int64)
    m = 0
    for i in range(n):
        if rand.random(state) < rate:
            chosen[m] = i
            m += 1
    for i in range(m - 1, 0, -1):
        j = rand.integers(state, 0, i + 1)
        chosen[i], chosen[j] = chosen[j], chosen[i]
    return chosen[: m // 2 * 2].reshape(-1, 2)


@numba.njit(cache=True)
def _swap_range(a, b, lo, hi):
    for k in range(lo, hi):
        a[k], b[k] = b[k], a[k]


@numba.njit(cache=True)
def _cross_pair(genes, dc, constants, i, j, lo, hi):
    """Exchange chromosome positions lo..hi-1 (gene by gene: head, tail, Dc) of i and j."""
    n_genes, length = genes.shape[1], genes.shape[2]
    d = dc.shape[2]
    row = length + d
    for g in range(n_genes):
        base = g * row
        # genes part of this gene: positions base .. base+length
        a, b = max(lo, base), min(hi, base + length)
        if a < b:
            _swap_range(genes[i, g], genes[j, g], a - base, b - base)
        a, b = max(lo, base + length), min(hi, base + row)
        if a < b:
            _swap_range(dc[i, g], dc[j, g], a - base - length, b - base - length)
        first_dc = base + length
        if d > 0 and lo <= first_dc < hi:
            _swap_range(constants[i, g], constants[j, g], 0, constants.shape[2])


@numba.njit(cache=True)
def recombine_kernel(state, genes, dc, constants, rate, n_cuts):
    n_pop, n_genes, length = genes.shape
    total = n_genes * (length + dc.shape[2])
    pairs = _pairs(state, n_pop, rate)
    for p in range(pairs.shape[0]):
        i, j = pairs[p, 0], pairs[p, 1]
        if n_cuts == 1 or total < 3:
            _cross_pair(genes, dc, constants, i, j, rand.integers(state, 1, total), total)
        else:
            lo = rand.integers(state, 1, total - 1)
            hi = rand.integers(state, lo + 1, total)
            _cross_pair(genes, dc, constants, i, j, lo, hi)


@numba.njit(cache=True)
def recombine_genes_kernel(state, genes, dc, constants, rate):
    n_genes = genes.shape[1]
    pairs = _pairs(state, genes.shape[0], rate)
    for p in range(pairs.shape[0]):
        i, j = pairs[p, 0], pairs[p, 1]
        g = rand.integers(state, 0, n_genes)
        _swap_range(genes[i, g], genes[j, g], 0, genes.shape[2])
        _swap_range(dc[i, g], dc[j, g], 0, dc.shape[2])
        _swap_range(constants[i, g], constants[j, g], 0, constants.shape[2])


def cross_flat(a: np.ndarray, b: np.ndarray, cuts: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Two flat chromosomes with the material between alternate cuts exchanged (bond k =
    before position k): one cut swaps the rest, two cuts swap the middle."""
    a2, b2 = a.copy(), b.copy()
    bounds = [*cuts, a.size]
    for lo, hi in zip(bounds[0::2], bounds[1::2], strict=False):
        a2[lo:hi], b2[lo:hi] = b[lo:hi], a[lo:hi]
    return a2, b2


def recombine_one_point(rng: np.random.Generator, spec: GenomeSpec, pop: Population,
                        rate: float) -> Population:
    """One-point recombination of the chosen pairs."""
    out = pop.copy()
    recombine_kernel(rand.seed_from(rng), out.genes, out.dc, out.constants, rate, 1)
    return out


def recombine_two_point(rng: np.random.Generator, spec: GenomeSpec, pop: Population,
                        rate: float) -> Population:
    """Two-point recombination of the chosen pairs (two distinct bonds)."""
    out = pop.copy()
    recombine_kernel(rand.seed_from(rng), out.genes, out.dc, out.constants, rate, 2)
    return out


def recombine_genes(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
                    ) -> Population:
    """Gene recombination: the chosen pairs exchange one whole gene at the same position."""
    out = pop.copy()
    recombine_genes_kernel(rand.seed_from(rng), out.genes, out.dc, out.constants, rate)
    return out


def recombine_at(pop: Population, i: int, j: int, cuts: list[int]) -> Population:
    """Recombine chromosomes i and j at the stated bonds (one or two cuts) with the kernel."""
    out = pop.copy()
    total = pop.genes.shape[1] * (pop.genes.shape[2] + pop.dc.shape[2])
    lo, hi = (cuts[0], total) if len(cuts) == 1 else (cuts[0], cuts[1])
    _cross_pair(out.genes, out.dc, out.constants, i, j, lo, hi)
    return out


def exchange_gene(pop: Population, i: int, j: int, gene: int) -> Population:
    """Chromosomes i and j exchange gene `gene` (with Dc and constants)."""
    out = pop.copy()
    for name in ("genes", "dc", "constants"):
        a = getattr(out, name)
        a[i, gene], a[j, gene] = a[j, gene].copy(), a[i, gene].copy()
    return out
