"""A formula as a gene: the inverse of `formula.gene_text`.

A formula in the controller grammar (`emot.gep.grammar`: `+ - *`, unary `-`, numbers,
terminal names, calls such as `ifneg(x, y, z)`) becomes one gene of a `GenomeSpec`: its
expression tree written in level order (Karva), every function within the head, every
number a `?` whose Dc entry points at the slot of the gene's constant array that holds its
value (equal numbers share one; the n-th `?` in level order reads Dc[n], as the decoder
does). The rest of the gene, which the decoder never reads, is filled with the first
terminal (Dc and constants with 0, or the range's nearest value). Decoding the result gives
back the formula: `gene_text` writes it again (up to the spacing and parentheses it
chooses), and it computes the same values.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from emot.errors import EmotError
from emot.gep import grammar
from emot.gep.genome import CONSTANT_MARKER, GenomeSpec

_BINARY = {"+": "add", "-": "sub", "*": "mul"}


@dataclass(frozen=True)
class _Node:
    symbol: str  # a function's name, a terminal's name or CONSTANT_MARKER
    children: tuple[_Node, ...] = ()
    value: float = 0.0  # a constant's


def _tree(spec: GenomeSpec, text: str) -> _Node:
    """The formula's tree over `spec`'s functions and terminals; EmotError if it uses others."""
    def call(name: str, args: list[_Node]) -> _Node:
        if name not in spec.functions:
            raise EmotError(f"formula {shown!r} uses {name}, which is not in the function "
                            f"set ({', '.join(spec.functions)})")
        return _Node(name, tuple(args))

    def negate(node: _Node) -> _Node:
        if node.symbol == CONSTANT_MARKER:
            return _Node(CONSTANT_MARKER, value=-node.value)
        if "neg" in spec.functions:
            return _Node("neg", (node,))
        raise EmotError(f"formula {shown!r} negates an expression, and 'neg' is not in the "
                        "function set: write it as a subtraction or a product")

    shown = text if len(text) <= 80 else text[:77] + "..."
    arities = {p.name: p.arity for p in spec.primitives}
    program = grammar.program(text, set(spec.functions), set(spec.terminals))
    for ins in program:  # grammar.check has let the binary operators through as such
        if ins[0] == "binary" and _BINARY[ins[1]] not in arities:
            raise EmotError(f"formula {shown!r} uses {ins[1]!r}, and "
                            f"{_BINARY[ins[1]]!r} is not in the function set")
    algebra = grammar.Algebra(
        constant=lambda v: _Node(CONSTANT_MARKER, value=v), terminal=_Node,
        negate=negate, binary=lambda op, a, b: call(_BINARY[op], [a, b]), call=call)
    return grammar.fold(program, algebra)


def _level_order(root: _Node) -> list[_Node]:
    out, queue = [], deque([root])
    while queue:
        node = queue.popleft()
        out.append(node)
        queue.extend(node.children)
    return out


def encode(spec: GenomeSpec, text: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One gene of `spec` that expresses `text`: (symbols `[gene_length]`, Dc
    `[dc_length]`, constants `[n_constants]`), the arrays a Population holds per gene.
    EmotError, in one line, when the formula does not fit: a function or terminal `spec`
    lacks, a function past the head, more different numbers than constant slots, a number outside
    the constant range (or not whole, for integer constants)."""
    shown = text if len(text) <= 80 else text[:77] + "..."
    nodes = _level_order(_tree(spec, text))
    late = [k for k, n in enumerate(nodes) if n.children]
    if late and late[-1] >= spec.head:
        raise EmotError(f"formula {shown!r} does not fit a head of {spec.head}: written in "
                        f"level order its functions reach position {late[-1] + 1} (a head "
                        f"of {late[-1] + 1} holds it)")
    numbers = [n.value for n in nodes if n.symbol == CONSTANT_MARKER]
    _check_numbers(spec, numbers, shown)
    index = {name: i for i, name in enumerate(spec.symbol_names)}
    pad = index[spec.terminals[0]] if spec.terminals else spec.constant_symbol
    symbols = np.full(spec.gene_length, pad, np.int16)
    symbols[:len(nodes)] = [index[n.symbol] for n in nodes]
    lo, hi = spec.constant_range
    distinct = list(dict.fromkeys(numbers))  # equal numbers share a slot, as Dc allows
    dc = np.zeros(spec.dc_length, np.int16)
    dc[:len(numbers)] = [distinct.index(v) for v in numbers]
    constants = np.full(spec.n_constants, min(max(0.0, lo), hi), np.float64)
    constants[:len(distinct)] = distinct
    return symbols, dc, constants


def _check_numbers(spec: GenomeSpec, numbers: list[float], shown: str) -> None:
    if numbers and not spec.has_constants:
        raise EmotError(f"formula {shown!r} has numbers, and the genome has no constants "
                        "(give it some: n_constants > 0)")
    if len(set(numbers)) > spec.n_constants:  # (a tail always has room for every `?`)
        raise EmotError(f"formula {shown!r} has {len(set(numbers))} different numbers; a "
                        f"gene holds at most {spec.n_constants}")
    lo, hi = spec.constant_range
    for v in numbers:
        if not lo <= v <= hi:
            raise EmotError(f"formula {shown!r}: {v:g} lies outside the constant range "
                            f"{lo:g}..{hi:g} (write it as a product, e.g. 5 * 2, or widen "
                            "the range: constant_range)")
        if spec.integer_constants and v != round(v):
            raise EmotError(f"formula {shown!r}: {v:g} is not whole, and the constants are "
                            "integers")
