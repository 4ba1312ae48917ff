"""Fitness transforms, selection, the init/ask/tell loop and symbolic regression."""

import numpy as np
import pytest

from emot.gep.algorithm import Engine, GepConfig
from emot.gep.fitness import adjusted, ferreira_fitness, normalized
from emot.gep.genome import GenomeSpec
from emot.gep.regression import RegressionProblem, run_regression, run_regressions
from emot.gep.selection import roulette, tournament

SR = np.loadtxt(__import__("pathlib").Path(__file__).parent / "data" / "ferreira2001-sr.csv",
                delimiter=",", skiprows=1)


def test_fitness_transforms_are_the_emot_formulas():
    std = np.array([0.0, 1.0, 3.0, np.inf, np.nan])
    adj = adjusted(std)
    assert np.allclose(adj, [1.0, 0.5, 0.25, 0.0, 0.0])
    norm = normalized(adj)
    assert norm.sum() == pytest.approx(1.0)
    assert np.allclose(norm, adj / 1.75)
    assert np.allclose(normalized(np.zeros(4)), 0.25)


def test_ferreira_fitness_absolute_and_relative():
    target = np.array([10.0, 20.0, 30.0])
    pred = np.array([[10.0, 20.005, 30.0], [15.0, 200.0, np.nan]])
    f = ferreira_fitness(pred, target, 100.0, 0.01)
    assert f[0] == 300.0  # error 0.005 <= precision counts as exact
    assert f[1] == 95.0  # 100-5; 180 > range adds 0; NaN adds 0
    rel = ferreira_fitness(np.array([[11.0, 20.0, 30.0]]), target, 20.0, 0.0, relative=True)
    assert rel[0] == pytest.approx(10.0 + 20 + 20)  # 10 % error on the first case


def test_tournament_picks_the_best_of_the_contestants():
    rng = np.random.default_rng(0)
    w = np.array([0.1, 0.5, 0.2, 0.2])
    winners = tournament(rng, w, 1000, 4)
    assert np.bincount(winners, minlength=4)[1] > 600
    assert (tournament(rng, w, 50, 1) >= 0).all()
    with pytest.raises(ValueError, match="tournament size"):
        tournament(rng, w, 5, 5)


def test_roulette_is_proportional():
    rng = np.random.default_rng(0)
    counts = np.bincount(roulette(rng, np.array([1.0, 3.0, 0.0]), 40000), minlength=3)
    assert counts[2] == 0
    assert counts[1] / counts[0] == pytest.approx(3.0, rel=0.05)


def sr_engine(**overrides):
    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a",), head=6, n_genes=3)
    config = dict(population_size=30, selection="roulette", mutation=0.051,
                  transposition_lengths=(1, 2, 3), gene_transposition=0.1)
    config.update(overrides)
    return Engine(spec, GepConfig(**config))


def test_elitism_keeps_the_best_unchanged():
    engine = sr_engine()
    rng = np.random.default_rng(3)
    state = engine.init(rng)
    std = rng.random(30)
    best = int(np.argmin(std))
    nxt = engine.tell(rng, state, std)
    assert np.array_equal(nxt.population.genes[0], state.population.genes[best])
    assert nxt.generation == 1


def test_same_seed_same_populations():
    engine = sr_engine()
    problem = RegressionProblem(SR[:, :1], SR[:, 1])
    a = run_regression(np.random.default_rng(7), engine, problem, 20, stop_on_success=False)
    b = run_regression(np.random.default_rng(7), engine, problem, 20, stop_on_success=False)
    assert a.best_per_generation == b.best_per_generation
    assert np.array_equal(a.best.genes, b.best.genes)


def test_ferreira_sr_mostly_succeeds():
    """Ferreira 2001, Table 2, SR: 1.00 over 100 runs; 20 runs here (the full one: benchmarks/)."""
    engine = sr_engine()
    problem = RegressionProblem(SR[:, :1], SR[:, 1], selection_range=100, precision=0.01)
    seeds = np.random.SeedSequence(2001).spawn(20)
    runs = [run_regression(np.random.default_rng(s), engine, problem, 50) for s in seeds]
    assert sum(r.success_generation is not None for r in runs) >= 18


def test_config_rejects_out_of_range_values():
    with pytest.raises(ValueError, match="population size"):
        GepConfig(population_size=1)
    with pytest.raises(ValueError, match="outside"):
        GepConfig(mutation=1.5)
    with pytest.raises(ValueError, match="tournament size"):
        GepConfig(population_size=4, tournament_size=6)
    with pytest.raises(ValueError, match="unknown function"):
        GenomeSpec(("add", "pow"), ("a",), head=3)
    with pytest.raises(ValueError, match="head length"):
        GenomeSpec(("add",), ("a",), head=0)


