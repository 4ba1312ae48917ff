"""One-point, two-point and gene recombination (Ferreira 2001, §3.3.3).

Chromosomes are chosen with the operator's rate (a probability per chromosome), shuffled and
paired; an odd one out is left unchanged. Both parents are cut at the same bonds of the
chromosome read gene by gene, each gene as head, tail, then Dc, and the two offspring replace
the parents. A gene's constant array travels with the first position of its Dc domain, the
part that indexes it. Gene recombination exchanges whole genes (with Dc and constants).
"""

from __future__ import annotations

import numpy as np

from emot.gep.genome import GenomeSpec, Population


def _pairs(rng: np.random.Generator, n: int, rate: float) -> np.ndarray:
    chosen = rng.permutation(np.flatnonzero(rng.random(n) < rate))
    return chosen[: chosen.size // 2 * 2].reshape(-1, 2)


def _flat(pop: Population, i: int) -> np.ndarray:
    return np.concatenate([pop.genes[i], pop.dc[i]], axis=1).reshape(-1)


def cross_flat(a: np.ndarray, b: np.ndarray, cuts: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Exchange the material between alternate cuts (bond k = before position k)."""
    a2, b2 = a.copy(), b.copy()
    bounds = [*cuts, a.size]
    for lo, hi in zip(bounds[0::2], bounds[1::2], strict=False):
        a2[lo:hi], b2[lo:hi] = b[lo:hi], a[lo:hi]
    return a2, b2


def _cross(spec: GenomeSpec, pop: Population, out: Population, i: int, j: int,
           cuts: list[int]) -> None:
    a, b = cross_flat(_flat(pop, i), _flat(pop, j), cuts)
    row = spec.gene_length + spec.dc_length
    for dst, flat in ((i, a), (j, b)):
        genes_dc = flat.reshape(spec.n_genes, row)
        out.genes[dst] = genes_dc[:, : spec.gene_length]
        out.dc[dst] = genes_dc[:, spec.gene_length :]
    if spec.has_constants:
        # Position of each gene's first Dc symbol; swapped there means its constants swap.
        first_dc = np.arange(spec.n_genes) * row + spec.gene_length
        swapped = np.searchsorted(np.array(cuts), first_dc, side="right") % 2 == 1
        out.constants[i, swapped] = pop.constants[j, swapped]
        out.constants[j, swapped] = pop.constants[i, swapped]


def recombine_one_point(rng: np.random.Generator, spec: GenomeSpec, pop: Population,
                        rate: float) -> Population:
    """One-point recombination of the chosen pairs."""
    out = pop.copy()
    length = spec.n_genes * (spec.gene_length + spec.dc_length)
    for i, j in _pairs(rng, pop.size, rate):
        _cross(spec, pop, out, i, j, [int(rng.integers(1, length))])
    return out


def recombine_two_point(rng: np.random.Generator, spec: GenomeSpec, pop: Population,
                        rate: float) -> Population:
    """Two-point recombination of the chosen pairs (two distinct bonds)."""
    out = pop.copy()
    length = spec.n_genes * (spec.gene_length + spec.dc_length)
    if length < 3:
        return recombine_one_point(rng, spec, pop, rate)
    for i, j in _pairs(rng, pop.size, rate):
        cuts = np.sort(rng.choice(np.arange(1, length), 2, replace=False))
        _cross(spec, pop, out, i, j, [int(cuts[0]), int(cuts[1])])
    return out


def recombine_genes(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
                    ) -> Population:
    """Gene recombination: the chosen pairs exchange one whole gene at the same position."""
    out = pop.copy()
    for i, j in _pairs(rng, pop.size, rate):
        g = int(rng.integers(0, spec.n_genes))
        for name in ("genes", "dc", "constants"):
            src = getattr(pop, name)
            dst = getattr(out, name)
            dst[i, g], dst[j, g] = src[j, g], src[i, g]
    return out
