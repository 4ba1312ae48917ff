"""`GepRegressor`: symbolic regression with the GEP engine behind scikit-learn's estimator
interface (`fit`, `predict`, `score`, `get_params`/`set_params`), as gplearn and PySR offer.

Fitness is the mean squared error of the linked genes on the training cases, divided by the
targets' variance (so one setting works at any scale; 0 is a perfect fit, 1 is predicting
the mean); selection is the engine's own (tournament by default). The best individual ever
seen is kept (`best_`), and `equations_` lists the best seen at each expression size, the
trade-off between length and error that a user picks from.

Needs scikit-learn (`pip install emot[sklearn]`); the engine itself does not.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from sklearn.base import BaseEstimator, RegressorMixin
from sklearn.utils.validation import check_is_fitted, validate_data

from emot.errors import EmotError
from emot.gep import formula
from emot.gep.algorithm import Engine, GepConfig
from emot.gep.evaluate import evaluate_cases, link
from emot.gep.genome import GenomeSpec, Population
from emot.gep.karva import compile_population
from emot.gep.primitives import lookup


@dataclass(frozen=True)
class Equation:
    """One row of `equations_`: the best individual seen with this many nodes."""

    complexity: int  # nodes of the expressed trees, genes and links together
    loss: float  # mean squared error / variance of the targets, on the training cases
    equation: str  # the exact expression, in emot's grammar
    individual: Population


class GepRegressor(RegressorMixin, BaseEstimator):
    """Symbolic regression by Gene Expression Programming (Ferreira 2001).

    Defaults solve low-degree polynomials on tens of cases without tuning (chosen on
    tuning problems, see benchmarks/RESULTS.md); `random_state` fixes every draw.
    """

    def __init__(self, functions: tuple[str, ...] = ("add", "sub", "mul", "div"),
                 head: int = 10, genes: int = 3, link: str = "add", constants: int = 0,
                 constant_range: tuple[float, float] = (-10.0, 10.0),
                 population_size: int = 100, generations: int = 1000,
                 tournament_size: int = 6, mutation: float = 0.044,
                 stop_loss: float = 1e-12, random_state: Any = None) -> None:
        self.functions = functions
        self.head = head
        self.genes = genes
        self.link = link
        self.constants = constants
        self.constant_range = constant_range
        self.population_size = population_size
        self.generations = generations
        self.tournament_size = tournament_size
        self.mutation = mutation
        self.stop_loss = stop_loss
        self.random_state = random_state

    def fit(self, X: Any, y: Any) -> GepRegressor:
        X, y = validate_data(self, X, y, y_numeric=True, dtype=np.float64)
        given = getattr(self, "feature_names_in_", None)
        names = (tuple(str(n) for n in given) if _usable(given)
                 else tuple(f"x{i}" for i in range(X.shape[1])))
        self.terminals_ = names
        engine = self._engine(names)
        cases = np.ascontiguousarray(X)
        scale = float(np.var(y)) or 1.0
        rng = _rng(self.random_state)
        state = engine.init(rng)
        front: dict[int, Equation] = {}
        best_loss, best = np.inf, None
        for generation in range(self.generations + 1):
            pop = engine.ask(state)
            loss = _loss(self._outputs(engine.spec, pop, cases), y, scale)
            i = int(np.argmin(loss))
            if loss[i] < best_loss:
                best_loss, best = float(loss[i]), pop.take(np.array([i]))
            self._remember(engine.spec, front, pop, loss)
            if best_loss <= self.stop_loss or generation == self.generations:
                break
            state = engine.tell(rng, state, loss)
        self.best_, self.loss_, self.n_generations_ = best, best_loss, generation
        self.equations_ = sorted(_pareto(front), key=lambda e: e.complexity)
        return self

    def predict(self, X: Any) -> np.ndarray:
        check_is_fitted(self, "best_")
        X = validate_data(self, X, reset=False, dtype=np.float64)
        return self._outputs(self._spec(), self.best_, np.ascontiguousarray(X))[0]

    def expression(self) -> str:
        """The best individual's exact expression (emot's grammar; protected functions by
        name, as they compute)."""
        check_is_fitted(self, "best_")
        return _text(self._spec(), self.best_, self.link)

    def sympy(self, exact: bool = True) -> Any:
        """The best as a sympy expression: exactly the function that runs (`exact`, guards
        of protected functions as Piecewise) or in plain algebra."""
        check_is_fitted(self, "best_")
        spec, b = self._spec(), self.best_
        genes = [formula.gene_sympy(spec, b.genes[0, g], b.dc[0, g], b.constants[0, g], exact)
                 for g in range(spec.n_genes)]
        return formula.link_sympy(genes, self.link, exact)

    def latex(self, exact: bool = True) -> str:
        import sympy as sp

        return sp.latex(self.sympy(exact))

    def _spec(self, names: tuple[str, ...] | None = None) -> GenomeSpec:
        """Built when needed, not kept: its primitives hold functions pickle cannot name."""
        if lookup(self.link).arity != 2:
            raise EmotError(f"the linking function must take two arguments: {self.link!r}")
        return GenomeSpec(tuple(self.functions), names or self.terminals_, head=self.head,
                          n_genes=self.genes, n_constants=self.constants,
                          constant_range=tuple(self.constant_range))

    def _engine(self, names: tuple[str, ...]) -> Engine:
        spec = self._spec(names)
        config = GepConfig(population_size=self.population_size,
                           tournament_size=self.tournament_size, mutation=self.mutation,
                           dc_mutation=self.mutation)
        return Engine(spec, config)

    def _outputs(self, spec: GenomeSpec, pop: Population, cases: np.ndarray) -> np.ndarray:
        out = evaluate_cases(compile_population(spec, pop), cases)
        return link(out, lookup(self.link).opcode)

    def _remember(self, spec: GenomeSpec, front: dict[int, Equation], pop: Population,
                  loss: np.ndarray) -> None:
        sizes = compile_population(spec, pop).size.sum(axis=1) + self.genes - 1
        for c in np.unique(sizes):
            i = int(np.flatnonzero(sizes == c)[np.argmin(loss[sizes == c])])
            if np.isfinite(loss[i]) and (c not in front or loss[i] < front[c].loss):
                one = pop.take(np.array([i]))
                front[int(c)] = Equation(int(c), float(loss[i]),
                                         _text(spec, one, self.link), one)

    def __sklearn_tags__(self) -> Any:
        tags = super().__sklearn_tags__()
        tags.regressor_tags.poor_score = True  # a short default run may not fit any data
        return tags


def _loss(pred: np.ndarray, y: np.ndarray, scale: float) -> np.ndarray:
    with np.errstate(over="ignore", invalid="ignore"):
        loss = np.mean((pred - y) ** 2, axis=1) / scale
    return np.where(np.isfinite(loss), loss, np.inf)


def _pareto(front: dict[int, Equation]) -> list[Equation]:
    """Each size's best that no smaller expression matches or beats."""
    kept, best = [], np.inf
    for c in sorted(front):
        if front[c].loss < best:
            kept.append(front[c])
            best = front[c].loss
    return kept


def _text(spec: GenomeSpec, one: Population, link_name: str) -> str:
    texts = [formula.gene_text_precedence(spec, one.genes[0, g], one.dc[0, g],
                                          one.constants[0, g]) for g in range(spec.n_genes)]
    return formula.link_text(texts, link_name)


def _usable(names: Any) -> bool:
    """Feature names that can be terminals (identifiers, distinct)."""
    return names is not None and all(str(n).isidentifier() for n in names)


def _rng(random_state: Any) -> np.random.Generator:
    """The engine's Generator from sklearn's kinds of random_state (None, int, RandomState,
    Generator)."""
    if isinstance(random_state, np.random.Generator):
        return random_state
    if isinstance(random_state, np.random.RandomState):
        return np.random.default_rng(random_state.randint(2**31))
    return np.random.default_rng(random_state)
