"""Karva decoding against the EMOT paper's and Ferreira's published chromosomes."""

import numpy as np
import pytest

from emot.gep import formula, reference
from emot.gep.genome import Population
from emot.gep.karva import compile_population, orf_length
from emot.gep.notation import parse_written, spec_for_written


def decode(text, head=None, genes=1):
    spec = spec_for_written([text], head, genes)
    return spec, parse_written(text, spec, bare=head is None)


def simplified(spec, gene):
    return str(formula.simplify(formula.gene_sympy(spec, gene)))


def test_chromosome_1_is_sqrt_of_product():
    spec, genes = decode("Q*+-abcd")
    assert formula.gene_text(spec, genes[0]) == "sqrt((a + b) * (c - d))"
    a, b, c, d = 3.0, 5.0, 7.0, 2.0
    value = reference.evaluate_gene(spec, list(genes[0]), [a, b, c, d])
    assert value == pytest.approx(np.sqrt((a + b) * (c - d)))


def test_chromosome_2_orf_ends_at_position_10():
    spec, genes = decode("+Q-/b*aaQbaabaabbaaab", head=10)
    assert spec.tail == 11 and spec.gene_length == 21
    assert orf_length(genes[0], spec.arities) == 11  # positions 0..10
    assert formula.gene_text(spec, genes[0]) == "sqrt(div(a, a)) + (b - sqrt(a) * b)"
    a, b = 2.0, 3.0
    value = reference.evaluate_gene(spec, list(genes[0]), [a, b])
    assert value == pytest.approx(np.sqrt(a / a) + (b - np.sqrt(a) * b))


def test_chromosome_3_three_genes():
    spec, genes = decode("-b*babbab*Qb+abbba-*Qabbaba", head=4, genes=3)
    texts = [formula.gene_text(spec, g) for g in genes]
    assert texts == ["b - b * a", "sqrt(a + b) * b", "a * b - sqrt(b)"]
    assert simplified(spec, genes[0]) == "b*(1 - a)"


@pytest.mark.parametrize("text,head,genes", [
    ("Q*+-abcd", None, 1),
    ("+Q-/b*aaQbaabaabbaaab", 10, 1),
    ("-b*babbab*Qb+abbba-*Qabbaba", 4, 3),
])
def test_compiled_programs_match_reference(text, head, genes):
    spec, g = decode(text, head, genes)
    pop = Population(g[None].copy(), np.zeros((1, genes, 0), np.int16),
                     np.zeros((1, genes, 0)))
    programs = compile_population(spec, pop)
    for k in range(genes):
        assert programs.size[0, k] == reference.tree_size(spec, list(g[k]))
        assert programs.size[0, k] == orf_length(g[k], spec.arities)


def test_errors_are_one_line():
    with pytest.raises(ValueError, match="incomplete"):
        decode("Q*+-ab")
    with pytest.raises(ValueError, match="tail"):
        decode("+Q-/b*aaQbaabaabbaaQb", head=10)
    with pytest.raises(ValueError, match="must have 21"):
        decode("+Q-/b*aaQbaabaabbaaa", head=10)
    with pytest.raises(ValueError, match="unknown symbol"):
        decode("+a$")
