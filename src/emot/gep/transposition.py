"""IS, RIS, gene and Dc-specific IS transposition (Ferreira 2001, §3.3.2).

Each operator has a deterministic core that applies one stated choice to one chromosome in
place (the published examples are tests of these) and a kernel that picks chromosomes with
the operator's rate (a probability per chromosome) and draws the choices from the
`np.random.Generator` passed in. Transposed segments are copies; heads keep their length
(what is pushed past the end is dropped); tails never change.
"""

from __future__ import annotations

from collections.abc import Sequence

import numba
import numpy as np

from emot.gep import rand
from emot.gep.genome import GenomeSpec, Population


@numba.njit(cache=True)
def _insert(row, end, segment, bond):
    """In place: `segment` inserted into row[:end] before `bond`; row[:end] keeps its length."""
    old = row[bond:end].copy()
    k = bond
    for s in segment:
        if k >= end:
            return
        row[k] = s
        k += 1
    for s in old:
        if k >= end:
            return
        row[k] = s
        k += 1


@numba.njit(cache=True)
def is_inplace(genes, head, start, length, dst_gene, bond):
    """IS on one chromosome `[G, L]`: copy `length` symbols from flat position `start` into
    gene `dst_gene`'s head before position `bond` (1 <= bond < head)."""
    flat = genes.reshape(-1)
    segment = flat[start : start + length].copy()
    _insert(genes[dst_gene], head, segment, bond)


@numba.njit(cache=True)
def ris_inplace(genes, head, n_functions, gene, position, length):
    """RIS on one chromosome: from head `position` of `gene` scan forward to the first
    function; the `length` symbols starting there become the gene's root. No function: no-op."""
    row = genes[gene]
    for first in range(position, head):
        if row[first] < n_functions:
            segment = row[first : first + length].copy()
            _insert(row, head, segment, 0)
            return


@numba.njit(cache=True)
def gene_first_inplace(arrays_genes, arrays_dc, arrays_constants, gene):
    """Gene transposition on one individual: `gene` moves to the front (Dc and constants too)."""
    for a in (arrays_genes, arrays_dc):
        moved = a[gene].copy()
        for g in range(gene, 0, -1):
            a[g] = a[g - 1]
        a[0] = moved
    moved_c = arrays_constants[gene].copy()
    for g in range(gene, 0, -1):
        arrays_constants[g] = arrays_constants[g - 1]
    arrays_constants[0] = moved_c


@numba.njit(cache=True)
def dc_is_inplace(dc, gene, start, length, bond):
    """Dc-specific IS: copy `length` Dc symbols from `start` of the gene's Dc to before
    `bond`; the Dc keeps its length."""
    row = dc[gene]
    segment = row[start : start + length].copy()
    _insert(row, row.shape[0], segment, bond)


@numba.njit(cache=True)
def transpose_is_kernel(state, genes, head, rate, lengths):
    n_pop, n_genes, length = genes.shape
    total = n_genes * length
    if head < 2:
        return  # no head position other than the root
    for i in range(n_pop):
        if rand.random(state) >= rate:
            continue
        n = lengths[rand.integers(state, 0, lengths.shape[0])]
        start = rand.integers(state, 0, max(total - n, 0) + 1)
        dst = rand.integers(state, 0, n_genes)
        bond = rand.integers(state, 1, head)
        is_inplace(genes[i], head, start, n, dst, bond)


@numba.njit(cache=True)
def transpose_ris_kernel(state, genes, head, n_functions, rate, lengths):
    n_pop, n_genes, _ = genes.shape
    for i in range(n_pop):
        if rand.random(state) >= rate:
            continue
        n = lengths[rand.integers(state, 0, lengths.shape[0])]
        gene = rand.integers(state, 0, n_genes)
        position = rand.integers(state, 0, head)
        ris_inplace(genes[i], head, n_functions, gene, position, n)


@numba.njit(cache=True)
def transpose_gene_kernel(state, genes, dc, constants, rate):
    n_pop, n_genes, _ = genes.shape
    if n_genes < 2:
        return
    for i in range(n_pop):
        if rand.random(state) < rate:
            gene_first_inplace(genes[i], dc[i], constants[i], rand.integers(state, 1, n_genes))


@numba.njit(cache=True)
def transpose_dc_is_kernel(state, dc, rate, lengths):
    n_pop, n_genes, d = dc.shape
    if d == 0:
        return
    for i in range(n_pop):
        if rand.random(state) >= rate:
            continue
        n = min(lengths[rand.integers(state, 0, lengths.shape[0])], d)
        gene = rand.integers(state, 0, n_genes)
        start = rand.integers(state, 0, d - n + 1)
        bond = rand.integers(state, 0, d)
        dc_is_inplace(dc[i], gene, start, n, bond)


def _lengths(lengths: Sequence[int]) -> np.ndarray:
    return np.asarray(lengths, dtype=np.int64)


def insert_is(genes: np.ndarray, head: int, start: int, length: int, dst_gene: int, bond: int
              ) -> np.ndarray:
    """IS on a copy of one chromosome `[G, L]` (see `is_inplace`)."""
    if not 1 <= bond < head:
        raise ValueError(f"IS bond {bond} must lie in 1..{head - 1} (never the root)")
    out = np.ascontiguousarray(genes).copy()
    is_inplace(out, head, start, length, dst_gene, bond)
    return out


def insert_ris(genes: np.ndarray, head: int, n_functions: int, gene: int, position: int,
               length: int) -> np.ndarray:
    """RIS on a copy of one chromosome (see `ris_inplace`)."""
    out = np.ascontiguousarray(genes).copy()
    ris_inplace(out, head, n_functions, gene, position, length)
    return out


def move_gene_first(arrays: Sequence[np.ndarray], gene: int) -> list[np.ndarray]:
    """Gene transposition on copies of one individual's per-gene arrays."""
    order = [gene] + [g for g in range(arrays[0].shape[0]) if g != gene]
    return [a[order] for a in arrays]


def transpose_is(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float,
                 lengths: Sequence[int]) -> Population:
    """IS transposition of the chosen chromosomes."""
    genes = pop.genes.copy()
    transpose_is_kernel(rand.seed_from(rng), genes, spec.head, rate, _lengths(lengths))
    return Population(genes, pop.dc, pop.constants)


def transpose_ris(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float,
                  lengths: Sequence[int]) -> Population:
    """RIS transposition of the chosen chromosomes."""
    genes = pop.genes.copy()
    transpose_ris_kernel(rand.seed_from(rng), genes, spec.head, spec.n_functions, rate,
                         _lengths(lengths))
    return Population(genes, pop.dc, pop.constants)


def transpose_gene(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
                   ) -> Population:
    """Gene transposition: in each chosen chromosome a gene other than the first moves to the
    front, with its Dc and constants."""
    out = pop.copy()
    transpose_gene_kernel(rand.seed_from(rng), out.genes, out.dc, out.constants, rate)
    return out


def transpose_dc_is(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float,
                    lengths: Sequence[int]) -> Population:
    """Dc-specific IS transposition of the chosen chromosomes."""
    if not spec.has_constants:
        return pop
    dc = pop.dc.copy()
    transpose_dc_is_kernel(rand.seed_from(rng), dc, rate, _lengths(lengths))
    return Population(pop.genes, dc, pop.constants)
