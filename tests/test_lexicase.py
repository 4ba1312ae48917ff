"""Epsilon-lexicase selection: the kernel against a slow, obviously correct version, its
semantics, the engine's tell, and a controller run that selects by it."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest

from emot.errors import EmotError
from emot.gep import rand, selection
from emot.gep.algorithm import RATE_FIELDS, SELECTIONS, Engine, GepConfig
from emot.gep.genome import GenomeSpec
from emot.gep.regression import RegressionProblem, run_regression
from emot.run import config as cfg
from emot.run import runner
from helpers import interrupted


def lexicase_slowly(state: np.ndarray, cases: np.ndarray, eps: np.ndarray, n: int
                    ) -> list[int]:
    """The definition, with lists: the cases shuffled (Fisher-Yates, the kernel's draws),
    the pool filtered case by case to those within eps of its best, one of it at random."""
    m, s = cases.shape
    chosen = []
    for _ in range(n):
        order = list(range(s))
        for j in range(s - 1, 0, -1):
            r = int(rand.integers(state, 0, j + 1))
            order[j], order[r] = order[r], order[j]
        pool = list(range(m))
        for c in order:
            if len(pool) == 1:
                break
            best = min(cases[i, c] for i in pool)
            pool = [i for i in pool if cases[i, c] <= best + eps[c]]
        chosen.append(pool[int(rand.integers(state, 0, len(pool)))])
    return chosen


def random_cases(rng: np.random.Generator, m: int, s: int) -> np.ndarray:
    """Scores with ties (rounded) and failed individuals (inf) on some cases."""
    cases = np.round(rng.random((m, s)) * 4, 1)
    cases[rng.random((m, s)) < 0.1] = np.inf
    return cases


@pytest.mark.parametrize("shape", [(1, 1), (2, 3), (7, 1), (30, 4), (50, 16)])
def test_the_kernel_is_the_definition(shape):
    rng = np.random.default_rng(sum(shape))
    for _ in range(5):
        cases = random_cases(rng, *shape)
        eps = selection.case_epsilon(cases)
        seed = rng.integers(2**63)
        fast = selection.lexicase_kernel(np.array([seed], np.uint64), cases, eps, 40)
        slow = lexicase_slowly(np.array([seed], np.uint64), cases, eps, 40)
        assert fast.tolist() == slow


def test_epsilon_is_the_median_absolute_deviation_of_the_finite_scores():
    cases = np.array([[0.0, np.inf], [5.0, 1.0], [3.0, 2.0], [9.0, 4.0]])
    # case 0: median 4, deviations 4 1 1 5 -> 2.5; case 1 (1, 2, 4): median 2, 1 0 2 -> 1
    assert selection.case_epsilon(cases).tolist() == [2.5, 1.0]
    assert selection.case_epsilon(np.full((3, 2), np.inf)).tolist() == [0.0, 0.0]


def test_specialists_are_chosen_and_the_dominated_never():
    """Each of two specialists is best on one case by far; a generalist is middling on
    both, one individual is worse than the generalist everywhere. Tournament on the mean
    would prefer the generalist; lexicase picks the specialists about half the time each."""
    cases = np.array([[0.0, 10.0], [10.0, 0.0], [4.0, 4.0], [6.0, 6.0]])
    picks = np.bincount(selection.lexicase(np.random.default_rng(3), cases, 4000), minlength=4)
    assert picks[2] == picks[3] == 0
    assert 1800 < picks[0] < 2200 and 1800 < picks[1] < 2200


def test_epsilon_keeps_the_near_best():
    """MAD of 0, 1, 5 is 1: within 1 of the best (0 and 1) are chosen, 5 never."""
    picks = selection.lexicase(np.random.default_rng(2), np.array([[0.0], [1.0], [5.0]]), 600)
    assert set(picks.tolist()) == {0, 1}


def test_each_case_filters_the_pool_left_by_the_cases_before():
    """Case 0 first keeps 0 and 1 (tied), then case 1 keeps 0; case 1 first keeps 2. So 1,
    best on case 0 and second on case 1, is never chosen (eps 0)."""
    cases = np.array([[0.0, 5.0], [0.0, 6.0], [9.0, 0.0]])
    picks = selection.lexicase_kernel(np.array([4], np.uint64), cases, np.zeros(2), 600)
    assert set(picks.tolist()) == {0, 2}


def test_one_case_without_slack_chooses_among_the_best_only():
    cases = np.array([[2.0], [1.0], [1.0], [3.0]])
    picks = selection.lexicase_kernel(np.array([9], np.uint64), cases, np.zeros(1), 1000)
    assert set(picks.tolist()) == {1, 2}


def test_failed_everywhere_is_never_chosen_while_one_did_not_fail():
    cases = np.array([[np.inf, np.inf], [np.inf, 3.0], [np.inf, np.inf]])
    assert set(selection.lexicase(np.random.default_rng(0), cases, 300).tolist()) == {1}
    every = selection.lexicase(np.random.default_rng(0), np.full((3, 2), np.nan), 300)
    assert set(every.tolist()) == {0, 1, 2}  # all failed: any of them


@pytest.mark.parametrize("kind, digest", [("tournament", "b3755d97068c9665"),
                                           ("roulette", "cdfee978af6e4ef9")])
def test_tournament_and_roulette_draw_as_before_lexicase(kind, digest):
    """Three tells' populations, digested, as the code before lexicase made them (computed at
    commit 191127c): the cached runs' keys still name the runs this code makes."""
    spec = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), ("a", "b", "c"), head=6,
                      n_genes=3, n_constants=4)
    engine = Engine(spec, GepConfig(population_size=20, selection=kind))
    rng = np.random.default_rng(11)
    state = engine.init(rng)
    for _ in range(3):
        state = engine.tell(rng, state, rng.random(20))
    h = hashlib.sha256()
    for f in (state.population.genes, state.population.dc, state.population.constants):
        h.update(np.ascontiguousarray(f).tobytes())
    assert h.hexdigest()[:16] == digest


