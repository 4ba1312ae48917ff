"""emot.gep.encode: a formula as a gene, checked against the decoder (formula.gene_text and
the reference evaluator) on random genes, and on the genes the experiments pin by hand."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings

from emot.errors import EmotError
from emot.gep import formula, reference
from emot.gep.encode import encode
from emot.gep.genome import GenomeSpec, Population, validate
from strategies import spec_and_population


def _text(spec: GenomeSpec, gene) -> str:
    symbols, dc, constants = gene
    return formula.gene_text(spec, symbols, dc if spec.has_constants else None,
                             constants if spec.has_constants else None)


@settings(max_examples=150, deadline=None)
@given(spec_and_population())
def test_every_random_gene_comes_back_from_its_text(case) -> None:
    """Without `neg` every gene's text is unambiguous: the encoded gene writes the same text
    and computes the same values (with `neg`, `-0.5` may be neg(0.5) or the constant -0.5:
    the next test)."""
    spec, pop, seed = case
    assume("neg" not in spec.functions)
    rng = np.random.default_rng(seed)
    for i in range(pop.size):
        for g in range(spec.n_genes):
            original = (pop.genes[i, g], pop.dc[i, g], pop.constants[i, g])
            text = _text(spec, original)
            again = encode(spec, text)
            assert _text(spec, again) == text
            one = Population(pop.genes[i:i + 1].copy(), pop.dc[i:i + 1].copy(),
                             pop.constants[i:i + 1].copy())
            one.genes[0, g], one.dc[0, g], one.constants[0, g] = again
            validate(spec, one)  # a gene that fits the genome, head and tail
            inputs = list(rng.uniform(-3, 3, len(spec.terminals)))
            before = reference.evaluate_gene(spec, list(original[0]), inputs,
                                             list(original[1]), list(original[2]))
            after = reference.evaluate_gene(spec, list(again[0]), inputs, list(again[1]),
                                            list(again[2]))
            assert after == before or (np.isnan(after) and np.isnan(before))


def test_a_negated_number_is_a_negative_constant_and_a_negated_expression_neg() -> None:
    spec = GenomeSpec(("add", "mul", "neg"), ("x",), head=4, n_constants=3)
    symbols, _, constants = encode(spec, "-2.5 * x + -x")
    assert [spec.symbol_names[s] for s in symbols[:6]] == ["add", "mul", "neg", "?", "x", "x"]
    assert constants[0] == -2.5
    for x in (-1.5, 0.0, 2.0):
        assert reference.evaluate_gene(spec, list(symbols), [x], [0] * spec.dc_length,
                                       list(constants)) == -2.5 * x + -x


SPEC = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), ("t", "k1", "target[0]",
                  "target[1]"), head=10, n_constants=10)


def test_a_formula_is_written_in_level_order_with_its_numbers_in_order() -> None:
    symbols, dc, constants = encode(SPEC, "ifneg(target[0] + 0.25, 6, 2 * target[1])")
    names = [SPEC.symbol_names[s] for s in symbols[:8]]
    assert names == ["ifneg", "add", "?", "mul", "target[0]", "?", "?", "target[1]"]
    assert list(dc[:3]) == [0, 1, 2] and list(constants[:3]) == [6.0, 0.25, 2.0]
    assert formula.gene_text(SPEC, symbols, dc, constants) == \
        "ifneg(target[0] + 0.25, 6.0, 2.0 * target[1])"


def test_the_experiments_hand_written_bearing_gene_is_the_encoded_law() -> None:
    """pinned_bearing.py writes its `turn` law symbol by symbol; the encoder writes the
    same ORF from the law's text."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "experiments" / "generalize"))
    import pinned_bearing

    text = "ifneg(target[0] + 0.25, 6.0, target[1] * 5.0)"  # as gene_text writes the pin
    symbols, _, constants = encode(SPEC, text)
    law, order = pinned_bearing.LAWS["turn"]
    assert [SPEC.symbol_names[s] for s in symbols[:len(law)]] == list(law)
    values = {"turn": pinned_bearing.TURN, "behind": pinned_bearing.BEHIND, "gain": 5.0}
    assert list(constants[:len(order)]) == [values[c] for c in order]


@pytest.mark.parametrize(("text", "message"), [
    ("sqrt(k1)", "calls sqrt(), which is not one of the functions (add, div, ifneg"),
    ("k1 + x", "'x', which is not a terminal"),
    ("-k1", "'neg' is not in the function set"),
    ("10 * k1", "10 lies outside the constant range -6..6"),
    ("k1 * (k1 * (k1 * (k1 * (k1 * (k1 * (k1 * (k1 * (k1 * (k1 * (k1 * k1))))))))))",
     "does not fit a head of 10"),
    ("ifneg(ifneg(0.1, 0.2, 0.3), ifneg(0.4, 0.5, 0.6), ifneg(0.7, 0.8, 0.9)) + 1.5 * 2.5",
     "11 different numbers; a gene holds at most 10"),
    ("2 * k1 + 2 * t", None),  # equal numbers share a slot
    ("ifneg(k1, 2)", "ifneg() with 2 arguments is not allowed"),
])
def test_a_formula_that_does_not_fit_says_why(text: str, message: str | None) -> None:
    if message is None:
        _, dc, constants = encode(SPEC, text)
        assert list(dc[:2]) == [0, 0] and constants[0] == 2.0
        return
    with pytest.raises(EmotError, match=message.replace("(", r"\(").replace(")", r"\)")):
        encode(SPEC, text)
