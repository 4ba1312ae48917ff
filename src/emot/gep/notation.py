"""Chromosomes written as text, one character per symbol (Ferreira's notation).

Functions are written with their one-character symbols (`+ - * / Q I ...`, see the primitive
table), terminals as single lowercase letters. The tail length follows from the largest
arity among the functions written.
"""

from __future__ import annotations

import numpy as np

from emot.errors import EmotError
from emot.gep.genome import SYMBOL_DTYPE, GenomeSpec
from emot.gep.primitives import BY_CHAR, PRIMITIVES


def _function_chars() -> str:
    return " ".join(p.char for p in PRIMITIVES if p.char)


def _check_chars(text: str) -> None:
    if not text:
        raise EmotError("the chromosome is empty")
    for k, ch in enumerate(text):
        if ch not in BY_CHAR and not ("a" <= ch <= "z"):
            raise EmotError(f"unknown symbol {ch!r} at position {k}; functions are "
                             f"{_function_chars()}, terminals are lowercase letters")


def spec_for_written(texts: list[str], head: int | None, genes: int = 1,
                     n_constants: int = 0) -> GenomeSpec:
    """The spec of written chromosomes: the functions and terminals they use."""
    joined = "".join(texts)
    _check_chars(joined)
    chars = sorted({c for c in joined if c in BY_CHAR}, key=lambda c: BY_CHAR[c].opcode)
    functions = tuple(BY_CHAR[c].name for c in chars) or ("add",)
    terminals = tuple(sorted({c for c in joined if "a" <= c <= "z"}))
    return GenomeSpec(functions, terminals, head=head or max(len(t) for t in texts),
                      n_genes=genes, n_constants=n_constants)


def parse_written(text: str, spec: GenomeSpec, bare: bool = False) -> np.ndarray:
    """Symbols `[G, L]` of a written chromosome; one-line ValueError when it does not fit."""
    _check_chars(text)
    names = spec.symbol_names
    index = {}
    for i, p in enumerate(spec.primitives):
        index[p.char] = i
    for i, t in enumerate(spec.terminals):
        index[t] = spec.n_functions + i
    missing = sorted({c for c in text if c not in index})
    if missing:
        raise EmotError(f"symbols {''.join(missing)} are not in the alphabet {names}")
    symbols = np.array([index[c] for c in text], dtype=SYMBOL_DTYPE)
    if bare:
        _check_complete(spec, symbols, text)
        return symbols.reshape(1, -1)
    expected = spec.n_genes * spec.gene_length
    if symbols.size != expected:
        raise EmotError(
            f"the chromosome has {symbols.size} symbols; with head {spec.head} "
            f"(tail {spec.tail}) and {spec.n_genes} gene(s) it must have {expected}")
    genes = symbols.reshape(spec.n_genes, spec.gene_length)
    tails = genes[:, spec.head:]
    bad = np.argwhere(tails < spec.n_functions)
    if bad.size:
        g, k = (int(v) for v in bad[0])
        ch = text[g * spec.gene_length + spec.head + k]
        raise EmotError(f"function {ch!r} stands in the tail of gene {g} (position "
                         f"{spec.head + k}); tails hold terminals only")
    return genes


def _check_complete(spec: GenomeSpec, symbols: np.ndarray, text: str) -> None:
    arities = spec.arities
    needed, i = 1, 0
    while i < needed:
        if i >= symbols.size:
            raise EmotError(f"the K-expression {text!r} is incomplete: its tree needs "
                             f"{needed} symbols but it has {symbols.size}")
        needed += int(arities[symbols[i]])
        i += 1


def to_written(spec: GenomeSpec, genes: np.ndarray) -> str:
    """The written form of symbols `[G, L]` (functions need a character, terminals one letter)."""
    chars = [p.char for p in spec.primitives] + list(spec.terminals)
    if any(c is None or len(c) != 1 for c in chars):
        raise EmotError("this alphabet has symbols without a one-character form")
    return "".join(chars[int(s)] for s in np.asarray(genes).reshape(-1))


def infer_genes(text: str, spec_head: int, max_arity: int) -> int:
    """The number of genes a written chromosome of this head length holds."""
    gene_length = spec_head + spec_head * (max_arity - 1) + 1
    if len(text) % gene_length:
        raise EmotError(f"the chromosome has {len(text)} symbols, not a multiple of the gene "
                         f"length {gene_length} (head {spec_head}, tail "
                         f"{gene_length - spec_head}); check --head")
    return len(text) // gene_length
