"""The controller expression grammar, read without recursion.

    expression := term (("+" | "-") term)*        term := factor ("*" factor)*
    factor := "-" factor | number | name | name "[" digits "]" | name "(" args ")"
              | "(" expression ")"

the subset of Python's syntax `best.json` writes (`gene_text`). A shunting-yard pass turns
the text into postfix instructions, and `fold` computes them with an explicit stack, so an
expression nests as deep as a gene's head allows (Python's own parser stops at 200
parentheses, its recursion at about 1000 levels).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Generic, TypeVar

from emot.errors import EmotError
from emot.gep.primitives import BY_NAME

T = TypeVar("T")
_TOKEN = re.compile(r"\s*(?:(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)"
                    r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*(?:\[\s*\d+\s*\])?)"
                    r"|(?P<symbol>[-+*(),]))")
_PRECEDENCE = {"+": 1, "-": 1, "*": 2, "neg": 3}
Instruction = tuple  # ("number", v) | ("name", s) | ("neg",) | ("binary", op) | ("call", f, n)


@dataclass(frozen=True)
class Algebra(Generic[T]):
    """What an expression means: one value per kind of node (floats for the replay, sympy
    for the report, ...)."""

    constant: Callable[[float], T]
    terminal: Callable[[str], T]
    negate: Callable[[T], T]
    binary: Callable[[str, T, T], T]  # "+", "-" or "*"
    call: Callable[[str, list[T]], T]  # a function on its arguments


def _tokens(text: str) -> list[tuple[str, str]]:
    out, at = [], 0
    while at < len(text):
        match = _TOKEN.match(text, at)
        if match is None or match.end() == at:
            if text[at:].strip() == "":
                break
            if text[at:].lstrip().startswith("/"):
                raise SyntaxError("'/' is not in the grammar: write a division as div(x, y)")
            raise SyntaxError(f"unexpected {text[at:at + 12].strip()!r}")
        kind = match.lastgroup
        value = match.group(kind)
        if kind == "name" and "[" in value:
            base, index = value.split("[")
            value = f"{base}[{int(index.strip(' ]'))}]"
        out.append((kind, value))
        at = match.end()
    return out


def postfix(text: str) -> list[Instruction]:
    """The expression's instructions in postfix order; SyntaxError if it is not one."""
    out: list[Instruction] = []
    ops: list[tuple[str, str]] = []  # ("op", symbol) | ("group", "") | ("call", name)
    args: list[int] = []  # arguments so far of each open call
    tokens = _tokens(text)
    operand = True  # an operand (or a prefix) is expected next
    opened = False  # the last token was a function's name: its "(" is part of the call
    for k, (kind, value) in enumerate(tokens):
        if opened:  # the "(" after a function's name
            opened = False
            continue
        if kind in ("number", "name"):
            if not operand:
                raise SyntaxError(f"{value!r} follows an operand")
            if kind == "name" and k + 1 < len(tokens) and tokens[k + 1] == ("symbol", "("):
                ops.append(("call", value))
                args.append(1)
                opened = True
                continue
            out.append(("number", float(value)) if kind == "number" else ("name", value))
            operand = False
        elif value == "(":
            if not operand:
                raise SyntaxError("'(' follows an operand")
            ops.append(("group", ""))
        elif value == "-" and operand:
            ops.append(("op", "neg"))
        elif value in "+-*":
            if operand:
                raise SyntaxError(f"{value!r} needs an operand before it")
            while ops and ops[-1][0] == "op" and (
                    _PRECEDENCE[ops[-1][1]] >= _PRECEDENCE[value]):
                out.append(_instruction(ops.pop()[1]))
            ops.append(("op", value))
            operand = True
        elif value == ",":
            if operand:
                raise SyntaxError("',' needs an argument before it")
            _unwind(ops, out)
            if not ops or ops[-1][0] != "call":
                raise SyntaxError("',' outside a call")
            args[-1] += 1
            operand = True
        else:  # ")"
            if operand:
                raise SyntaxError("')' needs an operand before it")
            _unwind(ops, out)
            if not ops:
                raise SyntaxError("')' has no '(' to close")
            opener, name = ops.pop()
            if opener == "call":
                out.append(("call", name, args.pop()))
            operand = False
    if operand or opened:
        raise SyntaxError("the expression ends too early")
    _unwind(ops, out)
    if ops:
        raise SyntaxError("a '(' is never closed")
    return out


def _instruction(symbol: str) -> Instruction:
    return ("neg",) if symbol == "neg" else ("binary", symbol)


def _unwind(ops: list[tuple[str, str]], out: list[Instruction]) -> None:
    """Emit the operators down to the innermost open parenthesis."""
    while ops and ops[-1][0] == "op":
        out.append(_instruction(ops.pop()[1]))


def fold(program: list[Instruction], algebra: Algebra[T]) -> T:
    """The value of postfix instructions in `algebra`, with an explicit stack."""
    stack: list[T] = []
    for ins in program:
        kind = ins[0]
        if kind == "number":
            stack.append(algebra.constant(ins[1]))
        elif kind == "name":
            stack.append(algebra.terminal(ins[1]))
        elif kind == "neg":
            stack.append(algebra.negate(stack.pop()))
        elif kind == "binary":
            right = stack.pop()
            stack.append(algebra.binary(ins[1], stack.pop(), right))
        else:
            n = ins[2]
            values = stack[len(stack) - n:]
            del stack[len(stack) - n:]
            stack.append(algebra.call(ins[1], values))
    return stack.pop()


def check(program: list[Instruction], functions: dict[str, int], terminals: set[str],
          shown: str) -> None:
    """Every name a terminal, every call a listed function with its arity."""
    for ins in program:
        if ins[0] == "name" and ins[1] not in terminals:
            known = sorted(terminals)
            listed = ", ".join(known[:12]) + (", ..." if len(known) > 12 else "")
            raise EmotError(f"expression {shown!r} reads {ins[1][:60]!r}, which is not a "
                            f"terminal ({listed})")
        if ins[0] == "call" and ins[1] not in functions:
            raise EmotError(f"expression {shown!r} calls {ins[1][:40]}(), which is not one "
                            f"of the functions ({', '.join(sorted(functions))})")
        if ins[0] == "call" and functions[ins[1]] != ins[2]:
            raise EmotError(f"expression {shown!r}: {ins[1][:40]}() with {ins[2]} "
                            f"arguments is not allowed (it takes {functions[ins[1]]})")


MAX_EXPRESSION = 1_000_000  # characters: a head of 1000 writes under 100 000


def walk(text: str, functions: set[str], terminals: set[str], algebra: Algebra[T]) -> T:
    """An expression of the controller grammar (this module's: + - *, unary -,
    numbers, terminal names `name` or `name[i]`, calls of the listed functions with their
    arity) in `algebra`. Nothing is executed; any depth of nesting is read."""
    return fold(program(text, functions, terminals), algebra)


def program(text: str, functions: set[str], terminals: set[str]) -> list[Instruction]:
    """The expression's checked postfix instructions; EmotError naming what is wrong."""
    shown = text if len(text) <= 80 else text[:77] + "..."
    if len(text) > MAX_EXPRESSION:
        raise EmotError(f"expression {shown!r} has {len(text)} characters; the limit is "
                        f"{MAX_EXPRESSION}")
    try:
        instructions = postfix(text)
    except SyntaxError as exc:
        raise EmotError(f"expression {shown!r} is not valid: {exc.msg}") from None
    unknown = set(functions) - set(BY_NAME)
    arities = {name: BY_NAME[name].arity for name in set(functions) - unknown}
    check(instructions, arities, terminals, shown)
    return instructions
