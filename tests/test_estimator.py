"""GepRegressor: scikit-learn's estimator contract, fits a polynomial with its defaults,
its formulas are the function it predicts with."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("sklearn")

import itertools

from sklearn.utils.estimator_checks import check_estimator

from emot.gep import GepRegressor

X = np.linspace(-2, 2, 21).reshape(-1, 1)
QUARTIC = (X[:, 0] ** 4 + X[:, 0] ** 3 + X[:, 0] ** 2 + X[:, 0])  # Ferreira's SR function


def test_passes_scikit_learns_estimator_checks() -> None:
    results = check_estimator(GepRegressor(generations=10, population_size=20), on_fail=None)
    failed = [(r["check_name"], str(r["exception"])[:200]) for r in results
              if r["status"] == "failed"]
    assert len(results) > 40 and failed == []


def test_defaults_fit_ferreiras_polynomial() -> None:
    model = GepRegressor(random_state=3).fit(X, QUARTIC)
    assert model.score(X, QUARTIC) > 0.9999
    assert model.loss_ < 1e-4


def test_same_random_state_same_result() -> None:
    a = GepRegressor(generations=30, random_state=7).fit(X, QUARTIC)
    b = GepRegressor(generations=30, random_state=7).fit(X, QUARTIC)
    c = GepRegressor(generations=30, random_state=8).fit(X, QUARTIC)
    assert a.expression() == b.expression()
    assert np.array_equal(a.predict(X), b.predict(X))
    assert [e.equation for e in a.equations_] != [e.equation for e in c.equations_]


def test_equations_trade_length_for_error_and_end_at_the_best() -> None:
    model = GepRegressor(generations=50, random_state=1).fit(X, QUARTIC)
    sizes = [e.complexity for e in model.equations_]
    losses = [e.loss for e in model.equations_]
    assert sizes == sorted(set(sizes))
    assert all(a > b for a, b in itertools.pairwise(losses))
    assert losses[-1] == model.loss_


def test_sympy_is_the_function_it_predicts_with() -> None:
    import sympy as sp

    rng = np.random.default_rng(0)
    data = rng.uniform(-3, 3, (30, 2))
    y = data[:, 0] / (data[:, 1] + 0.5) + data[:, 0]
    model = GepRegressor(generations=40, random_state=2).fit(data, y)
    x0, x1 = sp.symbols("x0 x1", real=True)
    f = sp.lambdify((x0, x1), model.sympy(exact=True), "numpy")  # the guards included
    got = np.broadcast_to(f(data[:, 0], data[:, 1]), (30,))
    np.testing.assert_allclose(got, model.predict(data), rtol=1e-9, atol=1e-9)
    assert model.sympy(exact=False).free_symbols <= {x0, x1}
    assert model.latex().strip()
    assert "x_{0}" in model.latex()


def test_bad_input_is_one_clear_error() -> None:
    from emot.errors import EmotError

    with pytest.raises(EmotError, match="linking function"):
        GepRegressor(link="neg").fit(X, QUARTIC)
    with pytest.raises(ValueError):
        GepRegressor().fit(X, QUARTIC[:-1])
