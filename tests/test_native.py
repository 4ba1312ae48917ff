"""Controllers inside MuJoCo's threads (emot.run.native) against the Python loop, bit for bit."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest

from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population
from emot.run import native
from emot.run.evaluate import Simulation, simulate
from emot.sim.model import load
from emot.sim.rollout import Recording
from emot.tasks.base import Scenario
from emot.tasks.loader import load_task

ALL = Recording(("sensordata", "qpos", "qvel", "xpos", "xquat"), 1)


def programs_for(character, n, seed, **spec):
    spec = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), character.terminals,
                      n_genes=character.model.nu, n_constants=10, **{"head": 10, **spec})
    return compile_population(spec, random_population(np.random.default_rng(seed), spec, n))


def assert_same(a, b) -> None:
    assert np.array_equal(a.time, b.time)
    assert np.array_equal(a.status, b.status)
    assert np.array_equal(a.failed_step, b.failed_step)
    assert a.warnings == b.warnings
    assert a.data.keys() == b.data.keys()
    for name in a.data:
        assert a[name].shape == b[name].shape, name
        assert np.array_equal(a[name], b[name]), name


@pytest.fixture
def reruns(monkeypatch):
    """Simulations the native path handed back to the Python loop."""
    seen: list[int] = []
    python = native._python

    def spy(character, programs, rows, *args):
        seen.append(rows.size)
        return python(character, programs, rows, *args)

    monkeypatch.setattr(native, "_python", spy)
    return seen


@pytest.mark.parametrize("name", ["jumper", "madzia"])
@pytest.mark.parametrize(("interval", "every"), [(1, 1), (3, 4)])
def test_native_equals_the_python_loop(name, interval, every, reruns):
    character = load(name)
    programs = programs_for(character, 40, seed=5)
    recording = Recording(ALL.fields, every)
    assert native.available(character, recording)
    fast = native.rollout_programs(character, programs, 300, recording, interval, 2)
    assert reruns == []  # nothing fell back: the native loop did it all
    plain = native.rollout_python(character, programs, 300, recording, interval, 2)
    assert_same(fast, plain)
    assert mujoco.get_mjcb_control() is None  # the callback is removed afterwards


@pytest.mark.parametrize("name", ["jumper", "madzia"])
def test_failed_simulations_match_the_python_loop(name, reruns):
    character = load(name)
    programs = programs_for(character, 300, seed=11, head=20, constant_range=(-1e200, 1e200),
                            function_probability=0.8)
    fast = native.rollout_programs(character, programs, 80, ALL, 1, 2)
    plain = native.rollout_python(character, programs, 80, ALL, 1, 2)
    assert 0 < (plain.status != 0).sum() < 300  # the failure path is exercised
    assert reruns and reruns[0] >= (plain.status != 0).sum()
    assert_same(fast, plain)


def test_one_and_two_threads_agree():
    character = load("madzia")
    programs = programs_for(character, 30, seed=2)
    assert_same(native.rollout_programs(character, programs, 200, ALL, 1, 1),
                native.rollout_programs(character, programs, 200, ALL, 1, 2))


def test_scenarios_and_the_simulation_switch():
    task = load_task("jumper")
    task = dataclasses.replace(task, scenarios=(Scenario(),
                                                Scenario({"target": (-1.0, 0.5, 0.005)})))
    character = load(task.character, task.senses)
    programs = programs_for(character, 12, seed=3)
    fast = simulate(character, task, programs, Simulation(150, 1))
    plain = simulate(character, task, programs, Simulation(150, 1, native=False))
    assert_same(fast, plain)
    target = character.sensor_slice("target")
    assert not np.array_equal(fast["sensordata"][0, 0, target], fast["sensordata"][1, 0, target])


def test_other_recorded_fields_take_the_python_loop(reruns):
    character = load("jumper")
    programs = programs_for(character, 6, seed=4)
    recording = Recording(("ctrl", "qpos"), 1)
    assert not native.available(character, recording)
    fast = native.rollout_programs(character, programs, 50, recording)
    assert_same(fast, native.rollout_python(character, programs, 50, recording))


def test_a_seeded_generation_has_the_same_fitness_on_both_paths():
    """#7: the optimized path (native loop + phenotype cache) and the plain one (Python loop,
    no cache) judge two seeded generations identically."""
    from emot.gep.algorithm import Engine, GepConfig
    from emot.run.evaluate import Evaluator
    from emot.tasks.base import Context

    task = load_task("jumper")
    character = load(task.character, task.senses)
    spec = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), character.terminals, head=10,
                      n_genes=character.model.nu, n_constants=10, function_probability=0.75)
    engine = Engine(spec, GepConfig(population_size=30))
    fast = Evaluator(task, character, spec, Simulation(300, 1), use_cache=True)
    plain = Evaluator(task, character, spec, Simulation(300, 1, native=False), use_cache=False)
    rng = np.random.default_rng(8)
    state = engine.init(rng)
    for generation in (1, 2):
        population = engine.ask(state)
        a = fast.evaluate(population, Context(generation, 50))
        b = plain.evaluate(population, Context(generation, 50))
        assert np.array_equal(a.fitness, b.fitness)
        assert all(np.array_equal(a.measures[k], b.measures[k]) for k in a.measures)
        state = engine.tell(rng, state, a.fitness)
    assert a.cache_hits > 0  # the second generation reused simulations
