"""experiments/generalize's variant models and probe: what their RESULTS claims rest on."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from emot.export import controller
from emot.gep import formula
from emot.run import config as cfg
from emot.run import runner

HERE = Path(__file__).resolve().parents[1] / "experiments" / "generalize"
sys.path.insert(0, str(HERE))  # the experiment's scripts import each other by name

import gate_probe  # noqa: E402
import generalize as driver  # noqa: E402
import pinned_bearing  # noqa: E402

PACKAGED = Path(__file__).resolve().parents[1] / "src" / "emot" / "characters" / "jumper.xml"


def _steps(model: mujoco.MjModel, target: tuple[float, float, float], controls: np.ndarray
           ) -> tuple[np.ndarray, mujoco.MjData]:
    model.site_pos[model.site("target").id] = target
    data = mujoco.MjData(model)
    qpos = []
    for u in controls:
        data.ctrl[:] = u
        mujoco.mj_step(model, data)
        qpos.append(data.qpos.copy())
    return np.array(qpos), data


def test_the_distance_sense_adds_no_force_and_is_the_distance() -> None:
    """jumper_distance.xml moves as the packaged Jumper, bit for bit, and its `distance`
    sensor is the distance from the base's underside to the target marker."""
    _distance_sense_is_force_free(PACKAGED, HERE / "variants" / "jumper_distance.xml", seed=3)


def _distance_sense_is_force_free(reference: Path, variant_path: Path, seed: int) -> None:
    """`variant_path` moves as `reference`, bit for bit, under random commands at two targets,
    and its `distance` sensor is the distance from its site base_bottom to the target."""
    base = mujoco.MjModel.from_xml_path(str(reference))
    variant = mujoco.MjModel.from_xml_path(str(variant_path))
    controls = np.random.default_rng(seed).uniform(-12, 12, (400, base.nu))
    for target in ((1.6, 0.0, 0.005), (-1.0, 1.2, 0.005)):
        a, _ = _steps(base, target, controls)
        b, data = _steps(variant, target, controls)
        assert np.array_equal(a, b)
        mujoco.mj_forward(variant, data)
        gap = data.site_xpos[variant.site("base_bottom").id] - np.array(target)
        assert np.isclose(data.sensor("distance").data[0], np.linalg.norm(gap), atol=1e-12)
        assert data.sensor("distance").data[0] > 0.5  # the lamp did not end on the target


def test_the_invariant_sense_adds_no_force_and_is_the_velocity_seen_from_the_bearing(
        ) -> None:
    """jumper_invariant.xml moves as the packaged Jumper, bit for bit, and its `base_vel_b`
    is the base's world velocity turned into the bearing's frame, however the base moves,
    tilts and the bearing turns (not framelinvel's velocity relative to the bearing: 0)."""
    packaged = mujoco.MjModel.from_xml_path(str(PACKAGED))
    variant = mujoco.MjModel.from_xml_path(str(HERE / "variants" / "jumper_invariant.xml"))
    controls = np.random.default_rng(3).uniform(-12, 12, (400, packaged.nu))
    a, _ = _steps(packaged, (-1.0, 1.2, 0.005), controls)
    b, data = _steps(variant, (-1.0, 1.2, 0.005), controls)
    assert np.array_equal(a, b)
    rng = np.random.default_rng(4)
    for _ in range(5):
        data.qpos[7] = rng.uniform(-3, 3)  # the bearing's angle
        data.qvel[:] = rng.uniform(-1, 1, variant.nv)
        mujoco.mj_forward(variant, data)
        turn = data.xmat[variant.body("bearing").id].reshape(3, 3)
        seen = turn.T @ data.sensor("base_vel").data
        assert np.linalg.norm(seen) > 0.1
        assert np.allclose(data.sensor("base_vel_b").data, seen, atol=1e-12)


def test_the_metronome_adds_only_a_sense() -> None:
    """jumper_round_distance_filter_clock.xml moves the lamp as its filtered model does, bit
    for bit under random commands, and its `clock` sense is -cos(4 pi t) (clock_check.py)."""
    import clock_check

    assert clock_check.stray(seconds=5.0, seed=1) < 0.1  # a wrong period or a still clock: ~2


def test_the_pinned_bearing_is_every_individuals_first_gene(tmp_path: Path) -> None:
    """pinned_bearing.PinnedEngine: after init and after every tell, gene 0 of every
    individual is the pointing law and the other genes are the engine's own."""
    run = runner.build(tmp_path / "run", cfg.replace(cfg.RunConfig(), targets=4,
                                                     gep_population_size=12))
    spec = run.engine.spec
    texts = {"proportional": "target[1] * 2.0", "turn": "ifneg(target[0] + 0.25, 6.0, "
             "target[1] * 2.0)"}
    for law, text in texts.items():
        pinned = pinned_bearing.PinnedEngine(run.engine, 2.0, law)
        rng, again = np.random.default_rng(5), np.random.default_rng(5)
        state = pinned.init(rng)
        plain = run.engine.init(again)
        assert np.array_equal(state.population.genes[:, 1:], plain.population.genes[:, 1:])
        for k in range(3):
            fitness = np.random.default_rng(100 + k).random(12)
            expected = run.engine.tell(again, state, fitness)
            state = pinned.tell(rng, state, fitness)
            pop = state.population
            assert np.array_equal(pop.genes[:, 1:], expected.population.genes[:, 1:])
            assert np.array_equal(pop.constants[:, 1:], expected.population.constants[:, 1:])
            for i in range(pop.size):
                assert formula.gene_text(spec, pop.genes[i, 0], pop.dc[i, 0],
                                         pop.constants[i, 0]) == text


