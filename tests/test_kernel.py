"""The evaluation kernel against the slow recursive interpreter, on random genomes."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from emot.gep import reference
from emot.gep.evaluate import apply, evaluate_cases, evaluate_each, link
from emot.gep.karva import compile_population
from emot.gep.primitives import PRIMITIVES
from strategies import spec_and_population


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


def reference_value(spec, pop, i, g, x):
    return reference.evaluate_gene(spec, list(pop.genes[i, g]), list(x),
                                   list(pop.dc[i, g]), list(pop.constants[i, g]))


@settings(max_examples=150, deadline=None)
@given(spec_and_population(), st.integers(0, 2**31))
def test_each_matches_reference(case, seed):
    spec, pop, _ = case
    rng = np.random.default_rng(seed)
    inputs = rng.normal(0, 3, (pop.size, len(spec.terminals)))
    inputs[rng.random(inputs.shape) < 0.1] = 0.0  # protected paths
    out = evaluate_each(compile_population(spec, pop), inputs)
    for i in range(pop.size):
        for g in range(spec.n_genes):
            assert same(out[i, g], reference_value(spec, pop, i, g, inputs[i]))


@settings(max_examples=100, deadline=None)
@given(spec_and_population(), st.integers(0, 2**31), st.sampled_from([1, 5, 40]))
def test_cases_match_reference(case, seed, n_cases):
    spec, pop, _ = case
    rng = np.random.default_rng(seed)
    cases = rng.normal(0, 3, (n_cases, len(spec.terminals)))
    out = evaluate_cases(compile_population(spec, pop), cases)
    for i in range(pop.size):
        for g in range(spec.n_genes):
            for j in range(cases.shape[0]):
                assert same(out[i, g, j], reference_value(spec, pop, i, g, cases[j]))


def test_every_primitive_is_dispatched_to_its_definition():
    rng = np.random.default_rng(0)
    for p in PRIMITIVES:
        for _ in range(50):
            args = rng.normal(0, 4, 3)
            args[rng.random(3) < 0.2] = 0.0
            assert same(apply(p.opcode, *args), p.scalar(*args[: p.arity])), p.name


def test_link_folds_left():
    outputs = np.array([[[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]])
    assert np.array_equal(link(outputs, 0), [[9.0, 12.0]])
    assert np.array_equal(link(outputs, 1), [[1 - 3 - 5, 2 - 4 - 6]])
