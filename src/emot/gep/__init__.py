"""The GEP engine: numpy (+ numba for the kernels) only; no physics, no I/O, no global state."""

from emot._numba_cache import configure

configure()  # before any kernel is defined

# ruff: noqa: E402

from emot.gep.algorithm import Engine, GepConfig, GepState
from emot.gep.evaluate import evaluate_cases, evaluate_each
from emot.gep.genome import GenomeSpec, Population, random_population, validate
from emot.gep.karva import Programs, compile_population
from emot.gep.regression import RegressionProblem, run_regression

__all__ = [
    "Engine",
    "GenomeSpec",
    "GepConfig",
    "GepState",
    "Population",
    "Programs",
    "RegressionProblem",
    "compile_population",
    "evaluate_cases",
    "evaluate_each",
    "random_population",
    "run_regression",
    "validate",
]