def test_the_arrival_gate_holds_every_leg_gene_and_leaves_the_command_free(
        tmp_path: Path) -> None:
    """pinned_bearing.gating (--gate): after init and after every tell, every gene but the
    bearing's reads `ifneg(distance - r, 0, command)`, whether the command is a formula or
    a lone constant, and the command is the engine's own (position 3 on); a run's best.json
    carries the gate, so the portable controller commands 0 within r and the command
    outside."""
    task = HERE / "variants" / "jumper_round_head_distance.py"
    from emot.run import trust

    trust.remember(task)
    config = cfg.replace(cfg.RunConfig(task=str(task)), targets=2, gep_population_size=40)
    run = runner.build(tmp_path / "run", config)
    spec, lone = run.engine.spec, 0
    gated = pinned_bearing.PinnedEngine(run.engine, 10.0, "turn", gate=0.04)
    rng, again = np.random.default_rng(5), np.random.default_rng(5)
    state, plain = gated.init(rng), run.engine.init(again)
    for k in range(4):
        pop = state.population
        assert np.array_equal(pop.genes[:, 1:, 6:], plain.population.genes[:, 1:, 6:])
        assert np.array_equal(pop.genes[:, 1:, 3], plain.population.genes[:, 1:, 3])
        for i in range(pop.size):
            for g in range(1, spec.n_genes):
                text = formula.gene_text(spec, pop.genes[i, g], pop.dc[i, g],
                                         pop.constants[i, g])
                assert text.startswith("ifneg(distance - 0.04, 0.0, "), text
                lone += pop.genes[i, g, 3] == spec.constant_symbol
        fitness = np.random.default_rng(100 + k).random(pop.size)
        plain = run.engine.tell(again, state, fitness)
        state = gated.tell(rng, state, fitness)
    assert lone > 0  # the case whose `?` order differs was met

    tiny = cfg.replace(config, gep_population_size=6, generations=1, duration=0.2, seed=3)
    summary = pinned_bearing.run_one(tiny, str(tmp_path), 10.0, "turn", gate=0.04)
    assert summary["key"].startswith("pinned-turn+10-gate0.04-") and summary["gate"] == 0.04
    content = controller.read(tmp_path / "runs" / summary["key"] / "best.json")
    functions, terminals = set(spec.functions), set(spec.terminals)
    near, far = ({name: 0.5 for name in terminals} | {"distance": d} for d in (0.03, 0.5))
    for gene in content["genes"][1:]:
        text = gene["expression"]
        head, command = text.split(", ", 2)[:2], text.split(", ", 2)[2][:-1]
        assert head == ["ifneg(distance - 0.04", "0"] or head == [
            "ifneg(distance - 0.04", "0.0"], text
        expr = controller.parse_expression(text, functions, terminals)
        assert expr(near) == 0.0
        assert expr(far) == controller.parse_expression(command, functions, terminals)(far)


ALWAYS_PASSES = """
import numpy as np
from emot.tasks import jumper
from emot.tasks.base import Task

TASK = Task(name="jumper", character={character!r}, measure=jumper.measure,
            score=jumper.score, success=lambda m: np.ones(np.shape(m["distance"]), bool),
            senses=("k1", "k2", "k3", "base_vel_b", "target", "distance"), frame_every=2,
            control_interval=2, quality=jumper.QUALITY)
"""


def test_restarts_run_a_seed_again_until_an_attempt_passes(tmp_path: Path) -> None:
    """pinned_bearing --attempts K: a seed's attempts run seeds s, s + 1000, ... until one
    passes its training targets (here: a task that never passes in 0.2 s runs all K, the
    fittest delivered; one that always passes stops at the first), each attempt cached as a
    run of its own, the CPU counted over the attempts up to the delivered one; at two
    workers (a later attempt taken early) the report is the same."""
    import argparse
    import itertools

    from emot.run import trust

    passes = tmp_path / "passes.py"
    passes.write_text(ALWAYS_PASSES.format(
        character=str(HERE / "variants" / "jumper_round_distance.xml")))
    never = HERE / "variants" / "jumper_round_head_distance.py"
    got = {}
    for (task, ran_expected), workers in itertools.product(((never, 3), (passes, 1)), (1, 2)):
        a = argparse.Namespace(gain=10.0, law="turn", gate=0.04, workers=workers,
                               report=False, attempts=3)
        trust.remember(task)
        tiny = cfg.replace(cfg.RunConfig(task=str(task)), targets=2, gep_population_size=6,
                           generations=1, duration=0.2, seed=3, head=15)
        root = tmp_path / f"{task.stem}-{workers}"  # two workers: attempts taken early
        (summary, ran, cpu_s), = pinned_bearing.summaries(a, root, [tiny])
        got.setdefault(task, []).append((summary, ran, cpu_s))
        assert ran == ran_expected
        seeds = [3 + 1000 * k for k in range(ran)]
        names = [pinned_bearing.name(cfg.replace(tiny, seed=s), 10.0, "turn", 0.04)
                 for s in seeds]
        cached = [json.loads((root / "results" / f"{n}.json").read_text()) for n in names]
        assert [c["config"]["seed"] for c in cached] == seeds
        assert cpu_s == sum(c["cpu_s"] for c in cached)
        assert summary == pinned_bearing.delivered(cached)
        assert summary["final"]["success"] == (task == passes)
    for (one, two) in got.values():  # the same report at any worker count (not the CPU)
        assert one[0]["final"] == two[0]["final"] and one[1] == two[1]
    none_pass = [{"final": {"success": False, "adjusted": x}} for x in (0.2, 0.5, 0.4)]
    assert pinned_bearing.delivered(none_pass) is none_pass[1]  # the fittest
    first_pass = [{"final": {"success": False, "adjusted": 0.9}},
                  {"final": {"success": True, "adjusted": 0.3}},
                  {"final": {"success": True, "adjusted": 0.6}}]
    assert pinned_bearing.delivered(first_pass) is first_pass[1]


