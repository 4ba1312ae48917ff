"""The compiled closed loop (emot.sim.closed_loop + emot.run.program_loop) against the Python
loop, bit for bit; the MjData layout it reads; the process-wide hooks it swaps."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest

from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population
from emot.run import program_loop as native
from emot.run.measure import Simulation, simulate
from emot.sim import closed_loop, hooks, layout
from emot.sim.model import load
from emot.sim.rollout import Recording
from emot.tasks.base import Scenario
from emot.tasks.loader import load_task
from helpers import filtered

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
    python = closed_loop.python_loop

    def spy(character, policy, rows, *args):
        seen.append(rows.size)
        return python(character, policy, rows, *args)

    monkeypatch.setattr(closed_loop, "python_loop", spy)
    return seen


@pytest.mark.parametrize("name", ["jumper", "madzia"])
@pytest.mark.parametrize(("interval", "every"), [(1, 1), (3, 4)])
def test_native_equals_the_python_loop(name, interval, every, reruns):
    character = load(name)
    programs = programs_for(character, 40, seed=5)
    recording = Recording(ALL.fields, every)
    assert closed_loop.available(character, recording)
    fast = native.rollout_programs(character, programs, 300, recording, interval, 2)
    assert reruns == []  # nothing fell back: the compiled loop did it all
    plain = native.rollout_python(character, programs, 300, recording, interval, 2)
    assert_same(fast, plain)
    assert mujoco.get_mjcb_control() is None  # the callback is removed afterwards


def test_native_equals_the_python_loop_with_filtered_motors(reruns):
    character = filtered("jumper")  # the motors carry a state of their own (act)
    programs = programs_for(character, 40, seed=6)
    fast = native.rollout_programs(character, programs, 300, ALL, 2, 2)
    assert reruns == []
    assert_same(fast, native.rollout_python(character, programs, 300, ALL, 2, 2))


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
    assert not closed_loop.available(character, recording)
    fast = native.rollout_programs(character, programs, 50, recording)
    assert_same(fast, native.rollout_python(character, programs, 50, recording))


def test_a_seeded_generation_has_the_same_fitness_on_both_paths():
    """#7: the optimized path (native loop + phenotype cache) and the plain one (Python loop,
    no cache) judge two seeded generations identically."""
    from emot.gep.algorithm import Engine, GepConfig
    from emot.run.phenotypes import Evaluator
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


@pytest.mark.parametrize("name", ["jumper", "madzia"])
def test_the_layout_finds_every_field_the_loop_reads(name):
    data = mujoco.MjData(load(name).model)
    for field in layout.POINTER_FIELDS:
        assert layout.field_pointer(data, field) == getattr(data, field).ctypes.data, field


def test_hooks_are_restored_when_rollouts_run_in_threads():
    """Two jobs of one threaded worker: the warning handler and the control callback must
    both be what they were before, whatever the interleaving."""
    import threading

    def handler(message):
        return None

    character = load("jumper")
    programs = programs_for(character, 8, seed=6)
    mujoco.set_mju_user_warning(handler)
    try:
        jobs = [threading.Thread(target=f, args=(character, programs, 60)) for f in
                (native.rollout_programs, native.rollout_python) * 3]
        for job in jobs:
            job.start()
        for job in jobs:
            job.join()
        assert mujoco.get_mju_user_warning() is handler
        assert mujoco.get_mjcb_control() is None
        with hooks.mujoco_warnings_as_data():
            assert mujoco.get_mju_user_warning() is not handler
        assert mujoco.get_mju_user_warning() is handler
    finally:
        mujoco.set_mju_user_warning(None)
