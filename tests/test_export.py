"""Gene -> exact text, sympy, LaTeX; the text evaluates (as Python) to the kernel's value."""

import math

import numpy as np
from hypothesis import given, settings

from emot.export.controller import parse_expression
from emot.gep import formula, primitives, reference
from strategies import spec_and_population

NAMESPACE = {p.name: p.scalar for p in primitives.PRIMITIVES}


@settings(max_examples=80, deadline=None)
@given(spec_and_population())
def test_text_is_exact(case):
    spec, pop, seed = case
    x = np.random.default_rng(seed).normal(0, 2, len(spec.terminals))
    env = dict(NAMESPACE, **dict(zip(spec.terminals, x, strict=False)))
    for g in range(spec.n_genes):
        text = formula.gene_text(spec, pop.genes[0, g], pop.dc[0, g], pop.constants[0, g])
        expected = reference.evaluate_gene(spec, list(pop.genes[0, g]), list(x),
                                           list(pop.dc[0, g]), list(pop.constants[0, g]))
        got = eval(text, {"__builtins__": {}}, env)  # test only: checks the text's meaning
        assert got == expected or (math.isnan(got) and math.isnan(expected))
        # the controller file's own reader (no Python parser) gives the same value
        read = parse_expression(text, {p.name for p in spec.primitives},
                                set(spec.terminals))(dict(zip(spec.terminals, x, strict=False)))
        assert read == expected or (math.isnan(read) and math.isnan(expected))


def test_the_reader_takes_any_depth():
    """A head of 1000 can nest 1000 calls: deeper than Python's parser (200 parentheses)
    and its recursion limit; the controller grammar is read with an explicit stack."""
    depth = 5000
    text = "div(" * depth + "a" + ", 2.0)" * depth + " - " + "-(" * depth + "a" + ")" * depth
    f = parse_expression(text, {"div"}, {"a"})
    left = 3.0
    for _ in range(depth):
        left = primitives.BY_NAME["div"].scalar(left, 2.0)
    assert f({"a": 3.0}) == left - (-1) ** depth * 3.0


def test_precedence_keeps_evaluation_order():
    from emot.gep.notation import parse_written, spec_for_written

    spec = spec_for_written(["+a+bc"], None)
    gene = parse_written("+a+bc", spec, bare=True)[0]
    assert formula.gene_text(spec, gene) == "a + (b + c)"
    spec = spec_for_written(["-+abc"], None)
    assert formula.gene_text(spec, parse_written("-+abc", spec, bare=True)[0]) == "b + c - a"


def test_latex_and_simplify():
    from emot.gep.notation import parse_written, spec_for_written

    spec = spec_for_written(["Q*+-abcd"], None)
    expr = formula.gene_sympy(spec, parse_written("Q*+-abcd", spec, bare=True)[0])
    assert "sqrt" in formula.to_latex(expr)