def test_the_gate_zeroes_every_command_within_its_radius() -> None:
    """gate_probe.gated: the run's formulas behind `ifneg(|target|^2 - r^2, 0, ...)`,
    which the portable controller (best.json's text) reads; radius 0 leaves them as is."""
    content = {"genes": [{"actuator": "k0", "expression": "t + 2"},
                         {"actuator": "k1", "expression": "-3.5"}]}
    assert gate_probe.gated(content, 0.0) is content
    terminals = {"t", "target[0]", "target[1]"}
    gated = gate_probe.gated(content, 0.1)["genes"]
    for gene, outside in zip(gated, (3.0, -3.5), strict=True):
        expr = controller.parse_expression(gene["expression"], {"ifneg"}, terminals)
        assert expr({"t": 1.0, "target[0]": 0.06, "target[1]": -0.07}) == 0.0  # 0.092 m
        assert expr({"t": 1.0, "target[0]": 0.08, "target[1]": -0.07}) == outside  # 0.106


def test_seed_lists() -> None:
    assert driver.seeds("1-10") == list(range(1, 11))
    assert driver.seeds("3,10") == [3, 10]
    assert driver.seeds("1-3,7") == [1, 2, 3, 7]


def test_the_pointing_law_points_within_its_friction_band() -> None:
    """pointing_probe.py: the bearing at gain 2 stops with the target centimetres to the side
    (a command under 1/3 rad/s does not beat the gears' friction), at gain 10 within 1 cm,
    and the probe's law is pinned_bearing's (behind: TURN, else gain * target[1])."""
    import pointing_probe

    point = np.array([1.0, 0.5, 0.005])
    side2, _, _ = pointing_probe.miss("turn", 2.0, point)
    side10, angle10, speed10 = pointing_probe.miss("turn", 10.0, point)
    assert 0.03 < abs(side2) < 1 / 6
    assert abs(side10) < 0.01 and abs(angle10) < 0.5 and speed10 < 0.05
    assert pointing_probe.command("turn", 10.0, np.array([-1.0, 0.2, 0])) == pinned_bearing.TURN
    assert pointing_probe.command("turn", 10.0, np.array([-0.1, 0.2, 0])) == 2.0  # overshoot
    assert pointing_probe.command("turn", 10.0, np.array([1.0, 0.2, 0])) == 2.0


def test_the_transfer_rewrites_whole_terminal_names_only() -> None:
    """transfer_probe.py: world-frame terminals become their bearing-frame meaning, and no
    other name (k0 inside k01, a terminal inside a longer one) is touched."""
    import transfer_probe

    table = {**transfer_probe.translation(1.6), **transfer_probe.SAGITTAL}
    text = "div(base_pos[0], k0) + base_vel[1] * target[1] - k01 + base_pos[2] * target[0]"
    assert transfer_probe.translate(text, table) == (
        "div((1.6 - target[0]), 0.0) + 0.0 * 0.0 - k01 + base_pos[2] * target[0]")
    assert transfer_probe.translate("base_vel[0] - base_pos[1]",
                                    transfer_probe.translation(1.6)) == (
        "base_vel_b[0] - (-target[1])")


def test_the_round_base_changes_only_the_base() -> None:
    """jumper_round.xml is jumper_invariant.xml with the base a disc of the square's radius,
    thickness and mass: the same bodies, joints, motors and sensors."""
    square = mujoco.MjModel.from_xml_path(str(HERE / "variants" / "jumper_invariant.xml"))
    disc = mujoco.MjModel.from_xml_path(str(HERE / "variants" / "jumper_round.xml"))
    for field in ("nbody", "njnt", "nu", "nsensor", "ngeom", "nsensordata"):
        assert getattr(square, field) == getattr(disc, field)
    assert np.array_equal(square.body_mass, disc.body_mass)
    base = disc.geom("base")
    assert base.type[0] == mujoco.mjtGeom.mjGEOM_CYLINDER
    assert np.allclose(base.size[:2], [0.2, 0.03])
    assert square.geom("base").type[0] == mujoco.mjtGeom.mjGEOM_BOX
    others = [g for g in range(disc.ngeom) if g != base.id]
    assert np.array_equal(square.geom_size[others], disc.geom_size[others])


def test_the_hand_hop_reaches_a_target_on_the_round_base_and_falls_on_the_square() -> None:
    """hand_hop.py's claim on one held-out target (1.35, -0.24): on the disc the hand-written
    hop ends within 5 %, upright and still (animator-grade); on the square base it falls."""
    import hand_hop

    point = np.array([1.35, -0.24, 0.005])
    passed, disc = hand_hop.judge(hand_hop.built("round"), hand_hop.Hop(), point)
    assert passed and disc["distance"] <= 0.05 and disc["tilt"] < 1.0
    _, square = hand_hop.judge(hand_hop.built("square"), hand_hop.Hop(), point)
    assert square["tilt"] > 90 and square["distance"] > 0.5


def test_a_pinned_run_with_a_gain_outside_the_constant_range_loads(tmp_path: Path) -> None:
    """pinned_bearing.load reads back a pinned run whose bearing gain (10) lies outside Table
    2's constant range, which generalize.load refuses, and its best's bearing is the law."""

    from emot.errors import EmotError
    from emot.run import generalize

    config = cfg.replace(cfg.RunConfig(), targets=2, gep_population_size=6, generations=1,
                         duration=0.2, seed=3)
    summary = pinned_bearing.run_one(config, str(tmp_path), 10.0, "turn")
    folder = tmp_path / "runs" / summary["key"]
    with pytest.raises(EmotError, match="outside the range"):
        generalize.load(folder)
    run, best = pinned_bearing.load(folder)
    text = formula.gene_text(run.engine.spec, best.genes[0, 0], best.dc[0, 0],
                             best.constants[0, 0])
    assert text == "ifneg(target[0] + 0.25, 6.0, target[1] * 10.0)"


