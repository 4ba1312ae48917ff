"""The runner: run folders, exact resume, determinism, the portable controller, user tasks."""

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest

from emot.errors import EmotError, UserTaskError
from emot.export import controller
from emot.gep.algorithm import GepConfig
from emot.run import config as cfg
from emot.run import runner
from emot.sim.model import from_xml
from emot.sim.plain_loop import plain_loop

TINY = cfg.RunConfig(generations=4, duration=0.5, head=5, gep=GepConfig(population_size=10))


def strip(log):
    """Log lines without what depends on the machine or on the process's phenotype cache."""
    machine = ("wall_s", "cpu_s", "simulated", "cache_hits")
    return [{k: v for k, v in line.items() if k not in machine} for line in log]


def test_run_folder(tmp_path):
    result = runner.evolve(TINY, tmp_path / "run")
    folder = tmp_path / "run"
    for name in ("config.toml", "model.xml", "log.jsonl", "checkpoint/state.npz",
                 "best.json", "trajectory.npz"):
        assert (folder / name).exists(), name
    assert [x["generation"] for x in result.log] == [1, 2, 3, 4]
    best = json.loads((folder / "best.json").read_text())
    assert best["format"] == "emot-controller/1" and best["model"] == "model.xml"
    assert [g["actuator"] for g in best["genes"]] == ["k0", "k1", "k2", "k3"]
    assert best["terminals"]["t"] == {"kind": "time"}
    assert best["terminals"]["k0"] == {"kind": "sensor", "sensor": "k0", "index": 0}
    assert set(best["functions"]) == {"add", "sub", "mul", "div", "ifneg"}
    traj = np.load(folder / "trajectory.npz")
    m = from_xml((folder / "model.xml").read_text()).model
    assert traj["qpos"].shape == (51, m.nq) and traj["xpos"].shape == (51, m.nbody, 3)
    assert traj["xquat"].shape == (51, m.nbody, 4) and traj["time"][0] == 0.0
    assert cfg.load(folder / "config.toml") == TINY


def test_config_round_trips_through_toml():
    c = cfg.replace(TINY, seed=9, gep_mutation=0.2)
    assert cfg.loads(cfg.dumps(c)) == c
    with pytest.raises(EmotError, match=r"unknown setting gep\.mutatoin"):
        cfg.loads('[gep]\nmutatoin = 0.1\n')
    with pytest.raises(EmotError, match="not valid TOML"):
        cfg.loads("generations = ")
    with pytest.raises(EmotError, match="population size"):
        cfg.loads("[gep]\npopulation_size = 1\n")


def test_resume_is_exact(tmp_path):
    straight = runner.evolve(TINY, tmp_path / "a")

    def stop_after_two(line):
        if line["generation"] == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        runner.evolve(TINY, tmp_path / "b", hooks=(stop_after_two,))
    resumed = runner.resume(tmp_path / "b")
    assert resumed.best == straight.best
    assert strip(resumed.log) == strip(straight.log)


@pytest.mark.parametrize("change", [{"threads": 1}, {"cache": False}])
def test_same_seed_same_best_with_threads_and_cache(tmp_path, change):
    a = runner.evolve(cfg.replace(TINY, threads=2), tmp_path / "a")
    b = runner.evolve(cfg.replace(TINY, **change), tmp_path / "b")
    assert a.best == b.best


def test_portable_controller_replays_the_trajectory(tmp_path):
    runner.evolve(cfg.replace(TINY, duration=1.0), tmp_path / "run")
    folder = tmp_path / "run"
    model = mujoco.MjModel.from_xml_path(str(folder / "model.xml"))  # the file only
    content = controller.read(folder / "best.json")
    ctl = controller.PortableController(content, model)
    assert content["control_interval"] == 2 and content["frame_every"] == 2  # the Jumper's
    frames = plain_loop(model, ctl.control, round(content["duration"] / content["timestep"]),
                        ("qpos",), content["frame_every"], content["control_interval"])
    assert np.array_equal(frames["qpos"], np.load(folder / "trajectory.npz")["qpos"])


