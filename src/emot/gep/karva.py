"""Karva decoding: a gene becomes a level-order program (no strings, no eval).

Breadth-first: the root is position 0; the children of each node take the next unread
positions, left to right; the ORF ends when a level is all terminals. In level order the
children of a node are consecutive, so a program stores for each node its operation and the
index of its first child. Children always follow their parent, so evaluating the nodes from
the last to the first computes every child before its parent.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from emot.gep.genome import GenomeSpec, Population

VARIABLE = -1  # node reads input channel `arg`
CONSTANT = -2  # node is the constant `value`


@dataclass(frozen=True)
class Programs:
    """Compiled programs of a population: arrays `[P, G, L]` and sizes `[P, G]`."""

    op: np.ndarray  # int32: opcode of a function, VARIABLE or CONSTANT
    arg: np.ndarray  # int32: first child (function) or input channel (variable)
    value: np.ndarray  # float64: the constant of a CONSTANT node
    size: np.ndarray  # int32: ORF length

    @property
    def shape(self) -> tuple[int, int]:
        return self.size.shape


def orf_length(symbols: np.ndarray, arities: np.ndarray) -> int:
    """Length of the expressed prefix of one gene."""
    needed = 1
    i = 0
    while i < needed:
        needed += int(arities[symbols[i]])
        i += 1
    return needed


@numba.njit(cache=True)
def _compile(genes, dc, constants, arities, opcodes, n_functions, constant_symbol,
             op, arg, value, size):
    n_pop, n_genes, _ = genes.shape
    for p in range(n_pop):
        for g in range(n_genes):
            size[p, g] = compile_gene(genes[p, g], dc[p, g], constants[p, g], arities,
                                      opcodes, n_functions, constant_symbol, op[p, g],
                                      arg[p, g], value[p, g])


@numba.njit(cache=True)
def compile_gene(sym, dc, constants, arities, opcodes, n_functions, constant_symbol,
                 op, arg, value):
    """One gene into `op`, `arg`, `value` (level order); returns its ORF length."""
    next_free = 1
    n_const = 0
    i = 0
    while i < next_free:
        s = sym[i]
        if s < n_functions:
            op[i] = opcodes[s]
            arg[i] = next_free
            next_free += arities[s]
        elif s == constant_symbol:
            op[i] = CONSTANT
            arg[i] = 0
            # The n-th '?' of the ORF, in level order, takes the constant at Dc[n].
            value[i] = constants[dc[n_const]]
            n_const += 1
        else:
            op[i] = VARIABLE
            arg[i] = s - n_functions
        i += 1
    return next_free


def compile_population(spec: GenomeSpec, population: Population) -> Programs:
    """Decode every gene of every individual into a level-order program."""
    genes = population.genes
    n_pop, n_genes, length = genes.shape
    op = np.zeros((n_pop, n_genes, length), dtype=np.int32)
    arg = np.zeros((n_pop, n_genes, length), dtype=np.int32)
    value = np.zeros((n_pop, n_genes, length), dtype=np.float64)
    size = np.zeros((n_pop, n_genes), dtype=np.int32)
    dc = population.dc if spec.has_constants else np.zeros((n_pop, n_genes, 1), np.int16)
    constants = (population.constants if spec.has_constants
                 else np.zeros((n_pop, n_genes, 1), np.float64))
    _compile(genes, dc, constants, spec.arities, spec.opcodes, spec.n_functions,
             spec.constant_symbol, op, arg, value, size)
    return Programs(op, arg, value, size)


def expressed_key(programs: Programs, individual: int) -> bytes:
    """Bytes that are equal exactly when two individuals express the same programs."""
    parts = []
    for g in range(programs.size.shape[1]):
        n = int(programs.size[individual, g])
        parts.append(np.int32(n).tobytes())
        parts.append(programs.op[individual, g, :n].tobytes())
        parts.append(programs.arg[individual, g, :n].tobytes())
        parts.append(programs.value[individual, g, :n].tobytes())
    return b"".join(parts)