@pytest.mark.parametrize("gate", [0.0, 0.04])
def test_a_pinned_run_cut_short_goes_on_exactly(tmp_path: Path, gate: float) -> None:
    """pinned_bearing.run_one started again on a run stopped after its first generation
    carries it on from the checkpoint to the very run an uncut one evolves (with the
    arrival gate too, on a task that senses `distance`)."""

    class Cut(Exception):
        pass

    def cut(line: dict) -> None:
        if line["generation"] == 1:
            raise Cut

    task = "jumper"
    if gate:
        from emot.run import trust

        task = str(HERE / "variants" / "jumper_round_head_distance.py")
        trust.remember(Path(task))
    config = cfg.replace(cfg.RunConfig(task=task), targets=2, gep_population_size=6,
                         generations=3, duration=0.2, seed=3)
    whole = pinned_bearing.run_one(config, str(tmp_path / "whole"), 10.0, "turn", gate=gate)
    with pytest.raises(Cut):
        pinned_bearing.run_one(config, str(tmp_path / "cut"), 10.0, "turn", hooks=(cut,),
                               gate=gate)
    folder = tmp_path / "cut" / "runs" / whole["key"]
    assert (folder / "checkpoint").exists() and not (folder / "best.json").exists()
    again = pinned_bearing.run_one(config, str(tmp_path / "cut"), 10.0, "turn", gate=gate)
    assert len(again["generations"]["best"]) == 3
    # not "simulated": the evaluation cache begins empty on resume, so it simulates more
    for field in ("final", "generations", "best_measures"):
        if field == "generations":
            again[field].pop("cpu_s"), whole[field].pop("cpu_s")
        assert again[field] == whole[field], field
    same = tmp_path / "whole" / "runs" / whole["key"] / "best.json"
    assert (folder / "best.json").read_bytes() == same.read_bytes()
    legs = [g["expression"] for g in controller.read(folder / "best.json")["genes"][1:]]
    assert all(e.startswith("ifneg(distance - 0.04, 0") for e in legs) == bool(gate)


def test_the_formula_hop_branches_as_its_docstring_says() -> None:
    """formula_hop.py's knee formula, read as the portable controller reads it (the four
    functions only): push when flat, ahead and the knee near 0; knee back toward 0 first;
    retract once the base pitches forward; wait while the target is off to the side; stand
    on arrival."""
    import formula_hop
    import hand_hop

    p = {"A": 7.0, "B": 1.5, "PITCH": 0.04, "RETURN": 4.0, "RETRACT": 9.0, "STOP": 0.05}
    run = hand_hop.built("round")
    content = formula_hop.content(run, formula_hop.knee(p))
    knee = controller.parse_expression(content["genes"][1]["expression"],
                                       set(content["functions"]), set(content["terminals"]))

    def at(x: float, y: float, z: float, k1: float) -> float:
        return knee({**dict.fromkeys(content["terminals"], 0.0), "target[0]": x,
                     "target[1]": y, "target[2]": z, "k1": k1})

    assert at(1.0, 0.0, -0.07, 0.0) == 7.0 + 1.5 * 1.0  # flat, ahead: push
    assert at(1.0, 0.0, -0.07, -0.3) == -4.0 * -0.3  # the knee back toward 0 first
    assert at(1.0, 0.0, 0.2, 0.5) == -9.0  # pitched forward: retract
    assert at(1.0, 0.3, -0.07, 0.2) == -5.0 * 0.2  # off to the side: wait for the bearing
    assert at(0.02, 0.0, -0.07, 0.2) == -5.0 * 0.2  # arrived: stand
    assert set(content["functions"]) == {"add", "sub", "mul", "ifneg"}
    controller.PortableController(content, mujoco.MjModel.from_xml_string(run.character.xml))