def test_existing_folder_is_refused_and_kept(tmp_path):
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / "precious.txt").write_text("keep me")
    with pytest.raises(EmotError, match="already holds a run"):
        runner.evolve(TINY, folder)
    with pytest.raises(EmotError, match="not an emot run folder"):
        runner.evolve(TINY, folder, force=True)
    assert (folder / "precious.txt").read_text() == "keep me"


def test_controller_file_of_another_format(tmp_path):
    path = tmp_path / "best.json"
    path.write_text(json.dumps({"format": "emot-controller/99"}))
    with pytest.raises(EmotError, match="emot-controller/1"):
        controller.read(path)


def test_expressions_are_parsed_not_executed():
    with pytest.raises(EmotError, match="is not valid"):
        controller.parse_expression("__import__('os').system('x')", {"add"}, {"a"})
    with pytest.raises(EmotError, match=r"calls system\(\), which is not one of the functions"):
        controller.parse_expression("system(a)", {"add"}, {"a"})
    with pytest.raises(EmotError, match="not a terminal"):
        controller.parse_expression("b + 1", {"add"}, {"a"})
    f = controller.parse_expression("div(a, 2.0) - -x[1]", {"div"}, {"a", "x[1]"})
    assert f({"a": 3.0, "x[1]": 1.0}) == 2.5
    with pytest.raises(EmotError, match="not allowed"):  # a call with the wrong arity
        controller.parse_expression("div(a)", {"div"}, {"a"})


def test_one_walker_gives_the_replay_and_the_report_the_same_function():
    """The report's sympy form and the replay's closure come from the same walk: they agree
    on both sides of IfNeg (away from protected division's guard, which sympy writes as plain
    division: issue 18)."""
    import sympy as sp

    from emot.export.report import _sympy_of
    from emot.gep.primitives import BY_NAME

    text = "ifneg(a - x[1], div(a, x[1] - 2.0), a * -x[1]) + div(1.5, a)"
    names = {"ifneg", "div"}
    closure = controller.parse_expression(text, names, {"a", "x[1]"})
    symbols = {n: sp.Symbol(n, real=True) for n in ("a", "x[1]")}
    functions = {n: (lambda p: lambda *args: p.sympy(sp, *args))(BY_NAME[n]) for n in names}
    expr = _sympy_of(text, symbols, functions)
    for a, x in [(0.2, 3.0), (3.0, -1.0), (-2.5, 2.5), (1.0, 1.0), (0.7, 5.0)]:
        value = float(expr.subs({symbols["a"]: a, symbols["x[1]"]: x}))
        assert value == pytest.approx(closure({"a": a, "x[1]": x}), rel=1e-12), (a, x)


USER_TASK = '''
import numpy as np
from emot import Task
from emot.tasks import terms

def measure(trace):
    {body}

TASK = Task(name="reach", character="{character}", measure=measure, duration=0.3)
'''


def user_task(tmp_path: Path, body: str, character: str = "jumper") -> Path:
    path = tmp_path / "my_task.py"
    path.write_text(USER_TASK.format(body=body, character=character))
    return path


def test_user_task_file(tmp_path):
    path = user_task(tmp_path, 'return {"height": np.abs(trace.sensor("base_pos")[:, -1, 2])}')
    result = runner.evolve(cfg.replace(TINY, task=str(path)), tmp_path / "run")
    assert set(result.best["fitness"]["measures"]) == {"height"}


@pytest.mark.parametrize("body,message", [
    ('raise RuntimeError("oops")', "measure\\(\\) raised RuntimeError: oops"),
    ('return {"d": np.zeros(3)}', "shape \\(3,\\)"),
    ('return {"d": np.full(len(trace.status), np.nan)}', "NaN"),
])
def test_user_task_errors_name_task_and_generation(tmp_path, body, message):
    path = user_task(tmp_path, body)
    with pytest.raises((EmotError, UserTaskError), match=message) as info:
        runner.evolve(cfg.replace(TINY, task=str(path)), tmp_path / "run")
    assert "task 'reach', generation 1" in str(info.value)
    assert (tmp_path / "run" / "checkpoint" / "state.npz").exists()


