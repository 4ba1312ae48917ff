"""IS, RIS, gene and Dc-specific IS transposition (Ferreira 2001, §3.3.2).

Each operator has a deterministic core that applies one stated choice to one chromosome (the
published examples are tests of these) and a random wrapper that picks chromosomes with the
operator's rate (a probability per chromosome) and draws the choices. Transposed segments are
copies; heads keep their length (what is pushed past the end is dropped); tails never change.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from emot.gep.genome import GenomeSpec, Population


def insert_is(genes: np.ndarray, head: int, start: int, length: int, dst_gene: int, bond: int
              ) -> np.ndarray:
    """IS on one chromosome `[G, L]`: copy `length` symbols from flat position `start` of the
    chromosome into gene `dst_gene`'s head before position `bond` (1 <= bond < head)."""
    if not 1 <= bond < head:
        raise ValueError(f"IS bond {bond} must lie in 1..{head - 1} (never the root)")
    flat = genes.reshape(-1)
    segment = flat[start : start + length].copy()
    out = genes.copy()
    old = genes[dst_gene, :head]
    out[dst_gene, :head] = np.concatenate([old[:bond], segment, old[bond:]])[:head]
    return out


def insert_ris(genes: np.ndarray, head: int, n_functions: int, gene: int, position: int,
               length: int) -> np.ndarray:
    """RIS on one chromosome: from head `position` of `gene` scan forward to the first function;
    the `length` symbols starting there become the root of that gene. No function: unchanged."""
    row = genes[gene]
    functions = np.flatnonzero(row[position:head] < n_functions)
    if functions.size == 0:
        return genes.copy()
    first = position + int(functions[0])
    segment = row[first : first + length].copy()
    out = genes.copy()
    out[gene, :head] = np.concatenate([segment, row[:head]])[:head]
    return out


def move_gene_first(arrays: Sequence[np.ndarray], gene: int) -> list[np.ndarray]:
    """Gene transposition on one individual's per-gene arrays: `gene` moves to the front."""
    order = [gene] + [g for g in range(arrays[0].shape[0]) if g != gene]
    return [a[order] for a in arrays]


def insert_dc_is(dc: np.ndarray, gene: int, start: int, length: int, bond: int) -> np.ndarray:
    """Dc-specific IS: copy `length` Dc symbols from `start` of gene's Dc to before `bond`;
    the Dc keeps its length."""
    out = dc.copy()
    row = dc[gene]
    segment = row[start : start + length].copy()
    out[gene] = np.concatenate([row[:bond], segment, row[bond:]])[: row.shape[0]]
    return out


def _chosen(rng: np.random.Generator, n: int, rate: float) -> np.ndarray:
    return np.flatnonzero(rng.random(n) < rate)


def transpose_is(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float,
                 lengths: Sequence[int]) -> Population:
    """IS transposition of the chosen chromosomes."""
    if spec.head < 2:
        return pop  # no head position other than the root
    genes = pop.genes.copy()
    total = spec.n_genes * spec.gene_length
    for i in _chosen(rng, pop.size, rate):
        length = int(rng.choice(lengths))
        start = int(rng.integers(0, max(total - length, 0) + 1))
        dst = int(rng.integers(0, spec.n_genes))
        bond = int(rng.integers(1, spec.head))
        genes[i] = insert_is(genes[i], spec.head, start, length, dst, bond)
    return Population(genes, pop.dc, pop.constants)


def transpose_ris(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float,
                  lengths: Sequence[int]) -> Population:
    """RIS transposition of the chosen chromosomes."""
    genes = pop.genes.copy()
    for i in _chosen(rng, pop.size, rate):
        length = int(rng.choice(lengths))
        gene = int(rng.integers(0, spec.n_genes))
        position = int(rng.integers(0, spec.head))
        genes[i] = insert_ris(genes[i], spec.head, spec.n_functions, gene, position, length)
    return Population(genes, pop.dc, pop.constants)


def transpose_gene(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float
                   ) -> Population:
    """Gene transposition: in each chosen chromosome a gene other than the first moves to the
    front, with its Dc and constants."""
    if spec.n_genes < 2:
        return pop
    out = pop.copy()
    for i in _chosen(rng, pop.size, rate):
        gene = int(rng.integers(1, spec.n_genes))
        out.genes[i], out.dc[i], out.constants[i] = move_gene_first(
            (pop.genes[i], pop.dc[i], pop.constants[i]), gene)
    return out


def transpose_dc_is(rng: np.random.Generator, spec: GenomeSpec, pop: Population, rate: float,
                    lengths: Sequence[int]) -> Population:
    """Dc-specific IS transposition of the chosen chromosomes."""
    if not spec.has_constants:
        return pop
    dc = pop.dc.copy()
    d = spec.dc_length
    for i in _chosen(rng, pop.size, rate):
        length = min(int(rng.choice(lengths)), d)
        gene = int(rng.integers(0, spec.n_genes))
        start = int(rng.integers(0, d - length + 1))
        bond = int(rng.integers(0, d))
        dc[i] = insert_dc_is(dc[i], gene, start, length, bond)
    return Population(pop.genes, dc, pop.constants)