def test_the_clock_hop_branches_as_its_docstring_says() -> None:
    """clock_hop.py's formulas, read as the portable controller reads them (sin among the
    functions, `t` a terminal): push over the first `share` of each cycle while flat and
    ahead (hand_hop's tests, band and max included), at the clipped amplitude; retract
    outside that window or while not flat; back to 0 off to the side and on arrival; the
    bearing turns only while flat."""
    import math

    import clock_hop
    import hand_hop

    run = hand_hop.built("round")
    names = set(controller.terminals(run.character))
    functions = {"add", "sub", "mul", "ifneg", "sin"}

    def parsed(flat: float):
        hop = hand_hop.Hop(flat=flat)
        return [controller.parse_expression(f, functions, names)
                for f in clock_hop.formulas(hop, 0.3)]

    bearing, knee = parsed(0.05)
    narrow = parsed(0.03)[1]

    def at(f, x: float, y: float, z: float = -0.07, k1: float = 0.0, t: float = 0.09
           ) -> float:
        return f({**dict.fromkeys(names, 0.0), "target[0]": x, "target[1]": y,
                  "target[2]": z, "k1": k1, "t": t})

    assert at(knee, 1.0, 0.0) == 11.5  # 6 + 1 / 0.045 clipped
    assert math.isclose(at(knee, 0.1, 0.0), 6 + 0.1 / 0.045)
    assert at(knee, 0.05, 0.0) == 7.5  # clipped from below
    for t, inside in ((0.005, True), (0.175, True), (0.185, False), (0.595, False),
                      (0.605, True)):  # the first 30 % of each 0.6 s cycle
        assert at(knee, 1.0, 0.0, t=t) == (11.5 if inside else -11.5), t
    assert at(knee, 1.0, 0.0, z=-0.03) == 11.5  # 4 cm up: flat within a 5 cm band
    assert at(narrow, 1.0, 0.0, z=-0.03) == -11.5  # ... not within 3 cm: retract
    assert at(knee, 1.0, 0.045) == 11.5  # ahead: sideways under 5 % of 1 m
    assert at(knee, 0.5, 0.035) == 11.5  # ... or under 4 cm
    assert at(knee, 0.5, 0.045, k1=0.2) == -5.0 * 0.2  # off to the side: back to 0
    assert at(knee, 0.02, 0.0, k1=0.2) == -5.0 * 0.2  # arrived: stand
    assert at(bearing, 1.0, 0.3) == 10.0 * 0.3  # flat: the pinned turn law
    assert at(bearing, -1.0, 0.3) == 6.0  # behind: turn
    assert at(bearing, 1.0, 0.3, z=0.0) == 0.0  # pitched: hold
    content = clock_hop.clock_content(run, hand_hop.Hop(flat=0.05), 0.3)
    assert [(g["actuator"], g["expression"]) for g in content["genes"][:2]] == list(
        zip(("k0", "k1"), clock_hop.formulas(hand_hop.Hop(flat=0.05), 0.3), strict=True))
    controller.PortableController(content, mujoco.MjModel.from_xml_string(run.character.xml))


# two motions alike but that the first one's head hit something (the head-priced variants)
STRUCK_AND_NOT = {"distance": np.array([0.3, 0.3]), "head_hits": np.array([2.0, 0.0]),
                  "timing": np.array([0.1, 0.1]), "angle_sum": np.array([0.2, 0.2]),
                  "still": np.array([3.0, 3.0]), "root_speed": np.array([0.1, 0.1]),
                  "chatter": np.array([1.5, 1.5]), "penetration": np.array([0.008, 0.008])}


def test_the_head_priced_variant_charges_a_strike_a_whole_target_at_every_phase() -> None:
    """variants/jumper_round_head.py: a motion whose head hit anything costs its distance + 1
    at generation 1 as at the last; one without a strike scores as packaged."""
    sys.path.insert(0, str(HERE / "variants"))
    import jumper_round_head

    from emot.tasks import jumper
    from emot.tasks.base import Context

    m = STRUCK_AND_NOT
    for generation in (1, 25, 50):
        c = Context(generation, 50)
        ours, packaged = jumper_round_head.score(m, c), jumper.score(m, c)
        assert ours[0] == pytest.approx(1.3) and ours[1] == packaged[1]


def test_the_round_distance_sense_adds_no_force_and_scores_as_the_head_price() -> None:
    """jumper_round_distance.xml moves as jumper_round.xml, bit for bit, its `distance` is the
    distance from the base's underside to the target marker, and
    variants/jumper_round_head_distance.py scores as jumper_round_head.py."""
    _distance_sense_is_force_free(HERE / "variants" / "jumper_round.xml",
                                  HERE / "variants" / "jumper_round_distance.xml", seed=4)

    sys.path.insert(0, str(HERE / "variants"))
    import jumper_round_head
    import jumper_round_head_distance

    from emot.tasks.base import Context

    m = STRUCK_AND_NOT
    for generation in (1, 25, 50):
        c = Context(generation, 50)
        assert np.array_equal(jumper_round_head_distance.score(m, c),
                              jumper_round_head.score(m, c))
    assert jumper_round_head_distance.SENSES[-1] == "distance"
    assert jumper_round_head_distance.SENSES[:-1] == jumper_round_head.SENSES


@pytest.mark.parametrize("priced, plain", [
    ("jumper_round_head_distance_chatter", "jumper_round_head_distance"),
    ("jumper_round_head_distance_filter30_chatter", "jumper_round_head_distance_filter30")])
def test_the_chatter_priced_variant_adds_up_to_a_whole_target_for_chatter(
        priced: str, plain: str) -> None:
    """variants/{priced}.py: {plain}.py's score plus 0 at or under 1 fast reversal a second,
    1 at 4 or more, log-linear between, at every phase; the same model and senses."""
    import importlib

    sys.path.insert(0, str(HERE / "variants"))
    chatter_priced, unpriced = map(importlib.import_module, (priced, plain))

    from emot.tasks.base import Context

    for rate, price in ((0.5, 0.0), (1.0, 0.0), (2.0, 0.5), (4.0, 1.0), (9.0, 1.0)):
        m = {**STRUCK_AND_NOT, "chatter": np.array([rate, rate])}
        for generation in (1, 25, 50):
            c = Context(generation, 50)
            extra = chatter_priced.score(m, c) - unpriced.score(m, c)
            assert extra == pytest.approx([price, price])
    assert chatter_priced.SENSES == unpriced.SENSES
    assert chatter_priced.TASK.character == unpriced.TASK.character


def test_the_late_chatter_variant_prices_chatter_by_the_generation_s_share() -> None:
    """variants/jumper_round_head_distance_chatter_late.py: jumper_round_head_distance.py's
    score plus (p / P) times the chatter term (0 at or under 1 fast reversal a second, 1 at 4
    or more): 2 % of a target at generation 1 of 50, half at 25, a whole one at 50."""
    sys.path.insert(0, str(HERE / "variants"))
    import jumper_round_head_distance
    import jumper_round_head_distance_chatter_late as late

    from emot.tasks.base import Context

    for rate, term in ((1.0, 0.0), (2.0, 0.5), (4.0, 1.0), (9.0, 1.0)):
        m = {**STRUCK_AND_NOT, "chatter": np.array([rate, rate])}
        for generation, share in ((1, 0.02), (25, 0.5), (50, 1.0)):
            c = Context(generation, 50)
            extra = late.score(m, c) - jumper_round_head_distance.score(m, c)
            assert extra == pytest.approx([share * term] * 2)
    assert late.SENSES == jumper_round_head_distance.SENSES
    assert late.TASK.character == jumper_round_head_distance.TASK.character


