"""A gene as text: Python-syntax expression (exact), sympy expression, simplified, LaTeX.

The Python-syntax form uses each primitive's text template (`div(x, y)`, `ifneg(x, y, z)`,
...) and the terminals' names, with constants written as exact float literals; it is what
the portable controller file stores. sympy is imported only here, inside the functions.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from emot.gep.genome import GenomeSpec
from emot.gep.primitives import Primitive
from emot.gep.reference import Node, build_tree, constants_in_order


def _constant_values(spec: GenomeSpec, root: Node, dc, constants) -> dict[int, float]:
    if not spec.has_constants:
        return {}
    nodes = constants_in_order(root, spec.constant_symbol)
    return {node.position: float(constants[dc[n]]) for n, node in enumerate(nodes)}


def orf_symbols(spec: GenomeSpec, gene: np.ndarray) -> list[int]:
    """The symbols of the gene's ORF."""
    def count(node: Node) -> int:
        return 1 + sum(count(c) for c in node.children)
    return [int(s) for s in gene[: count(build_tree(spec, gene))]]


_PRECEDENCE = {"+": 1, "-": 1, "*": 2}
_ATOM = 9
Text = tuple[str, int]  # an expression and the precedence of its outermost operator


def apply_text(prim: Primitive, args: list[Text]) -> Text:
    """Python-syntax text of `prim` on argument texts, with only the parentheses needed.

    Evaluation order is kept exactly: a right operand of equal precedence is parenthesized,
    so `a + (b + c)` stays as written (floating-point addition is not associative).
    """
    if prim.infix is None:
        return f"{prim.name}({', '.join(a for a, _ in args)})", _ATOM
    if prim.arity == 1:
        inner, p = args[0]
        return "-" + (inner if p >= _ATOM else f"({inner})"), 3
    prec = _PRECEDENCE[prim.infix]
    (left, lp), (right, rp) = args
    left = left if lp >= prec else f"({left})"
    right = right if rp > prec else f"({right})"
    return f"{left} {prim.infix} {right}", prec


def terminal_text(value: float | str) -> Text:
    if isinstance(value, str):
        return value, _ATOM
    return repr(float(value)), (_ATOM if value >= 0 else 3)


def gene_text(spec: GenomeSpec, gene: np.ndarray, dc=None, constants=None) -> str:
    """Exact Python-syntax expression of one gene over the terminals' names."""
    return gene_text_precedence(spec, gene, dc, constants)[0]


def gene_text_precedence(spec: GenomeSpec, gene: np.ndarray, dc=None, constants=None) -> Text:
    """`gene_text` and the precedence of its outermost operator (for linking)."""
    root = build_tree(spec, gene)
    values = _constant_values(spec, root, dc, constants)

    def text(node: Node) -> Text:
        if node.symbol < spec.n_functions:
            return apply_text(spec.primitives[node.symbol], [text(c) for c in node.children])
        if node.symbol == spec.constant_symbol:
            return terminal_text(values[node.position])
        return terminal_text(spec.terminals[node.symbol - spec.n_functions])

    return text(root)


def link_text(texts: list[Text], link: str) -> str:
    """Gene expressions (from `gene_text_precedence`) joined left to right by `link`."""
    from emot.gep.primitives import lookup

    prim = lookup(link)
    acc = texts[0]
    for t in texts[1:]:
        acc = apply_text(prim, [acc, t])
    return acc[0]


def gene_sympy(spec: GenomeSpec, gene: np.ndarray, dc=None, constants=None,
               exact: bool = False) -> Any:
    """The gene as a sympy expression: protected functions in their plain forms, or with
    `exact` as the functions the kernels compute (e.g. div's guard as a Piecewise)."""
    import sympy as sp

    root = build_tree(spec, gene)
    values = _constant_values(spec, root, dc, constants)
    symbols = {name: sp.Symbol(name, real=True) for name in spec.terminals}

    def expr(node: Node) -> Any:
        if node.symbol < spec.n_functions:
            args = [expr(c) for c in node.children]
            prim = spec.primitives[node.symbol]
            return prim.sympy_exact(sp, *args) if exact else prim.sympy(sp, *args)
        if node.symbol == spec.constant_symbol:
            v = values[node.position]
            return sp.Integer(int(v)) if spec.integer_constants else sp.Float(v)
        return symbols[spec.terminals[node.symbol - spec.n_functions]]

    return expr(root)


def simplify(expression: Any) -> Any:
    import sympy as sp

    return sp.simplify(expression)


def to_latex(expression: Any) -> str:
    import sympy as sp

    return sp.latex(expression)


def link_sympy(expressions: list[Any], link: str, exact: bool = False) -> Any:
    """Genes joined left to right by the linking function's sympy form."""
    import sympy as sp

    from emot.gep.primitives import lookup

    prim = lookup(link)
    acc = expressions[0]
    for e in expressions[1:]:
        acc = prim.sympy_exact(sp, acc, e) if exact else prim.sympy(sp, acc, e)
    return acc
