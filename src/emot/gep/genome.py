"""Genome layout (head, tail, Dc), random initialization and the validity check.

Symbols are small integers: the functions first (in the order of the function set), then the
variable terminals, then (with random numerical constants) the constant marker `?`. A population
is three arrays: `genes [P, G, h+t]`, `dc [P, G, t]` (width 0 without constants) and
`constants [P, G, C]` (width 0 without constants).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from emot.errors import EmotError
from emot.gep.primitives import Primitive, resolve

SYMBOL_DTYPE = np.int16
MAX_HEAD = 10_000  # far past any useful gene (Ferreira uses 5-20; the paper 10)
MAX_CONSTANTS = 10_000  # Dc symbols are int16 too; GEP-RNC uses about 10
CONSTANT_MARKER = "?"


@dataclass(frozen=True)
class GenomeSpec:
    """Everything that fixes the shape and alphabet of a chromosome."""

    functions: tuple[str, ...]
    terminals: tuple[str, ...]
    head: int
    n_genes: int = 1
    n_constants: int = 0  # size of each gene's constant array; 0 disables GEP-RNC
    constant_range: tuple[float, float] = (-6.0, 6.0)
    integer_constants: bool = False
    # Chance that a random head symbol (initial population, head mutation) is a function;
    # None: every symbol equally likely, as Ferreira defines it (= functions / symbols).
    function_probability: float | None = None
    primitives: tuple[Primitive, ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "functions", tuple(self.functions))
        object.__setattr__(self, "terminals", tuple(self.terminals))
        object.__setattr__(self, "constant_range", tuple(float(v) for v in self.constant_range))
        object.__setattr__(self, "primitives", resolve(self.functions))
        _check_spec(self)

    @property
    def head_function_probability(self) -> float:
        """The effective chance of a function in a random head symbol."""
        if self.function_probability is None:
            return self.n_functions / self.n_symbols
        return self.function_probability

    @property
    def n_functions(self) -> int:
        return len(self.functions)

    @property
    def has_constants(self) -> bool:
        return self.n_constants > 0

    @cached_property
    def n_terminals(self) -> int:
        """Variables plus the constant marker, if any."""
        return len(self.terminals) + (1 if self.has_constants else 0)

    @cached_property
    def n_symbols(self) -> int:
        return self.n_functions + self.n_terminals

    @cached_property
    def max_arity(self) -> int:
        return max(p.arity for p in self.primitives)

    @cached_property
    def tail(self) -> int:
        return self.head * (self.max_arity - 1) + 1

    @cached_property
    def gene_length(self) -> int:
        return self.head + self.tail

    @cached_property
    def dc_length(self) -> int:
        return self.tail if self.has_constants else 0

    @cached_property
    def constant_symbol(self) -> int:
        """The integer of `?`, or -1 without constants."""
        return self.n_symbols - 1 if self.has_constants else -1

    @cached_property
    def arities(self) -> np.ndarray:
        """Arity of every symbol, terminals 0."""
        a = np.zeros(self.n_symbols, dtype=np.int32)
        a[: self.n_functions] = [p.arity for p in self.primitives]
        return a

    @cached_property
    def opcodes(self) -> np.ndarray:
        return np.array([p.opcode for p in self.primitives], dtype=np.int32)

    @cached_property
    def symbol_names(self) -> tuple[str, ...]:
        marker = (CONSTANT_MARKER,) if self.has_constants else ()
        return tuple(p.name for p in self.primitives) + self.terminals + marker


def _check_spec(spec: GenomeSpec) -> None:
    if spec.head < 1:
        raise EmotError(f"head length must be at least 1, not {spec.head}")
    if spec.n_genes < 1:
        raise EmotError(f"the number of genes must be at least 1, not {spec.n_genes}")
    if spec.n_terminals < 1:
        raise EmotError("there are no terminals; give at least one variable or constants")
    if len(set(spec.terminals)) != len(spec.terminals):
        raise EmotError(f"terminal names must be distinct: {list(spec.terminals)}")
    if CONSTANT_MARKER in spec.terminals:
        raise EmotError("'?' is the constant marker and cannot name a terminal")
    if spec.n_constants < 0:
        raise EmotError(f"the number of constants cannot be negative ({spec.n_constants})")
    lo, hi = spec.constant_range
    if not lo <= hi:
        raise EmotError(f"constant range {lo}..{hi} is empty; write it as LOW,HIGH")
    if spec.function_probability is not None and not 0.0 <= spec.function_probability <= 1.0:
        raise EmotError("function_probability must be within [0, 1]")
    if spec.n_symbols > np.iinfo(SYMBOL_DTYPE).max:
        raise EmotError(f"{spec.n_symbols} symbols (functions + terminals + '?') do not fit "
                        f"the genome's int16 symbols; use at most "
                        f"{np.iinfo(SYMBOL_DTYPE).max - spec.n_functions - 1} terminals")
    if spec.n_constants > MAX_CONSTANTS or spec.head > MAX_HEAD:
        raise EmotError(f"head {spec.head} and {spec.n_constants} constants per gene: the "
                        f"limits are head {MAX_HEAD} and {MAX_CONSTANTS} constants")


@dataclass(frozen=True)
class Population:
    """A population's genomes: plain arrays, one row per individual."""

    genes: np.ndarray
    dc: np.ndarray
    constants: np.ndarray

    @property
    def size(self) -> int:
        return int(self.genes.shape[0])

    def take(self, index: np.ndarray) -> Population:
        """The individuals at `index` (copies), in that order."""
        return Population(self.genes[index].copy(), self.dc[index].copy(),
                          self.constants[index].copy())

    def copy(self) -> Population:
        return Population(self.genes.copy(), self.dc.copy(), self.constants.copy())