def test_wrong_fitness_shape_is_refused():
    engine = sr_engine()
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="shape"):
        engine.tell(rng, engine.init(rng), np.zeros(29))


def test_fused_regression_fitness_equals_the_stepwise_path():
    from emot.gep.genome import random_population
    from emot.gep.regression import raw_fitness, raw_fitness_stepwise

    for constants, link in ((0, "add"), (5, "mul")):
        spec = GenomeSpec(("add", "sub", "mul", "div", "sqrt", "ifneg"), ("a",), head=5,
                          n_genes=3, n_constants=constants)
        engine = Engine(spec, GepConfig(population_size=50))
        pop = random_population(np.random.default_rng(constants), spec, 50)
        problem = RegressionProblem(SR[:, :1], SR[:, 1], link=link)
        assert np.array_equal(raw_fitness(engine, pop, problem),
                              raw_fitness_stepwise(engine, pop, problem))


@pytest.mark.parametrize("selection_kind", ["roulette", "tournament"])
def test_fused_tell_equals_the_kernels_one_by_one(selection_kind):
    engine = sr_engine(selection=selection_kind, elites=2)
    rng = np.random.default_rng(5)
    state = engine.init(rng)
    for _ in range(5):
        std = rng.random(30) * 10
        a = engine.tell(np.random.default_rng(1), state, std)
        b = engine.tell_stepwise(np.random.default_rng(1), state, std)
        for f in ("genes", "dc", "constants"):
            assert np.array_equal(getattr(a.population, f), getattr(b.population, f))
        state = a


@pytest.mark.parametrize("selection_kind", ["roulette", "tournament"])
@pytest.mark.parametrize("constants", [0, 4])
@pytest.mark.parametrize("stop", [True, False])
def test_a_whole_compiled_run_equals_the_stepwise_run(selection_kind, constants, stop):
    """run_regression (one compiled call per run) against one Python step per generation:
    every generation's best, the best individual, the success generation, the counts and
    the caller's Generator afterwards."""
    from emot.gep.regression import run_regression_stepwise

    spec = GenomeSpec(("add", "sub", "mul", "div"), ("a",), head=6, n_genes=3,
                      n_constants=constants)
    engine = Engine(spec, GepConfig(population_size=30, selection=selection_kind,
                                    mutation=0.051, elites=2))
    problem = RegressionProblem(SR[:, :1], SR[:, 1], relative=constants > 0)
    for seed in range(4):
        r1, r2 = np.random.default_rng(seed), np.random.default_rng(seed)
        a = run_regression(r1, engine, problem, 25, stop_on_success=stop)
        b = run_regression_stepwise(r2, engine, problem, 25, stop_on_success=stop)
        assert a.best_per_generation == b.best_per_generation
        assert (a.success_generation, a.generations, a.evaluations, a.best_fitness) == (
            b.success_generation, b.generations, b.evaluations, b.best_fitness)
        for x, y in zip((a.best.genes, a.best.dc, a.best.constants),
                        (b.best.genes, b.best.dc, b.best.constants), strict=True):
            assert np.array_equal(x, y)
        assert r1.bit_generator.state == r2.bit_generator.state


RECORDED_SEED5 = {"success": 15, "first8": [78.751623, 95.675536, 95.675536, 97.175795,
                                             239.289604, 247.50008, 247.50008, 276.35308]}


def test_regression_results_are_the_ones_before_the_compiled_run():
    """Recorded with the stepwise loop before run_regression became one compiled call
    (the engine's draws unchanged): SR, seed 5, roulette, every generation run."""
    engine = sr_engine()
    problem = RegressionProblem(SR[:, :1], SR[:, 1])
    r = run_regression(np.random.default_rng(5), engine, problem, 30, stop_on_success=False)
    assert r.success_generation == RECORDED_SEED5["success"]
    assert [round(v, 6) for v in r.best_per_generation[:8]] == RECORDED_SEED5["first8"]


def test_runs_on_threads_are_the_runs_one_by_one():
    """run_regressions on 3 threads: each run exactly as run_regression on its own seed."""
    engine = sr_engine()
    problem = RegressionProblem(SR[:, :1], SR[:, 1])
    seeds = np.random.SeedSequence(11).spawn(7)
    alone = [run_regression(np.random.default_rng(s), engine, problem, 25, False)
             for s in seeds]
    for threaded in (run_regressions(seeds, engine, problem, 25, False, threads=3),
                     run_regressions(seeds, engine, problem, 25, False, threads=1)):
        for a, b in zip(alone, threaded, strict=True):
            assert a.best_per_generation == b.best_per_generation
            assert np.array_equal(a.best.genes, b.best.genes)
            assert a.success_generation == b.success_generation
