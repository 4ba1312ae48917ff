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


def _flat(spec: GenomeSpec, pop: Population) -> np.ndarray:
    """Chromosomes as rows `[P, G * (L + D)]`, each gene as head, tail, then Dc."""
    return np.concatenate([pop.genes, pop.dc], axis=2).reshape(pop.size, -1)


def _unflat(spec: GenomeSpec, flat: np.ndarray, constants: np.ndarray) -> Population:
    rows = flat.reshape(flat.shape[0], spec.n_genes, -1)
    return Population(rows[:, :, : spec.gene_length].copy(),
                      rows[:, :, spec.gene_length :].copy(), constants)


def cross_flat(a: np.ndarray, b: np.ndarray, cuts: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Exchange the material between alternate cuts (bond k = before position k)."""
    a2, b2 = a.copy(), b.copy()
    _swap(a2, b2, cuts)
    return a2, b2


def _swap(a: np.ndarray, b: np.ndarray, cuts: list[int]) -> None:
    """In place: exchange the material between alternate cuts."""
    bounds = [*cuts, a.size]
    for lo, hi in zip(bounds[0::2], bounds[1::2], strict=False):
        keep = a[lo:hi].copy()
        a[lo:hi] = b[lo:hi]
        b[lo:hi] = keep


def _recombine(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float,
               n_cuts: int) -> Population:
    pairs = _pairs(rng, pop.size, rate)
    if pairs.size == 0:
        return pop
    flat = _flat(spec, pop)
    constants = pop.constants.copy()
    row = spec.gene_length + spec.dc_length
    first_dc = np.arange(spec.n_genes) * row + spec.gene_length
    length = flat.shape[1]
    for i, j in pairs:
        if n_cuts == 1 or length < 3:
            cuts = [int(rng.integers(1, length))]
        else:
            lo = int(rng.integers(1, length - 1))
            cuts = [lo, int(rng.integers(lo + 1, length))]
        _swap(flat[i], flat[j], cuts)
        if spec.has_constants:
            # A gene's constants swap when the first symbol of its Dc does.
            swapped = np.searchsorted(np.array(cuts), first_dc, side="right") % 2 == 1
            keep = constants[i, swapped].copy()
            constants[i, swapped] = constants[j, swapped]
            constants[j, swapped] = keep
    return _unflat(spec, flat, constants)


def recombine_one_point(rng: np.random.Generator, spec: GenomeSpec, pop: Population,
                        rate: float) -> Population:
    """One-point recombination of the chosen pairs."""
    return _recombine(rng, spec, pop, rate, 1)


def recombine_two_point(rng: np.random.Generator, spec: GenomeSpec, pop: Population,
                        rate: float) -> Population:
    """Two-point recombination of the chosen pairs (two distinct bonds)."""
    return _recombine(rng, spec, pop, rate, 2)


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
