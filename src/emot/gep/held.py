"""Genes held as given: an engine whose every population carries some genes fixed.

An animator may write one joint's program by hand (the head held still, a bearing that
points at the target) and let evolution find the others. The held genes are written over
every individual at the start and after every reproduction, whole (symbols, Dc and
constants), so selection and the operators work on the other genes alone: a held gene
that an operator changed, or that gene transposition carried elsewhere, is restored before
the population is evaluated. The engine draws the same random numbers as the one it wraps.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from emot.gep.algorithm import Engine, GepState
from emot.gep.genome import GenomeSpec, Population

Gene = tuple[np.ndarray, np.ndarray, np.ndarray]  # symbols, Dc, constants (encode's)


@dataclass(frozen=True)
class HeldEngine:
    """`engine` with gene `g` of every individual held at `genes[g]`."""

    engine: Engine
    genes: dict[int, Gene]

    @property
    def spec(self) -> GenomeSpec:
        return self.engine.spec

    @property
    def config(self) -> Any:
        return self.engine.config

    def hold(self, pop: Population) -> Population:
        """`pop` with the held genes written over each individual's."""
        out = pop.copy()
        for g, (symbols, dc, constants) in self.genes.items():
            out.genes[:, g] = symbols
            out.dc[:, g] = dc
            out.constants[:, g] = constants
        return out

    def init(self, rng: np.random.Generator) -> GepState:
        state = self.engine.init(rng)
        return replace(state, population=self.hold(state.population))

    def ask(self, state: GepState) -> Population:
        return self.engine.ask(state)

    def tell(self, rng: np.random.Generator, state: GepState, standardized: np.ndarray,
             **kwargs: Any) -> GepState:
        after = self.engine.tell(rng, state, standardized, **kwargs)
        return replace(after, population=self.hold(after.population))