def test_the_calm_arrival_variant_charges_0_2_unless_arrived_and_less_when_calm() -> None:
    """variants/jumper_round_head_distance_calm_arrival.py: jumper_round_head_distance.py's
    score plus 0.2 on a target not reached (distance over 5 %, whatever the chatter), 0.2
    times the chatter term on one reached, at every generation."""
    sys.path.insert(0, str(HERE / "variants"))
    import jumper_round_head_distance
    import jumper_round_head_distance_calm_arrival as calm_arrival

    from emot.tasks.base import Context

    for distance, rate, price in ((0.3, 0.5, 0.2), (0.3, 9.0, 0.2), (0.06, 1.0, 0.2),
                                  (0.05, 1.0, 0.0), (0.02, 0.5, 0.0), (0.02, 2.0, 0.1),
                                  (0.02, 4.0, 0.2), (0.02, 9.0, 0.2)):
        m = {**STRUCK_AND_NOT, "distance": np.array([distance] * 2),
             "chatter": np.array([rate] * 2)}
        for generation in (1, 25, 50):
            c = Context(generation, 50)
            extra = calm_arrival.score(m, c) - jumper_round_head_distance.score(m, c)
            assert extra == pytest.approx([price] * 2)
    assert calm_arrival.SENSES == jumper_round_head_distance.SENSES
    assert calm_arrival.TASK.character == jumper_round_head_distance.TASK.character


def test_the_start_distance_sense_adds_no_force_and_is_the_start_distance() -> None:
    """jumper_round_start_distance.xml moves as jumper_round.xml, bit for bit, its `distance`
    is jumper_round_distance.xml's, its `start_distance` is the target's distance from where
    the base's underside starts, at the start as at the end, and
    variants/jumper_round_head_start_distance.py scores as jumper_round_head.py."""
    variant_path = HERE / "variants" / "jumper_round_start_distance.xml"
    _distance_sense_is_force_free(HERE / "variants" / "jumper_round.xml", variant_path, seed=5)
    variant = mujoco.MjModel.from_xml_path(str(variant_path))
    controls = np.random.default_rng(6).uniform(-12, 12, (400, variant.nu))
    for target in ((1.6, 0.0, 0.005), (-1.0, 1.2, 0.005)):
        start = mujoco.MjData(variant)
        variant.site_pos[variant.site("target").id] = target
        mujoco.mj_forward(variant, start)
        underside = start.site_xpos[variant.site("base_bottom").id]
        expected = np.linalg.norm(underside - np.array(target))
        assert np.isclose(start.sensor("start_distance").data[0], expected, atol=1e-12)
        _, end = _steps(variant, target, controls)
        mujoco.mj_forward(variant, end)
        assert end.sensor("start_distance").data[0] == start.sensor("start_distance").data[0]
        moved = end.site_xpos[variant.site("base_bottom").id] - underside
        assert np.linalg.norm(moved) > 1e-3  # the lamp moved, its start distance did not

    sys.path.insert(0, str(HERE / "variants"))
    import jumper_round_head
    import jumper_round_head_distance
    import jumper_round_head_start_distance as ours

    from emot.tasks.base import Context

    for generation in (1, 25, 50):
        c = Context(generation, 50)
        assert np.array_equal(ours.score(STRUCK_AND_NOT, c),
                              jumper_round_head.score(STRUCK_AND_NOT, c))
    assert (*jumper_round_head_distance.SENSES, "start_distance") == ours.SENSES


def test_jitter_reading_counts_the_command_s_flips_and_those_on_the_angle_s() -> None:
    """jitter_reading.flips: a flip is a sign change between two steps with the gate open;
    it is the angle's too where the angle changed sign on the same step."""
    import jitter_reading

    cmd = np.array([12.0, -12.0, 12.0, 12.0, -12.0, 12.0, 0.0, -12.0])
    angle = np.array([-0.1, 0.1, -0.1, -0.2, -0.1, 0.2, 0.2, 0.3])
    open_ = np.array([1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0])
    # flips at steps 1, 2 (angle flips too), 4 (angle keeps its sign); 5 is gated; 0 is no sign
    assert jitter_reading.flips(cmd, angle, open_) == (3, 2)


def test_side_reading_transcribes_seed_6s_legs_exactly() -> None:
    """side_reading.py's formulas are the kept controller's (controllers/KEY.json), on random
    senses on both sides of the target and of every test: what its reading rests on."""
    import side_reading

    content = controller.read(HERE / "controllers" / f"{side_reading.SEED_6}.json")
    model = mujoco.MjModel.from_xml_path(str(HERE / "variants" / "jumper_round_distance.xml"))
    brain = controller.PortableController(content, model)
    legs = [model.actuator(n).id for n in ("k1", "k2", "k3")]
    data = mujoco.MjData(model)
    rng = np.random.default_rng(7)
    branches = set()
    for _ in range(2000):
        data.sensordata[:] = rng.normal(0.0, 0.5, model.nsensordata)
        data.sensordata[brain.addresses["distance"]] = rng.uniform(0.0, 2.0)
        data.time = rng.uniform(0.0, 20.0)
        brain.control(data)
        s = {n: float(data.sensordata[a]) for n, a in brain.addresses.items()}
        s["t"] = data.time
        assert np.allclose(data.ctrl[legs], side_reading.expected(s), rtol=0, atol=1e-9)
        branches.add(side_reading.behind(s))
    assert branches == {True, False}


