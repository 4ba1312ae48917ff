"""The GEP engine: numpy (+ numba for the kernels) only; no physics, no I/O, no global state."""

from emot._numba_cache import configure

configure()  # before any kernel is defined

# ruff: noqa: E402

from emot.gep.algorithm import Engine, GepConfig, GepState
from emot.gep.encode import encode
from emot.gep.evaluate import evaluate_cases, evaluate_each
from emot.gep.genome import GenomeSpec, Population, random_population, validate
from emot.gep.karva import Programs, compile_population
from emot.gep.regression import RegressionProblem, run_regression, run_regressions


def __getattr__(name: str):  # PEP 562: the estimator needs scikit-learn, the engine does not
    if name == "GepRegressor":
        from emot.gep.estimator import GepRegressor

        return GepRegressor
    raise AttributeError(f"module 'emot.gep' has no attribute {name!r}")


__all__ = [
    "Engine",
    "GenomeSpec",
    "GepConfig",
    "GepRegressor",
    "GepState",
    "Population",
    "Programs",
    "RegressionProblem",
    "compile_population",
    "encode",
    "evaluate_cases",
    "evaluate_each",
    "random_population",
    "run_regression",
    "run_regressions",
    "validate",
]
