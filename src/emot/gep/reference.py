"""A slow, obviously correct interpreter: the oracle for the kernel and the decoder.

It builds an expression tree from a gene with a queue (Ferreira's reading: fill the tree level
by level, left to right) and evaluates it recursively. It shares nothing with `karva.py` or
`evaluate.py` except the primitive table.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from emot.gep.genome import GenomeSpec


@dataclass
class Node:
    symbol: int
    position: int
    children: list[Node] = field(default_factory=list)


def build_tree(spec: GenomeSpec, gene: list[int]) -> Node:
    """The expression tree of one gene (only the ORF is read)."""
    arities = list(spec.arities)
    root = Node(int(gene[0]), 0)
    queue = deque([root])
    position = 1
    while queue:
        node = queue.popleft()
        for _ in range(arities[node.symbol]):
            child = Node(int(gene[position]), position)
            position += 1
            node.children.append(child)
            queue.append(child)
    return root


def constants_in_order(root: Node, constant_symbol: int) -> list[Node]:
    """The `?` nodes in level order (the order in which they read the Dc)."""
    found, queue = [], deque([root])
    while queue:
        node = queue.popleft()
        if node.symbol == constant_symbol:
            found.append(node)
        queue.extend(node.children)
    return found


def evaluate_gene(spec: GenomeSpec, gene: list[int], inputs: list[float],
                  dc: list[int] | None = None, constants: list[float] | None = None) -> float:
    """Value of one gene on one input vector (variables in `spec.terminals` order)."""
    root = build_tree(spec, gene)
    values: dict[int, float] = {}
    if spec.has_constants:
        for n, node in enumerate(constants_in_order(root, spec.constant_symbol)):
            values[node.position] = float(constants[dc[n]])

    def value(node: Node) -> float:
        if node.symbol < spec.n_functions:
            args = [value(c) for c in node.children]
            return spec.primitives[node.symbol].scalar(*args)
        if node.symbol == spec.constant_symbol:
            return values[node.position]
        return float(inputs[node.symbol - spec.n_functions])

    return value(root)


def tree_size(spec: GenomeSpec, gene: list[int]) -> int:
    """Number of nodes of the gene's tree: its ORF length."""
    def count(node: Node) -> int:
        return 1 + sum(count(c) for c in node.children)
    return count(build_tree(spec, gene))