def test_corrupt_checkpoint_is_refused_with_one_line(tmp_path):
    def stop(line):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        runner.evolve(TINY, tmp_path / "run", hooks=(stop,))
    state = tmp_path / "run" / "checkpoint" / "state.npz"
    state.write_bytes(state.read_bytes()[:200])  # truncated
    with pytest.raises(EmotError, match="corrupt") as info:
        runner.resume(tmp_path / "run")
    assert "\n" not in str(info.value)
    with pytest.raises(EmotError, match="not a run folder"):
        runner.resume(tmp_path)


def test_unwritable_output_folder(tmp_path):
    import os

    if os.geteuid() == 0:
        blocked = tmp_path / "file-not-folder"
        blocked.write_text("")
        target = blocked / "run"  # a path under a file cannot be created, even by root
    else:
        locked = tmp_path / "locked"
        locked.mkdir(mode=0o500)
        target = locked / "run"
    with pytest.raises(EmotError, match="cannot write"):
        runner.evolve(TINY, target)


def test_resume_works_after_fixing_the_task(tmp_path):
    broken = user_task(tmp_path, 'return {"h": 1 / 0}')
    with pytest.raises(UserTaskError, match="ZeroDivisionError"):
        runner.evolve(cfg.replace(TINY, task=str(broken)), tmp_path / "run")
    user_task(tmp_path, 'return {"h": np.abs(trace.sensor("base_pos")[:, -1, 2])}')  # fixed
    result = runner.resume(tmp_path / "run")
    assert [x["generation"] for x in result.log] == [1, 2, 3, 4]


def test_incompatible_checkpoint(tmp_path):
    def stop(line):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        runner.evolve(TINY, tmp_path / "run", hooks=(stop,))
    config = tmp_path / "run" / "config.toml"
    original = config.read_text()
    config.write_text(original.replace("head = 5", "head = 7"))
    with pytest.raises(EmotError, match=r"config\.toml changed since the run started"):
        runner.resume(tmp_path / "run")
    config.write_text(original)
    model = tmp_path / "run" / "model.xml"
    model.write_text(model.read_text().replace("<mujoco", "<mujoco ", 1))
    with pytest.raises(EmotError, match=r"model\.xml changed since the run started"):
        runner.resume(tmp_path / "run")


def test_the_report_shows_the_function_that_runs():
    """#18: the exact formula first; a shorter form only when it is the same function
    (protected division included); LaTeX names readable."""
    from emot.export.report import formulas
    from emot.gep.primitives import BY_NAME

    best = {"terminals": {"t": {}, "mid_pos[1]": {}, "a": {}},
            "functions": {n: {"definition": BY_NAME[n].definition} for n in ("div", "ifneg")},
            "genes": [{"actuator": "k0", "expression": "div(a, a)"},
                      {"actuator": "k1", "expression": "div(mid_pos[1], t - t)"},
                      {"actuator": "k2", "expression": "a * 1.0 + 0.0 + ifneg(t, a, a)"}]}
    same, protected, folded = formulas(best)
    assert same["expression"] == "div(a, a)" and same["simplified"] == "1"  # 1 also at a = 0
    # plain division would give zoo (x / 0); protected division is 1 whenever y is 0
    assert protected["simplified"] == "1"
    assert folded["simplified"] == "2.0*a"
    assert "\\mathrm{mid\\_pos}_{1}" not in same["latex"]
    long = formulas({**best, "genes": [{"actuator": "k0",
                                        "expression": "ifneg(t, div(a, mid_pos[1]), a)"}]})[0]
    assert long["simplified"] == "" or "Piecewise" in long["simplified"]
    assert "\\mathrm{mid\\_pos}_{1}" in long["latex"]
    # #14: a head-3000 gene (34,000 characters) took minutes in sympy; now text only
    huge = " + ".join(["div(a, t)"] * 500)
    (row,) = formulas({**best, "genes": [{"actuator": "k0", "expression": huge}]})
    assert row["expression"] == huge and row["simplified"] == ""
    assert row["latex"] == f"(too long to typeset: {len(huge):,} characters)"