def test_the_hop_search_draws_within_its_stated_ranges() -> None:
    """hop_search.py's draws: each number within the factor its docstring gives, the arm and
    the return within their bands, the caps ordered; the same seed, the same gaits."""
    import hop_search

    centre = hop_search.HAND
    for draw, factor, arm in ((hop_search.drawn, 0.3, 0.3), (hop_search.refined, 0.15, 0.15)):
        rng = np.random.default_rng(7)
        hops = [draw(rng, centre) for _ in range(200)]
        for h in hops:
            for name in ("cycle", "push_share", "per_metre", "low"):
                ratio = getattr(h, name) / getattr(centre, name)
                assert 1 - factor <= ratio <= 1 + factor, name
            assert h.low + 0.5 <= h.high <= 12.0
            assert abs(h.arm - centre.arm) <= arm and 0.5 <= h.back <= 1.0 and h.ramp >= 0
        again = np.random.default_rng(7)
        assert hops[:3] == [draw(again, centre) for _ in range(3)]


def test_the_hop_search_s_best_gait_is_animator_grade_on_13_held_out_targets() -> None:
    """RESULTS.md's ceiling: the first stage's best (chosen from its cached training results)
    judged on the 20 held-out targets, as the note reports it."""
    import json

    import hop_search

    cache = HERE / "results" / "hop_search-1-300.json"
    results = json.loads(cache.read_text())
    assert len(results) == 301 and results[0]["hop"] == hop_search.dataclasses.asdict(
        hop_search.HAND)
    rng = np.random.default_rng(1)  # the cache holds the gaits its seed draws, in order
    assert [r["hop"] for r in results[1:]] == [
        hop_search.dataclasses.asdict(hop_search.drawn(rng)) for _ in range(300)]
    best = hop_search.best_of(results)
    assert best["animator_grade"] == 11 and best["hop"]["arm"] == pytest.approx(0.28, abs=0.005)
    held_out = hop_search.judged_on(hop_search.Hop(**best["hop"]), "held-out")
    assert (held_out["animator_grade"], held_out["within_5"]) == (13, 18)


@pytest.mark.parametrize("stem, tau", [("filter", 0.02), ("filter30", 0.03)])
def test_the_filtered_variant_is_the_distance_model_with_its_commands_low_passed(
        stem: str, tau: float) -> None:
    """jumper_round_distance_{stem}.xml moves, bit for bit, as jumper_round_distance.xml with
    every motor given filter_probe's filter of `tau` (nothing else differs), the filter lags
    a step command as a first-order filter does, and its task scores and senses as
    jumper_round_head_distance.py's."""
    import importlib

    import filter_probe

    variant = mujoco.MjModel.from_xml_path(str(HERE / "variants"
                                               / f"jumper_round_distance_{stem}.xml"))
    probe = filter_probe.filtered(HERE / "variants" / "jumper_round_distance.xml", tau)
    controls = np.random.default_rng(8).uniform(-12, 12, (400, variant.nu))
    for target in ((1.6, 0.0, 0.005), (-1.0, 1.2, 0.005)):
        assert np.array_equal(_steps(variant, target, controls)[0],
                              _steps(probe, target, controls)[0])
    data = mujoco.MjData(variant)
    data.ctrl[:] = 1.0
    for _ in range(4):  # 20 ms of a unit step: a true 20 ms filter reaches 1 - e^-1 = 0.632,
        mujoco.mj_step(variant, data)  # MuJoCo's Euler steps of 5 ms 1 - 0.75^4 = 0.684
    assert np.allclose(data.act, 1 - (1 - 0.005 / tau) ** 4)

    sys.path.insert(0, str(HERE / "variants"))
    import jumper_round_head_distance

    from emot.tasks.base import Context

    filtered_task = importlib.import_module(f"jumper_round_head_distance_{stem}")
    assert filtered_task.SENSES == jumper_round_head_distance.SENSES
    assert filtered_task.TASK.character == f"jumper_round_distance_{stem}.xml"
    for generation in (1, 25, 50):
        c = Context(generation, 50)
        assert np.array_equal(filtered_task.score(STRUCK_AND_NOT, c),
                              jumper_round_head_distance.score(STRUCK_AND_NOT, c))


def test_the_sinking_reading_finds_hand_hop_s_one_deep_frame() -> None:
    """sinking_reading.py on hand_hop's gait at held-out target 0 (RESULTS: sinking its only
    failed check): one frame deeper than 1 cm, the first after a flight; and its run count."""
    import hand_hop
    import sinking_reading

    assert sinking_reading.longest_run(np.array([0, 1, 1, 0, 1, 1, 1, 0], bool)) == 3
    assert sinking_reading.longest_run(np.zeros(4, bool)) == 0
    run, hop = hand_hop.built("round"), sinking_reading.gait("hand")
    model = mujoco.MjModel.from_xml_string(run.character.xml)
    r = sinking_reading.read(run, model, hop.control, hand_hop.points(run, "held-out")[0],
                             round(run.duration / model.opt.timestep), run.sim.frame_every,
                             run.sim.control_interval, hop.cycle)
    assert r["failing"] == ["penetration"] and 0.01 < r["penetration"] < 0.012
    assert (r["deep_frames"], r["longest"], r["frames_since_flight"]) == (1, 1, 1)
    assert r["flight"] > 0.1 and r["into_cycle"] < 0.1


