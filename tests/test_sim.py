"""Characters and the batched rollout: contracts, the plain-loop oracle, failures as data."""

import mujoco
import numpy as np
import pytest

from emot.errors import EmotError
from emot.gep import reference
from emot.gep.evaluate import evaluate_each
from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population
from emot.sim import model as sim_model
from emot.sim.plain_loop import plain_loop, policy_control
from emot.sim.rollout import NONFINITE_OUTPUT, OK, UNSTABLE, Recording, rollout
from helpers import filtered

FUNCTIONS = ("add", "sub", "mul", "div", "ifneg")


@pytest.fixture(scope="module")
def jumper():
    return sim_model.load("jumper")


@pytest.fixture(scope="module")
def madzia():
    return sim_model.load("madzia")


def test_jumper_is_the_papers(jumper):
    m = jumper.model
    assert jumper.actuators == ("k0", "k1", "k2", "k3")
    assert [m.body(i).name for i in range(1, m.nbody)] == [
        "base", "bearing", "leg_lower", "leg_upper", "head"]
    assert all(m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE for j in range(1, m.njnt))
    assert jumper.terminals[:5] == ("t", "k0", "k1", "k2", "k3")
    assert "target[0]" in jumper.terminals and "head_hit" in jumper.terminals
    assert m.site("target").id >= 0
    # the paper's 0.01 s simulation step is the controller's: two 0.005 s physics steps
    assert m.opt.timestep == 0.005
    from emot.tasks.jumper import TASK

    assert TASK.control_interval == 2 and TASK.frame_every == 2


def test_madzia_has_twelve_joints_and_a_box(madzia):
    m = madzia.model
    assert m.nu == 12 and len(madzia.actuators) == 12
    names = {m.body(i).name for i in range(m.nbody)}
    assert {"trunk", "box"} | {f"leg{i}_{s}" for i in range(1, 5) for s in ("upper", "lower")} \
        <= names
    assert "trunk_floor" in {c.sensor for c in madzia.channels}


def test_geoms_are_primitive(jumper, madzia):
    for ch in (jumper, madzia):
        assert mujoco.mjtGeom.mjGEOM_MESH not in set(ch.model.geom_type)


def gep_population(character, size, seed, head=6):
    spec = GenomeSpec(FUNCTIONS, character.terminals, head=head, n_genes=character.model.nu,
                      n_constants=5)
    return spec, random_population(np.random.default_rng(seed), spec, size)


@pytest.mark.parametrize("filter_commands", [False, True])
def test_batch_equals_plain_loop_driven_by_the_reference(jumper, filter_commands):
    if filter_commands:  # the motors' filter state (act) is simulated the same way too
        jumper = filtered("jumper")
        assert jumper.model.na == jumper.model.nu
    spec, pop = gep_population(jumper, 4, seed=11)
    programs = compile_population(spec, pop)
    trace = rollout(jumper, lambda x, out: evaluate_each(programs, x, out), 4, 150,
                    Recording(("qpos", "qvel", "sensordata")), nthread=2)
    assert np.any(trace.status == OK)  # something is compared
    if filter_commands:  # and the filter acts: the motion is not the unfiltered one
        plain = rollout(sim_model.load("jumper"), lambda x, out: evaluate_each(programs, x, out),
                        4, 150, Recording(("qpos",)), nthread=2)
        ok = (trace.status == OK) & (plain.status == OK)
        assert np.any(ok) and not np.array_equal(trace["qpos"][ok], plain["qpos"][ok])
    for i in range(4):
        def policy(x, i=i):
            return np.array([reference.evaluate_gene(spec, list(pop.genes[i, g]), list(x),
                                                     list(pop.dc[i, g]),
                                                     list(pop.constants[i, g]))
                             for g in range(spec.n_genes)])
        plain = plain_loop(jumper.model, policy_control(jumper, policy), 150,
                           ("qpos", "qvel", "sensordata"))
        if trace.status[i] == OK:
            for f in ("qpos", "qvel", "sensordata"):
                assert np.array_equal(plain[f], trace[f][i]), (i, f)


@pytest.mark.parametrize("name", ["jumper", "madzia"])
def test_random_controllers_never_crash_over_20_s(name):
    character = sim_model.load(name)
    spec, pop = gep_population(character, 16, seed=5, head=8)
    programs = compile_population(spec, pop)
    trace = rollout(character, lambda x, out: evaluate_each(programs, x, out), 16, 2000,
                    Recording(("qpos",), every=20), nthread=2)
    assert trace["qpos"].shape == (16, 101, character.model.nq)
    ok = trace.status == OK
    assert np.isfinite(trace["qpos"][ok]).all()
    assert ok.mean() > 0.5  # failures are flagged, and they are the exception


def test_non_finite_outputs_are_flagged_and_frozen(jumper):
    def policy(x, out):
        out[:] = 1.0
        out[1] = np.nan

    trace = rollout(jumper, policy, 3, 50, Recording(("qpos",)), nthread=1)
    assert list(trace.status) == [OK, NONFINITE_OUTPUT, OK]
    assert trace.failed_step[1] == 0
    assert np.array_equal(trace["qpos"][1, 0], trace["qpos"][1, -1])  # frozen


