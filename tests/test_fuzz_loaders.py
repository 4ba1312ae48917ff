"""#14: every loader, fed a valid file mutated at random, either works or raises EmotError.

Each example takes a real run's file (best.json, config.toml, the checkpoint), replaces a few
values anywhere in it with arbitrary ones (other types, huge or non-finite numbers, empty or
nested containers, long strings), and loads it the way `replay`, `evolve --config` and
`resume` do. A traceback of any other kind is a bug the example names.
"""

import copy
import json
import os
import tomllib

import mujoco
import numpy as np
import pytest
import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from emot.errors import EmotError
from emot.export import controller
from emot.run import checkpoint, runner
from emot.run import config as cfg
from helpers import interrupted

EXAMPLES = settings(max_examples=int(os.environ.get("EMOT_FUZZ_EXAMPLES", "120")),
                    deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])

values = st.recursive(
    st.none() | st.booleans() | st.integers(-2**70, 2**70)
    | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=30),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner,
                                                                max_size=4),
    max_leaves=8)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    config = cfg.replace(cfg.RunConfig(), generations=2, duration=0.2, head=4,
                         gep_population_size=6)
    folder = interrupted(config, tmp_path_factory.mktemp("fuzz") / "run")
    finished = folder.parent / "finished"
    runner.evolve(config, finished)
    return folder, finished


def paths(value, prefix=()):
    """Every place in a JSON-like value."""
    yield prefix
    if isinstance(value, dict):
        for k, v in value.items():
            yield from paths(v, (*prefix, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from paths(v, (*prefix, i))


def mutate(data, draw, n):
    data = copy.deepcopy(data)
    places = list(paths(data))[1:]
    for _ in range(n):
        place = draw(st.sampled_from(places))
        value = draw(values)
        try:
            target = data
            for key in place[:-1]:
                target = target[key]
            target[place[-1]] = value
        except (KeyError, IndexError, TypeError):
            pass  # an earlier change removed this place
    return data


@EXAMPLES
@given(st.data())
def test_mutated_controller_files(run, tmp_path_factory, data):
    _, finished = run
    best = json.loads((finished / "best.json").read_text())
    mutated = mutate(best, data.draw, data.draw(st.integers(1, 4)))
    path = tmp_path_factory.mktemp("best") / "best.json"
    path.write_text(json.dumps(mutated, allow_nan=True))
    model = mujoco.MjModel.from_xml_path(str(finished / "model.xml"))
    try:
        content = controller.read(path)
        ctl = controller.PortableController(content, model)
        ctl.control(mujoco.MjData(model))
    except EmotError:
        pass


@EXAMPLES
@given(st.data())
def test_mutated_config_files(run, data):
    folder, _ = run
    config = tomllib.loads((folder / "config.toml").read_text())
    mutated = mutate(config, data.draw, data.draw(st.integers(1, 3)))
    try:
        text = tomli_w.dumps(mutated)
    except (TypeError, ValueError):  # not expressible in TOML (None, NaN keys ...)
        return
    try:
        parsed = cfg.loads(text)
        runner.build(folder, cfg.replace(parsed, generations=1))
    except EmotError:
        pass


@EXAMPLES
@given(st.data())
def test_mutated_checkpoints(run, tmp_path_factory, data):
    folder, _ = run
    with np.load(folder / "checkpoint" / "state.npz") as saved:
        arrays = {k: saved[k] for k in saved.files}
    header = mutate(json.loads(str(arrays["header"])), data.draw, data.draw(st.integers(0, 2)))
    name = data.draw(st.sampled_from(["genes", "dc", "constants", None]))
    if name is not None:
        flat = arrays[name].reshape(-1).copy()
        i = data.draw(st.integers(0, flat.size - 1))
        flat[i] = data.draw(st.integers(-32768, 32767)) if flat.dtype.kind == "i" else \
            data.draw(st.floats(allow_nan=True, allow_infinity=True))
        arrays[name] = flat.reshape(arrays[name].shape)
    target = tmp_path_factory.mktemp("ck") / "checkpoint"
    target.mkdir()
    np.savez(target / "state.npz", **{**arrays, "header": np.array(
        json.dumps(header, allow_nan=True))})
    built = runner.build(folder, cfg.load(folder / "config.toml"),
                         (folder / "model.xml").read_text())
    try:
        ck = checkpoint.read(target)
        runner._check_fits(folder, built, ck)
    except EmotError:
        pass