def test_with_its_filter_chosen_on_training_the_search_s_gait_reaches_17_held_out() -> None:
    """RESULTS.md's filter probe: of the filters tried, 10 ms gives the search's best gait the
    most training targets animator-grade (13 of 16), and on the held-out ones 17 of 20."""
    import filter_probe

    training = {tau: filter_probe.probe_gait("search", tau, "training")["animator_grade"]
                for tau in (0.0, 0.01, 0.02, 0.04)}
    assert training == {0.0: 11, 0.01: 13, 0.02: 10, 0.04: 10}
    held_out = filter_probe.probe_gait("search", 0.01, "held-out")
    assert (held_out["animator_grade"], held_out["of"]) == (17, 20)


SEED_7 = "pinned-turn+10-gate0.04-d92f497597532ed8"  # the filtered row's report seed 7


def test_a_kept_controller_rebuilds_its_run_and_its_held_out_verdict(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """restore.py: the filtered row's seed 7 from controllers/ alone — the model built again
    is the one its best.json recorded, the held-out verdict the cached one (15 of 20) — and
    a kept file whose model digest is not the task's is refused, no folder written."""
    import restore

    from emot.errors import EmotError

    monkeypatch.chdir(HERE.parents[1])  # the key holds the task as the command gave it
    config = cfg.replace(cfg.RunConfig(), task="experiments/generalize/variants/"
                         "jumper_round_head_distance_filter.py", seed=7, targets=8,
                         gep_population_size=200, head=15)
    assert pinned_bearing.name(config, 10.0, "turn", 0.04) == SEED_7
    folder = tmp_path / "runs" / SEED_7
    assert restore.restore(config, HERE / "controllers" / f"{SEED_7}.json", folder)
    assert not restore.restore(config, HERE / "controllers" / f"{SEED_7}.json", folder)
    assert "15 of 20" in restore.check(folder, HERE / "heldout" / f"{SEED_7}.json")
    forged = tmp_path / "forged.json"
    content = controller.read(HERE / "controllers" / f"{SEED_7}.json")
    forged.write_text(json.dumps({**content, "files": {"model.xml": "0" * 64}}))
    with pytest.raises(EmotError, match=r"builds another model\.xml now"):
        restore.restore(config, forged, tmp_path / "runs" / "forged")
    assert not (tmp_path / "runs" / "forged").exists()


def test_a_kept_second_stage_rebuilds_under_its_own_key(tmp_path: Path) -> None:
    """restore.py with --first-task: the second stage's config names its first stage's
    folder and the digest of the population it began with, as the run's own did, so the
    rebuilt run has the run's key and replays its held-out verdict; a first stage without
    its checkpoint is refused with what to do."""
    import argparse
    import shutil

    import restore

    from emot.errors import EmotError

    config = cfg.replace(cfg.RunConfig(), targets=2, gep_population_size=6, generations=2,
                         duration=0.2, seed=4)
    root = tmp_path / "r"
    first = pinned_bearing.run_one(config, str(root), 10.0, "turn")
    source = root / "runs" / first["key"]
    second = pinned_bearing.run_one(cfg.replace(config, start_from=str(source)), str(root),
                                    10.0, "turn")
    folder = root / "runs" / second["key"]
    before = driver.verdict(*pinned_bearing.load(folder))
    kept = tmp_path / "kept.json"
    shutil.copyfile(folder / "best.json", kept)
    recorded = cfg.load_run(folder)
    shutil.rmtree(folder)
    flags = argparse.Namespace(root=root, first_root=None, first_task=config.task,
                               gain=10.0, law="turn", gate=0.0)
    rebuilt = restore.second_stage(flags, config)
    assert (rebuilt.start_from, rebuilt.start_digest) == (str(source), recorded.start_digest)
    assert pinned_bearing.name(rebuilt, 10.0, "turn") == second["key"]
    assert restore.restore(rebuilt, kept, folder)
    assert driver.verdict(*pinned_bearing.load(folder)) == before
    (source / "checkpoint").rename(source / "gone")
    with pytest.raises(EmotError, match="has no checkpoint here"):
        restore.second_stage(flags, config)


def test_a_pinned_second_stage_begins_with_its_first_stages_last_population(
        tmp_path: Path) -> None:
    """pinned_bearing --first-task: a second stage starts from the first stage's last
    population (the one its last generation evaluated, the pin's constants outside Table 2's
    range accepted), so with the same task its first generation's figures are the first
    stage's last; its config records the source and the population's digest, and its key differs."""
    from emot.run import start_from

    config = cfg.replace(cfg.RunConfig(), targets=2, gep_population_size=6, generations=3,
                         duration=0.2, seed=3)
    first = pinned_bearing.run_one(config, str(tmp_path / "a"), 10.0, "turn")
    source = tmp_path / "a" / "runs" / first["key"]
    # one generation: judged in the phase (sqrt(p / P) = 1) the source's last was
    second = cfg.replace(config, generations=1, start_from=str(source))
    run = pinned_bearing.runner.build(tmp_path / "x", second)
    engine = pinned_bearing.PinnedEngine(run.engine, 10.0, "turn")
    recorded, pop = pinned_bearing.second_stage(second, tmp_path / "x", engine)
    last = start_from.last_population(source)
    for field in ("genes", "dc", "constants"):
        assert np.array_equal(getattr(pop, field), getattr(last, field)), field
    assert recorded.start_digest == start_from.digest(source)
    summary = pinned_bearing.run_one(second, str(tmp_path / "b"), 10.0, "turn")
    assert summary["key"] != first["key"]
    for name in ("best", "best_adjusted", "mean_adjusted"):
        assert summary["generations"][name][0] == first["generations"][name][-1], name
    folder = tmp_path / "b" / "runs" / summary["key"]
    assert cfg.load_run(folder).start_digest == recorded.start_digest
