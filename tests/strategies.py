"""Hypothesis strategies for genome specs and populations."""

import numpy as np
from hypothesis import strategies as st

from emot.gep.genome import GenomeSpec, random_population
from emot.gep.primitives import PRIMITIVES

ALL = [p.name for p in PRIMITIVES]


@st.composite
def specs(draw, constants=None):
    functions = draw(st.lists(st.sampled_from(ALL), min_size=1, max_size=6, unique=True))
    n_vars = draw(st.integers(0 if constants is not False else 1, 4))
    n_const = 0 if constants is False else draw(st.integers(0 if constants is None else 1, 5))
    if n_vars == 0 and n_const == 0:
        n_vars = 1
    return GenomeSpec(tuple(functions), tuple(f"x{i}" for i in range(n_vars)),
                      head=draw(st.integers(1, 8)), n_genes=draw(st.integers(1, 4)),
                      n_constants=n_const, constant_range=(-6.0, 6.0),
                      integer_constants=draw(st.booleans()))


@st.composite
def spec_and_population(draw, constants=None):
    spec = draw(specs(constants))
    seed = draw(st.integers(0, 2**32 - 1))
    size = draw(st.integers(2, 12))
    return spec, random_population(np.random.default_rng(seed), spec, size), seed