def _engine(**gep) -> Engine:
    spec = GenomeSpec(head=5, n_genes=3, functions=("add", "sub", "mul"), terminals=("a", "b"),
                      n_constants=3)
    return Engine(spec, GepConfig(population_size=30, selection="lexicase", **gep))


def test_tell_s_parents_are_lexicase_s_and_its_elites_the_aggregate_s():
    """With every operator off, the next population is the aggregate's two best, then the
    individuals lexicase draws from the same stream."""
    rates = {name: 0.0 for name in RATE_FIELDS}
    engine = _engine(elites=2, **rates)
    rng = np.random.default_rng(8)
    state = engine.init(rng)
    cases = random_cases(rng, 30, 5)
    std = np.where(np.isfinite(cases), cases, 1e9).mean(axis=1)
    after = engine.tell(np.random.default_rng(1), state, std, cases=cases).population.genes
    parents = selection.lexicase(np.random.default_rng(1), cases, 28)
    elites = np.argsort(std, kind="stable")[:2]
    assert np.array_equal(after, state.population.genes[np.concatenate((elites, parents))])
    assert len(set(parents.tolist())) > 5  # many parents, not one


def test_fused_tell_equals_the_kernels_one_by_one_under_lexicase():
    engine = _engine(elites=2)
    rng = np.random.default_rng(5)
    state = engine.init(rng)
    for _ in range(4):
        cases = random_cases(rng, 30, 6)
        std = np.where(np.isfinite(cases), cases, 1e9).mean(axis=1)
        a = engine.tell(np.random.default_rng(1), state, std, cases=cases)
        b = engine.tell_stepwise(np.random.default_rng(1), state, std, cases=cases)
        for f in ("genes", "dc", "constants"):
            assert np.array_equal(getattr(a.population, f), getattr(b.population, f))
        elites = np.argsort(std, kind="stable")[:2]
        assert np.array_equal(a.population.genes[:2], state.population.genes[elites])
        state = a


def test_tell_without_the_cases_is_refused():
    engine = _engine()
    state = engine.init(np.random.default_rng(0))
    with pytest.raises(EmotError, match="lexicase selection needs each fitness case"):
        engine.tell(np.random.default_rng(0), state, np.ones(30))
    with pytest.raises(EmotError, match=r"per-case fitness has shape \(29, 2\)"):
        engine.tell(np.random.default_rng(0), state, np.ones(30), cases=np.ones((29, 2)))


def test_symbolic_regression_refuses_lexicase():
    spec = GenomeSpec(head=5, n_genes=2, functions=("add", "mul"), terminals=("x",))
    engine = Engine(spec, GepConfig(population_size=10, selection="lexicase"))
    problem = RegressionProblem(np.arange(5.0)[:, None], np.arange(5.0) ** 2)
    with pytest.raises(EmotError, match="tournament or roulette"):
        run_regression(np.random.default_rng(0), engine, problem, 2)


TWO_TARGETS = cfg.replace(cfg.RunConfig(), generations=3, duration=0.5, gep_population_size=8,
                          targets=2, keep_passing=False, gep_selection="lexicase")


def test_a_lexicase_run_is_deterministic_and_resumes_exactly(tmp_path):
    whole = tmp_path / "whole"
    runner.evolve(TWO_TARGETS, whole)
    cut = interrupted(TWO_TARGETS, tmp_path / "cut", after=1)
    runner.resume(cut)
    assert (whole / "best.json").read_text() == (cut / "best.json").read_text()
    lines = [[json.loads(x)["mean"] for x in (f / "log.jsonl").read_text().splitlines()]
             for f in (whole, cut)]
    assert lines[0] == lines[1]
    tournament = tmp_path / "tournament"
    runner.evolve(cfg.replace(TWO_TARGETS, gep_selection="tournament"), tournament)
    assert (tournament / "best.json").read_text() != (whole / "best.json").read_text()
    assert cfg.load_run(whole).gep.selection == "lexicase"


def test_one_scenario_is_refused_before_any_folder(tmp_path):
    with pytest.raises(EmotError, match="this task has one scenario: add --targets N"):
        runner.evolve(cfg.replace(TWO_TARGETS, targets=0), tmp_path / "one")
    assert not (tmp_path / "one").exists()


def test_the_cli_and_the_api_name_every_selection():
    from emot import api
    from emot.cli import build_parser

    evolve = build_parser()._subparsers._group_actions[0].choices["evolve"]
    choices = next(a.choices for a in evolve._actions if a.dest == "selection")
    assert tuple(choices) == SELECTIONS
    assert api.run_config(None, "jumper", None, selection="lexicase").gep.selection == \
        "lexicase"