def test_every_scenario_is_visible_in_the_result(tmp_path):
    """#18: measures per scenario beside their mean; success means success in each."""
    import dataclasses

    from emot import Scenario
    from emot.tasks.loader import load_task

    task = dataclasses.replace(load_task("jumper"), duration=0.3, scenarios=(
        Scenario(), Scenario({"target": (-1.0, 0.5, 0.005)})))
    result = runner.evolve(TINY, tmp_path / "run", task=task)
    fit = result.best["fitness"]
    assert [s["site_pos"] for s in fit["scenarios"]] == [{}, {"target": [-1.0, 0.5, 0.005]}]
    for name, mean in fit["measures"].items():
        values = [s["measures"][name] for s in fit["scenarios"]]
        assert mean == pytest.approx(np.mean(values)), name
    assert fit["success"] == all(s["success"] for s in fit["scenarios"])


def _drift_task(threshold: float):
    """A task whose fittest individual moves the base least, and whose success asks for a
    base that moved at least `threshold` m: the fittest fails it, some others pass."""
    from emot.tasks.base import Task

    def measure(trace):
        pos = trace.sensor("base_pos")
        return {"moved": np.linalg.norm(pos[:, -1, :2] - pos[:, 0, :2], axis=-1)}

    return Task(name="drift", character="jumper", measure=measure,
                success=lambda m: m["moved"] >= threshold, duration=0.5)


def test_stop_on_success_keeps_the_fittest_that_passes(tmp_path):
    from emot.tasks.base import Context

    config = cfg.replace(TINY, stop_on_success=True)
    probe = runner.build(tmp_path / "probe", config, task=_drift_task(0.0))
    ev = probe.evaluator.evaluate(probe.engine.ask(probe.engine.init(
        np.random.default_rng(config.seed))), Context(1, config.generations))
    moved = ev.measures["moved"][:, 0]
    threshold = float(np.sort(moved)[-3])  # three pass; the fittest (least moved) does not
    passing = moved >= threshold
    assert passing.sum() == 3 and not passing[np.argmin(ev.fitness)]

    result = runner.evolve(config, tmp_path / "run", task=_drift_task(threshold))
    assert [x["generation"] for x in result.log] == [1]  # stopped at the first success
    assert result.log[0]["successes"] == 3 and result.log[0]["best_success"] is True
    assert result.best["fitness"]["success"] is True
    assert result.best_fitness == pytest.approx(ev.fitness[passing].min())
    assert result.log[0]["best"] == pytest.approx(ev.fitness[passing].min())

    # without the setting the same run goes on to the end, keeping the fittest
    plain = runner.evolve(TINY, tmp_path / "plain", task=_drift_task(threshold))
    assert len(plain.log) == TINY.generations and plain.log[0]["successes"] == 3
    assert plain.log[0]["best"] == pytest.approx(ev.fitness.min())


def test_stop_on_success_must_be_a_truth_value():
    with pytest.raises(EmotError, match="stop_on_success must be true or false"):
        cfg.loads("stop_on_success = 1\n")


def _generations(config, task, tmp_path):
    """Each generation's fitness and `moved` as the run evolves them (the runner's draws:
    init, then tell after each generation, from one generator seeded with the seed)."""
    from emot.tasks.base import Context

    probe = runner.build(tmp_path / "probe", config, task=task)
    rng = np.random.default_rng(config.seed)
    state = probe.engine.init(rng)
    out = []
    for g in range(1, config.generations + 1):
        ev = probe.evaluator.evaluate(probe.engine.ask(state), Context(g, config.generations))
        out.append((ev.fitness.copy(), ev.measures["moved"][:, 0].copy()))
        state = probe.engine.tell(rng, state, ev.fitness)
    return out


