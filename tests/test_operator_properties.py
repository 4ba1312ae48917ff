"""Every operator keeps every genome valid and its length; rates of 0 change nothing."""

import numpy as np
import pytest
from hypothesis import given, settings

from emot.gep import mutation, recombination, transposition
from emot.gep.algorithm import GepConfig, modify
from emot.gep.genome import validate
from strategies import spec_and_population

L = (1, 2, 3, 4)
OPERATORS = {
    "mutate": lambda r, s, p, k: mutation.mutate(r, s, p, k),
    "mutate_dc": lambda r, s, p, k: mutation.mutate_dc(r, s, p, k),
    "mutate_constants": lambda r, s, p, k: mutation.mutate_constants(r, s, p, k),
    "tune_constants": lambda r, s, p, k: mutation.tune_constants(r, s, p, k),
    "transpose_is": lambda r, s, p, k: transposition.transpose_is(r, s, p, k, L),
    "transpose_ris": lambda r, s, p, k: transposition.transpose_ris(r, s, p, k, L),
    "transpose_gene": lambda r, s, p, k: transposition.transpose_gene(r, s, p, k),
    "transpose_dc_is": lambda r, s, p, k: transposition.transpose_dc_is(r, s, p, k, L),
    "one_point": lambda r, s, p, k: recombination.recombine_one_point(r, s, p, k),
    "two_point": lambda r, s, p, k: recombination.recombine_two_point(r, s, p, k),
    "gene": lambda r, s, p, k: recombination.recombine_genes(r, s, p, k),
}


@pytest.mark.parametrize("name", sorted(OPERATORS))
@settings(max_examples=40, deadline=None)
@given(case=spec_and_population())
def test_operator_keeps_genomes_valid(name, case):
    spec, pop, seed = case
    out = OPERATORS[name](np.random.default_rng(seed), spec, pop, 1.0)
    validate(spec, out)
    assert out.genes.shape == pop.genes.shape and out.dc.shape == pop.dc.shape
    validate(spec, pop)  # the input is not modified in place into something invalid
    zero = OPERATORS[name](np.random.default_rng(seed), spec, pop, 0.0)
    assert np.array_equal(zero.genes, pop.genes) and np.array_equal(zero.dc, pop.dc)
    assert np.array_equal(zero.constants, pop.constants)


@settings(max_examples=40, deadline=None)
@given(case=spec_and_population())
def test_operators_do_not_modify_their_input(case):
    spec, pop, seed = case
    before = pop.copy()
    for op in OPERATORS.values():
        op(np.random.default_rng(seed), spec, pop, 1.0)
    assert np.array_equal(before.genes, pop.genes) and np.array_equal(before.dc, pop.dc)
    assert np.array_equal(before.constants, pop.constants)


@settings(max_examples=30, deadline=None)
@given(case=spec_and_population())
def test_all_operators_together(case):
    spec, pop, seed = case
    rng = np.random.default_rng(seed)
    config = GepConfig(population_size=pop.size, tournament_size=2, mutation=0.3,
                       is_transposition=1, ris_transposition=1, gene_transposition=1,
                       one_point=1, two_point=1, gene_recombination=1, dc_mutation=0.3,
                       dc_transposition=1, constant_mutation=0.3, constant_tuning=1)
    for _ in range(3):
        pop = modify(rng, spec, config, pop)
        validate(spec, pop)


def test_mutation_rate_is_per_symbol():
    from emot.gep.genome import GenomeSpec, random_population

    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a", "b"), head=6, n_genes=3)
    pop = random_population(np.random.default_rng(1), spec, 2000)
    out = mutation.mutate(np.random.default_rng(2), spec, pop, 0.051)
    changed = (out.genes != pop.genes).sum(axis=(1, 2)).mean()
    assert changed == pytest.approx(0.051 * 39, rel=0.05)  # about two point mutations
    tail = out.genes[:, :, spec.head:]
    assert (tail >= spec.n_functions).all()


@settings(max_examples=40, deadline=None)
@given(case=spec_and_population())
def test_fused_modify_equals_the_operators_one_by_one(case):
    from emot.gep.algorithm import modify_stepwise

    spec, pop, seed = case
    config = GepConfig(population_size=pop.size, tournament_size=2, mutation=0.2,
                       dc_mutation=0.2, constant_mutation=0.2, gene_transposition=0.5)
    a = modify(np.random.default_rng(seed), spec, config, pop)
    b = modify_stepwise(np.random.default_rng(seed), spec, config, pop)
    for f in ("genes", "dc", "constants"):
        assert np.array_equal(getattr(a, f), getattr(b, f)), f
