"""The function table: the single source of truth for every primitive.

Each primitive has a name, an arity, an opcode (its row in the kernel's dispatch), a scalar
definition in plain Python (compiled by numba for the kernel, called directly by the oracle),
a sympy form (for simplification and LaTeX), a Python-syntax text form (for the portable
controller file) and its exact definition in words. Opcodes are fixed: they are the kernel's
switch and appear in checkpoints, so new primitives are appended, never inserted.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from emot.errors import EmotError


def _add(x: float, y: float) -> float:
    return x + y


def _sub(x: float, y: float) -> float:
    return x - y


def _mul(x: float, y: float) -> float:
    return x * y


def _div(x: float, y: float) -> float:
    if abs(y) > 1e-9:
        return x / y
    return 1.0


def _sqrt(x: float) -> float:
    return math.sqrt(abs(x))


def _ifneg(x: float, y: float, z: float) -> float:
    if x < 0.0:
        return y
    return z


def _neg(x: float) -> float:
    return -x


def _abs(x: float) -> float:
    return abs(x)


def _min(x: float, y: float) -> float:
    return x if x < y else y


def _max(x: float, y: float) -> float:
    return x if x > y else y


def _sin(x: float) -> float:
    return math.sin(x) if abs(x) < 1e15 else 0.0


def _cos(x: float) -> float:
    return math.cos(x) if abs(x) < 1e15 else 1.0


def _tanh(x: float) -> float:
    return math.tanh(x)


def _exp(x: float) -> float:
    return math.exp(x if x < 50.0 else 50.0)


def _log(x: float) -> float:
    a = abs(x)
    if a > 1e-9:
        return math.log(a)
    return 0.0


def _sq(x: float) -> float:
    return x * x


def _aq(x: float, y: float) -> float:
    # sqrt(1 + y*y) rather than hypot: every step is correctly rounded (IEEE 754), so the
    # kernel, the oracle and the browser player agree to the bit
    return x / math.sqrt(1.0 + y * y)


@dataclass(frozen=True)
class Primitive:
    """One function of the function set."""

    name: str
    arity: int
    opcode: int
    scalar: Callable[..., float]
    sympy: Callable[..., Any]  # (sympy_module, *args) -> sympy expression
    infix: str | None  # '+', '-', '*' as an operator in text; None: written as name(args)
    definition: str
    char: str | None = None  # one-character symbol for written K-expressions
    # the exact function as sympy, guards included (None: `sympy` is already exact); what
    # a controller's formula must show, since its protected forms are what runs
    exact_sympy: Callable[..., Any] | None = None

    def sympy_exact(self, sp: Any, *args: Any) -> Any:
        return (self.exact_sympy or self.sympy)(sp, *args)


def _sp_div(sp: Any, x: Any, y: Any) -> Any:
    return x / y


def _sp_ifneg(sp: Any, x: Any, y: Any, z: Any) -> Any:
    return sp.Piecewise((y, x < 0), (z, True))


def _exact_div(sp: Any, x: Any, y: Any) -> Any:
    return sp.Piecewise((x / y, sp.Abs(y) > sp.Float(1e-9)), (sp.Integer(1), True))


def _exact_log(sp: Any, x: Any) -> Any:
    return sp.Piecewise((sp.log(sp.Abs(x)), sp.Abs(x) > sp.Float(1e-9)), (sp.Integer(0), True))


def _exact_exp(sp: Any, x: Any) -> Any:
    return sp.exp(sp.Min(x, sp.Integer(50)))


def _exact_sin(sp: Any, x: Any) -> Any:
    return sp.Piecewise((sp.sin(x), sp.Abs(x) < sp.Float(1e15)), (sp.Integer(0), True))


def _exact_cos(sp: Any, x: Any) -> Any:
    return sp.Piecewise((sp.cos(x), sp.Abs(x) < sp.Float(1e15)), (sp.Integer(1), True))


_TABLE = (
    Primitive("add", 2, 0, _add, lambda sp, x, y: x + y, "+", "x + y", "+"),
    Primitive("sub", 2, 1, _sub, lambda sp, x, y: x - y, "-", "x - y", "-"),
    Primitive("mul", 2, 2, _mul, lambda sp, x, y: x * y, "*", "x * y", "*"),
    Primitive("div", 2, 3, _div, _sp_div, None,
              "protected division: x / y if abs(y) > 1e-9 else 1.0", "/", _exact_div),
    Primitive("sqrt", 1, 4, _sqrt, lambda sp, x: sp.sqrt(sp.Abs(x)), None,
              "protected square root: math.sqrt(abs(x))", "Q"),
    Primitive("ifneg", 3, 5, _ifneg, _sp_ifneg, None,
              "y if x < 0 else z", "I"),
    Primitive("neg", 1, 6, _neg, lambda sp, x: -x, "-", "-x", "N"),
    Primitive("abs", 1, 7, _abs, lambda sp, x: sp.Abs(x), None, "abs(x)", "A"),
    Primitive("min", 2, 8, _min, lambda sp, x, y: sp.Min(x, y), None,
              "x if x < y else y"),
    Primitive("max", 2, 9, _max, lambda sp, x, y: sp.Max(x, y), None,
              "x if x > y else y"),
    Primitive("sin", 1, 10, _sin, lambda sp, x: sp.sin(x), None,
              "math.sin(x) if abs(x) < 1e15 else 0.0", "S", _exact_sin),
    Primitive("cos", 1, 11, _cos, lambda sp, x: sp.cos(x), None,
              "math.cos(x) if abs(x) < 1e15 else 1.0", "C", _exact_cos),
    Primitive("tanh", 1, 12, _tanh, lambda sp, x: sp.tanh(x), None,
              "math.tanh(x)", "T"),
    Primitive("exp", 1, 13, _exp, lambda sp, x: sp.exp(x), None,
              "protected exponential: math.exp(min(x, 50.0))", "E", _exact_exp),
    Primitive("log", 1, 14, _log, lambda sp, x: sp.log(sp.Abs(x)), None,
              "protected logarithm: math.log(abs(x)) if abs(x) > 1e-9 else 0.0", "L",
              _exact_log),
    Primitive("sq", 1, 15, _sq, lambda sp, x: x**2, None, "x * x", "P"),
    # the analytic quotient (Ni, Drieberg & Rockett 2013, IEEE TEVC 17(1)): a division
    # without a pole or a sign change in y, proposed for programs that generalize
    Primitive("aq", 2, 16, _aq, lambda sp, x, y: x / sp.sqrt(1 + y**2), None,
              "analytic quotient: x / math.sqrt(1.0 + y * y)"),
)

# Samples every primitive must map to finite values (registration check).
_CHECK_VALUES = (0.0, -0.0, -1.0, -2.5, -1e6, 1.0, 2.5, 1e6)


def _check(p: Primitive, index: int) -> None:
    if p.opcode != index:
        raise ValueError(f"primitive {p.name!r}: opcode {p.opcode} must equal its row {index}")
    if p.arity not in (1, 2, 3):
        raise ValueError(f"primitive {p.name!r}: arity must be 1, 2 or 3, not {p.arity}")
    for x in _CHECK_VALUES:
        args = (x, -x, x)[: p.arity]
        if not math.isfinite(p.scalar(*args)):
            raise ValueError(f"primitive {p.name!r} is not finite at {args}")


def _checked(table: tuple[Primitive, ...]) -> tuple[Primitive, ...]:
    for index, p in enumerate(table):
        _check(p, index)
    return table


PRIMITIVES: tuple[Primitive, ...] = _checked(_TABLE)
BY_NAME: dict[str, Primitive] = {p.name: p for p in _TABLE}
BY_CHAR: dict[str, Primitive] = {p.char: p for p in _TABLE if p.char}


def lookup(name: str) -> Primitive:
    """The primitive called `name` (or written as the one character `name`)."""
    if name in BY_NAME:
        return BY_NAME[name]
    if name in BY_CHAR:
        return BY_CHAR[name]
    known = ", ".join(p.name for p in _TABLE)
    raise EmotError(f"unknown function {name!r}; known functions: {known}")


def resolve(names: tuple[str, ...] | list[str]) -> tuple[Primitive, ...]:
    """Primitives for a function set given by names; rejects duplicates."""
    prims = tuple(lookup(n.strip()) for n in names)
    if len({p.name for p in prims}) != len(prims):
        raise EmotError(f"function set {list(names)} names a function twice")
    if not prims:
        raise EmotError("the function set is empty; give at least one function")
    return prims