def test_keep_passing_delivers_the_last_generation_that_had_a_passing_one(tmp_path, capsys):
    config = cfg.replace(TINY, generations=6)
    gens = _generations(config, _drift_task(0.0), tmp_path)
    most = [float(moved.max()) for _, moved in gens]
    # the threshold: the most any individual moved after generation `g` is below it, so
    # generation g is the last with one that passes, and the last generation has none
    g = max(i for i in range(len(most) - 1) if most[i] > max(most[i + 1:]))
    threshold = most[g]
    fitness, moved = gens[g]
    assert not moved[np.argmin(fitness)] >= threshold  # its fittest fails too

    result = runner.evolve(config, tmp_path / "run", task=_drift_task(threshold))
    assert [x["successes"] for x in result.log][g + 1:] == [0] * (len(gens) - g - 1)
    kept = result.best["kept"]
    assert kept["generation"] == g + 1 and kept["passes"] is True
    assert kept["last_fittest"]["generation"] == config.generations
    assert kept["last_fittest"]["standardized"] == pytest.approx(result.log[-1]["best"])
    assert result.best["fitness"]["success"] is True
    passing = moved >= threshold
    assert result.best_fitness == pytest.approx(fitness[passing].min())
    assert result.best["fitness"]["measures"]["moved"] >= threshold
    # trajectory.npz is the delivered one's motion
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "run" / "model.xml"))
    adr = model.sensor("base_pos").adr[0]
    pos = np.load(tmp_path / "run" / "trajectory.npz")["sensordata"][:, adr:adr + 2]
    assert np.linalg.norm(pos[-1] - pos[0]) == pytest.approx(
        result.best["fitness"]["measures"]["moved"])
    assert result.log[-1]["best_success"] is False
    from emot.commands.evolve_commands import summary

    summary(result)  # what `emot evolve` prints says so
    assert f"kept from generation {g + 1}: the fittest that passes" in capsys.readouterr().out

    # the paper's rule: the last generation's fittest, which fails
    fittest = runner.evolve(cfg.replace(config, keep_passing=False), tmp_path / "fittest",
                            task=_drift_task(threshold))
    assert fittest.best["fitness"]["success"] is False
    assert fittest.best["kept"] == {"generation": config.generations, "passes": False,
                                    "rule": runner.FITTEST}
    assert fittest.best_fitness == pytest.approx(gens[-1][0].min())
    assert strip(fittest.log) == strip(result.log)  # the same evolution either way

    # the keeper survives an interruption: resume delivers the same controller
    def stop_after(line):
        if line["generation"] == g + 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        runner.evolve(config, tmp_path / "cut", hooks=(stop_after,),
                      task=_drift_task(threshold))
    resumed = runner.resume(tmp_path / "cut", task=_drift_task(threshold))
    assert resumed.best == result.best


DRIFT_FILE = '''
import numpy as np
from emot.tasks.base import Task

def measure(trace):
    pos = trace.sensor("base_pos")
    return {{"moved": np.linalg.norm(pos[:, -1, :2] - pos[:, 0, :2], axis=-1)}}

TASK = Task(name="drift", character="jumper", measure=measure,
            success=lambda m: m["moved"] >= {threshold!r}, duration=0.5)
'''


def test_a_run_that_kept_an_earlier_controller_is_reproduced(tmp_path):
    """emot.run.verify (how cached sweep runs survive edits) re-scores the keeper too."""
    from emot.run.verify import reproduced

    config = cfg.replace(TINY, generations=6)
    most = [float(moved.max()) for _, moved in _generations(config, _drift_task(0.0),
                                                            tmp_path)]
    g = max(i for i in range(len(most) - 1) if most[i] > max(most[i + 1:]))
    task = tmp_path / "drift.py"
    task.write_text(DRIFT_FILE.format(threshold=most[g]))
    result = runner.evolve(cfg.replace(config, task=str(task)), tmp_path / "run")
    assert result.best["kept"]["generation"] == g + 1 < config.generations
    assert reproduced(tmp_path / "run") is None
    best = json.loads((tmp_path / "run" / "best.json").read_text())
    best["kept"]["generation"] = 1  # a best.json that says otherwise is not reproduced
    (tmp_path / "run" / "best.json").write_text(json.dumps(best))
    assert reproduced(tmp_path / "run") == "best.json's kept differs"
