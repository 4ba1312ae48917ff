"""#14: a hostile or damaged checkpoint is one EmotError before anything runs on it."""

import io
import json
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from emot.errors import EmotError
from emot.run import config as cfg
from emot.run import runner
from helpers import interrupted as stopped_run

TINY = cfg.replace(cfg.RunConfig(), generations=3, duration=0.2, head=4,
                   gep_population_size=6)


@pytest.fixture
def interrupted(tmp_path):
    return stopped_run(TINY, tmp_path / "run")


def rewrite(folder, **changes):
    """The checkpoint with some arrays (or the header, as a dict) replaced."""
    path = folder / "checkpoint" / "state.npz"
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    header = json.loads(str(arrays["header"]))
    if "header" in changes:
        header = changes.pop("header")(header)
    arrays.update(changes)
    arrays["header"] = np.array(json.dumps(header))
    np.savez(path, **arrays)


def resume_error(folder) -> str:
    proc = subprocess.run([sys.executable, "-m", "emot.cli", "resume", str(folder), "--quiet",
                           "--no-video", "--no-glb", "--no-report"], capture_output=True,
                          text=True)
    assert proc.returncode == 2, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and len(proc.stderr) < 300, proc.stderr
    return proc.stderr


def test_symbols_that_would_crash_the_decoder_are_refused(interrupted):
    with np.load(interrupted / "checkpoint" / "state.npz") as data:
        genes = data["genes"]
    rewrite(interrupted, genes=np.full_like(genes, -32768))
    assert "a symbol is outside" in resume_error(interrupted)


@pytest.mark.parametrize(("change", "message"), [
    (lambda g, d: {"genes": g.astype(np.float64)}, "holds float64"),
    (lambda g, d: {"dc": d + 100}, "Dc symbol is outside"),
    (lambda g, d: {"genes": g[:3]}, "population 3"),
    (lambda g, d: {"genes": g[:, :, :5]}, "shape"),
    (lambda g, d: {"header": lambda h: {k: v for k, v in h.items() if k != "generation"}},
     "generation is None"),
    (lambda g, d: {"header": lambda h: [1, 2]}, "checkpoint format"),
    (lambda g, d: {"header": lambda h: {**h, "rng_state": {"bit_generator": "PCG64"}}},
     "RNG state"),
])
def test_damaged_fields_are_named(interrupted, change, message):
    with np.load(interrupted / "checkpoint" / "state.npz") as data:
        genes, dc = data["genes"], data["dc"]
    rewrite(interrupted, **change(genes, dc))
    assert message in resume_error(interrupted)


def test_a_shape_claiming_1e11_elements_is_refused_before_loading(interrupted):
    path = interrupted / "checkpoint" / "state.npz"
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    with zipfile.ZipFile(path, "w") as archive:
        for name, array in arrays.items():
            buffer = io.BytesIO()
            if name == "genes":
                np.lib.format.write_array_header_1_0(
                    buffer, {"descr": "<i2", "fortran_order": False, "shape": (10**11,)})
            else:
                np.lib.format.write_array(buffer, array)
            archive.writestr(name + ".npy", buffer.getvalue())
    assert "over 100000000 elements" in resume_error(interrupted)


def test_the_api_raises_emot_error(interrupted):
    rewrite(interrupted, header=lambda h: {**h, "generation": -4})
    with pytest.raises(EmotError, match="not a count"):
        runner.resume(interrupted)


def _with_keeper(folder, rows=1, generation=1, dc_shift=0, drop=None):
    """The checkpoint given a keeper (the first `rows` individuals) as keep_passing writes it."""
    with np.load(folder / "checkpoint" / "state.npz") as data:
        keeper = {"keeper_genes": data["genes"][:rows], "keeper_dc": data["dc"][:rows] + dc_shift,
                  "keeper_constants": data["constants"][:rows]}
    keeper.pop(drop, None)
    rewrite(folder, **keeper, header=lambda h: {**h, "keeper_generation": generation})


@pytest.mark.parametrize(("change", "message"), [
    ({"generation": 5}, "keeper is damaged (generation 5"),
    ({"generation": True}, "keeper is damaged"),
    ({"rows": 2}, "2 individuals"),
    ({"dc_shift": 100}, "Dc symbol is outside"),
    ({"drop": "keeper_constants"}, "keeper_constants"),
])
def test_a_damaged_keeper_is_named(interrupted, change, message):
    _with_keeper(interrupted, **change)
    assert message in resume_error(interrupted)


def test_a_whole_keeper_resumes(interrupted):
    _with_keeper(interrupted)
    from emot.run import checkpoint

    ck = checkpoint.read(interrupted / "checkpoint")
    assert ck.keeper is not None and ck.keeper.generation == 1 and ck.keeper.individual.size == 1
    assert runner.resume(interrupted).finished