def random_head_symbols(rng: np.random.Generator, spec: GenomeSpec, shape: tuple) -> np.ndarray:
    """Head symbols: a function with the spec's probability, else a terminal, uniformly."""
    is_function = rng.random(shape) < spec.head_function_probability
    functions = rng.integers(0, spec.n_functions, shape)
    terminals = rng.integers(spec.n_functions, spec.n_symbols, shape)
    return np.where(is_function, functions, terminals).astype(SYMBOL_DTYPE)


def random_tail_symbols(rng: np.random.Generator, spec: GenomeSpec, shape: tuple) -> np.ndarray:
    return rng.integers(spec.n_functions, spec.n_symbols, shape).astype(SYMBOL_DTYPE)


def random_constants(rng: np.random.Generator, spec: GenomeSpec, shape: tuple) -> np.ndarray:
    lo, hi = spec.constant_range
    if spec.integer_constants:
        return rng.integers(int(np.ceil(lo)), int(np.floor(hi)) + 1, shape).astype(np.float64)
    return rng.uniform(lo, hi, shape)


def random_population(rng: np.random.Generator, spec: GenomeSpec, size: int) -> Population:
    """A random population of `size` valid chromosomes."""
    if size < 1:
        raise EmotError(f"population size must be at least 1, not {size}")
    g = spec.n_genes
    head = random_head_symbols(rng, spec, (size, g, spec.head))
    tail = random_tail_symbols(rng, spec, (size, g, spec.tail))
    genes = np.concatenate([head, tail], axis=2)
    dc = rng.integers(0, max(spec.n_constants, 1), (size, g, spec.dc_length)).astype(SYMBOL_DTYPE)
    constants = random_constants(rng, spec, (size, g, spec.n_constants))
    return Population(genes, dc, constants)


def validate(spec: GenomeSpec, population: Population) -> None:
    """Raise ValueError naming the first way `population` breaks `spec`."""
    p = population.genes.shape[0]
    expected = {
        "genes": (p, spec.n_genes, spec.gene_length),
        "dc": (p, spec.n_genes, spec.dc_length),
        "constants": (p, spec.n_genes, spec.n_constants),
    }
    for name, shape in expected.items():
        actual = getattr(population, name).shape
        if actual != shape:
            raise EmotError(f"{name} has shape {actual}, expected {shape}")
    genes = population.genes
    if genes.min(initial=0) < 0 or genes.max(initial=0) >= spec.n_symbols:
        raise EmotError(f"a symbol is outside 0..{spec.n_symbols - 1}")
    tail = genes[:, :, spec.head:]
    if tail.size and tail.min() < spec.n_functions:
        raise EmotError("a function stands in a tail; tails hold terminals only")
    dc = population.dc
    if dc.size and (dc.min() < 0 or dc.max() >= spec.n_constants):
        raise EmotError(f"a Dc symbol is outside 0..{spec.n_constants - 1}")
    lo, hi = spec.constant_range
    c = population.constants
    if c.size and (not np.all(np.isfinite(c)) or c.min() < lo or c.max() > hi):
        raise EmotError(f"a constant lies outside the range {lo}..{hi}")