def test_unstable_simulation_is_flagged(jumper):
    def setup(batch):
        batch.bind("qvel")[2] = 1e30

    trace = rollout(jumper, lambda x, out: out.fill(0.0), 3, 5, Recording(("qpos",)),
                    nthread=1, setup=setup)
    assert trace.status[2] == UNSTABLE and (trace.status[:2] == OK).all()
    assert trace.warnings == {2: "BADQVEL"}  # captured per simulation


def test_time_advances_by_the_timestep(jumper):
    trace = rollout(jumper, lambda x, out: out.fill(0.0), 2, 100, Recording(("qpos",), 10),
                    nthread=1)
    assert np.allclose(trace.time, np.arange(11) * 10 * jumper.model.opt.timestep)


# a one-joint model whose one actuator is a velocity servo with the attributes given
SERVO = ("<mujoco><worldbody><body><joint name='j'/><geom size='.1'/></body></worldbody>"
         "<actuator><general joint='j' {} gainprm='1' biastype='affine' biasprm='0 0 -1' "
         "ctrlrange='-1 1'/></actuator><sensor><jointpos joint='j'/></sensor></mujoco>")

BAD_MODELS = {
    "no actuators": ("<mujoco><worldbody><body><joint/><geom size='.1'/></body></worldbody>"
                     "<sensor><jointpos joint='j'/></sensor></mujoco>", "cannot compile"),
    "no actuator at all": ("<mujoco><worldbody><body><joint name='j'/><geom size='.1'/>"
                           "</body></worldbody><sensor><jointpos joint='j'/></sensor>"
                           "</mujoco>", "no actuators"),
    "no sensors": ("<mujoco><worldbody><body><joint name='j'/><geom size='.1'/></body>"
                   "</worldbody><actuator><velocity joint='j' kv='1' ctrlrange='-1 1'/>"
                   "</actuator></mujoco>", "no <sensor>"),
    "motor": ("<mujoco><worldbody><body><joint name='j'/><geom size='.1'/></body>"
              "</worldbody><actuator><motor name='m' joint='j' ctrlrange='-1 1'/></actuator>"
              "<sensor><jointpos joint='j'/></sensor></mujoco>", "not a velocity actuator"),
    "integrator": (SERVO.format("dyntype='integrator'"), "dyntype is integrator"),
    "filter faster than a step": (SERVO.format("dyntype='filter' dynprm='0.001'"),
                                  "below the timestep 0.002 s"),
    "filterexact of no time": (SERVO.format("dyntype='filterexact' dynprm='0'"),
                               "must be above 0"),
    "actrange inside ctrlrange": (SERVO.format("dyntype='filterexact' dynprm='0.02' "
                                               "actlimited='true' actrange='-0.5 0.5'"),
                                  "clips the filtered command"),
    "malformed": ("<mujoco><worldbody>", "cannot read"),
}


def test_a_velocity_motor_may_filter_its_command():
    character = filtered("jumper", 0.03)
    assert character.actuators == sim_model.load("jumper").actuators
    m = character.model
    assert np.all(m.actuator_dyntype == mujoco.mjtDyn.mjDYN_FILTER)
    assert np.allclose(m.actuator_dynprm[:, 0], 0.03)


@pytest.mark.parametrize("dyntype", ["filter", "filterexact"])
def test_a_filtered_motor_loads_from_the_users_mjcf(tmp_path, dyntype):
    """As the README writes one: the filter, its time constant and actearly survive into the
    character's model text (which a run saves as model.xml)."""
    path = tmp_path / "servo.xml"
    path.write_text(SERVO.format(f"dyntype='{dyntype}' dynprm='0.02' actearly='true'"))
    character = sim_model.load(path)
    again = mujoco.MjModel.from_xml_string(character.xml)
    for m in (character.model, again):
        assert mujoco.mjtDyn(int(m.actuator_dyntype[0])).name == f"mjDYN_{dyntype.upper()}"
        assert m.actuator_dynprm[0, 0] == 0.02 and m.actuator_actearly[0]


@pytest.mark.parametrize("case", sorted(BAD_MODELS))
def test_bad_models_get_one_clear_error(tmp_path, case):
    xml, message = BAD_MODELS[case]
    path = tmp_path / "bad.xml"
    path.write_text(xml)
    with pytest.raises(EmotError, match=message) as info:
        sim_model.load(path)
    assert "\n" not in str(info.value)


def test_missing_character_and_sensor(jumper):
    with pytest.raises(EmotError, match="packaged characters are jumper, madzia"):
        sim_model.load("spider")
    with pytest.raises(EmotError, match="no sensor 'nose'"):
        jumper.sensor_slice("nose")


def test_senses_choose_the_terminals():
    ch = sim_model.load("jumper", senses=("k0", "base_pos"))
    assert ch.terminals == ("t", "k0", "base_pos[0]", "base_pos[1]", "base_pos[2]")
    assert ch.sensor_slice("head_hit").stop > 0  # the fitness can still read any sensor
    with pytest.raises(EmotError, match="no such sensor"):
        sim_model.load("jumper", senses=("nose",))


def test_mujoco_warnings_are_not_printed(jumper, capfd):
    def setup(batch):
        batch.bind("qvel")[1] = 1e30

    trace = rollout(jumper, lambda x, out: out.fill(0.0), 2, 3, Recording(("qpos",)),
                    nthread=1, setup=setup)
    assert trace.status[1] == UNSTABLE
    assert "WARNING" not in capfd.readouterr().err
