"""The portable controller file `best.json` ("format": "emot-controller/1").

Data only: per gene its actuator, K-expression symbols, head length, Dc and constants, and the
expression as a Python-syntax string over terminal names, with the exact definition of every
function written in the file; the terminal -> sensor mapping; timestep, control interval,
duration and output clipping. Loading never executes anything: expressions are read by a
small parser of their grammar (emot.gep.grammar) into a tree that only calls the listed
functions.
"""

from __future__ import annotations

import hashlib
import inspect
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.export import logfile
from emot.export.files import replacing
from emot.gep import formula, grammar
from emot.gep.genome import GenomeSpec, Population
from emot.gep.grammar import Algebra, program
from emot.gep.primitives import BY_NAME
from emot.sim.model import Character

FORMAT = "emot-controller/1"
SEMANTICS = (
    "mj_resetData; mj_forward; then every control step: read the terminals from the current "
    "state (t = data.time; a sensor terminal = data.sensordata of that sensor at that index, "
    "as mj_forward computes them), evaluate each gene's expression, clip it to its actuator's "
    "ctrlrange and write it to data.ctrl of that actuator, then run control_interval times "
    "{mj_step; mj_forward}. Outputs are the target angular velocities of velocity actuators.")


def function_table(spec: GenomeSpec) -> dict[str, Any]:
    return {p.name: {"arity": p.arity, "definition": p.definition,
                     "python": inspect.getsource(p.scalar).replace(f"def _{p.name}(",
                                                                   f"def {p.name}(")}
            for p in spec.primitives}


def terminals(character: Character) -> dict[str, Any]:
    """The controller file's terminal table: each channel the character senses, by name."""
    return {c.name: ({"kind": "time"} if c.kind == "time" else
                     {"kind": "sensor", "sensor": c.sensor, "index": c.index})
            for c in character.channels}


def controller_dict(spec: GenomeSpec, character: Character, individual: Population,
                    timestep: float, control_interval: int, duration: float,
                    fitness: dict[str, Any], frame_every: int = 1, task: str = ""
                    ) -> dict[str, Any]:
    """The controller file's content for individual 0 of `individual` (`frame_every`: the
    physics steps between two frames of the run's trajectory.npz; `task`: its name)."""
    names = spec.symbol_names
    genes = []
    for g, actuator in enumerate(character.actuators):
        gene, dc, consts = individual.genes[0, g], individual.dc[0, g], individual.constants[0, g]
        genes.append({
            "actuator": actuator,
            "head_length": spec.head,
            "symbols": [names[int(s)] for s in gene],
            "dc": [int(v) for v in dc],
            "constants": [float(v) for v in consts],
            "expression": formula.gene_text(spec, gene, dc, consts),
        })
    clip = {a: [float(v) for v in character.ctrlrange[i]]
            for i, a in enumerate(character.actuators)}
    return {"format": FORMAT, "task": task, "model": "model.xml", "timestep": timestep,
            "control_interval": control_interval, "duration": duration,
            "frame_every": frame_every, "semantics": SEMANTICS, "terminals": terminals(character),
            "functions": function_table(spec), "output_clipping": clip, "genes": genes,
            "fitness": fitness}


def write(path: Path, content: dict[str, Any]) -> None:
    with replacing(path) as tmp:
        tmp.write_text(logfile.dumps(content, indent=1))


def read(path: Path) -> dict[str, Any]:
    """A controller file, its fields checked (kinds and ranges) before anything uses them."""
    try:
        content = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError, RecursionError) as exc:
        raise EmotError(f"{path}: not a readable controller file "
                        f"({' '.join(str(exc).split())[:160]})") from None
    if not isinstance(content, dict) or content.get("format") != FORMAT:
        got = content.get("format") if isinstance(content, dict) else None
        raise EmotError(f"{path}: format {got!r}; this emot reads {FORMAT!r}")
    _check(path, content)
    _check_model(Path(path), content)
    return content


def _check_model(path: Path, content: dict[str, Any]) -> None:
    """best.json records the digest of the model.xml it was evolved with (since #14); a
    controller is only meaningful on that model."""
    files = content.get("files")
    if files is None:
        return
    if not isinstance(files, dict) or not all(isinstance(v, str) for v in files.values()):
        raise EmotError(f"{path}: files must map file names to sha256 digests")
    model = path.parent / content.get("model", "model.xml")
    want = files.get("model.xml")
    if want is None or not model.is_file():
        return
    if hashlib.sha256(model.read_bytes()).hexdigest() != want:
        raise EmotError(f"{model} changed since {path.name} was written: the controller was "
                        f"evolved on the original; put it back, or remove \"files\" from "
                        f"{path.name} to accept the change")


def _check(path: Path, c: dict[str, Any]) -> None:
    def bad(field: str, what: str) -> EmotError:
        return EmotError(f"{path}: {field} must be {what}, not {str(c.get(field))[:60]!r}")

    name = c.get("model", "model.xml")  # read beside best.json: a plain file name only
    if (not isinstance(name, str) or not 0 < len(name) <= 255 or "/" in name or "\0" in name
            or name in (".", "..")):
        raise bad("model", "the file name of the model beside it (e.g. \"model.xml\")")
    for field in ("timestep", "duration"):
        v = c.get(field)
        if not isinstance(v, int | float) or isinstance(v, bool) or not 0 < v < float("inf"):
            raise bad(field, "a positive finite number of seconds")
    for field in ("control_interval", "frame_every"):
        v = c.get(field, 1)
        if not isinstance(v, int) or isinstance(v, bool) or v < 1:
            raise bad(field, "a whole number >= 1")
    for field in ("terminals", "functions", "output_clipping"):
        if not isinstance(c.get(field), dict):
            raise bad(field, "an object")
    genes = c.get("genes")
    if not isinstance(genes, list) or not genes or not all(
            isinstance(g, dict) and isinstance(g.get("expression"), str)
            and isinstance(g.get("actuator"), str) for g in genes):
        raise bad("genes", "a list of {actuator, expression} objects")
    for name, t in c["terminals"].items():
        if not isinstance(t, dict) or t.get("kind") not in ("time", "sensor") or (
                t["kind"] == "sensor" and not (isinstance(t.get("sensor"), str)
                                               and isinstance(t.get("index"), int)
                                               and t["index"] >= 0)):
            raise EmotError(f"{path}: terminal {name[:40]!r} must be {{kind: time}} or "
                            "{kind: sensor, sensor: NAME, index: >= 0}")


T = TypeVar("T")
Expr = Callable[[dict[str, float]], float]
_FLOAT_OPS = {"+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b}


def _floats(env: dict[str, float]) -> Algebra[float]:
    """Floats through each primitive's scalar definition, terminals read from `env`."""
    return Algebra(constant=float, terminal=env.__getitem__, negate=lambda a: -a,
                   binary=lambda op, a, b: _FLOAT_OPS[op](a, b),
                   call=lambda name, args: BY_NAME[name].scalar(*args))


def parse_expression(text: str, functions: set[str], terminals: set[str]) -> Expr:
    """A safe evaluator of a controller expression: env (terminal -> value) -> float."""
    instructions = program(text, functions, terminals)
    return lambda env: grammar.fold(instructions, _floats(env))


def _clip(clipping: dict[str, Any], actuator: str) -> list[float]:
    lohi = clipping.get(actuator)
    if not (isinstance(lohi, list) and len(lohi) == 2 and all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in lohi)
            and lohi[0] <= lohi[1]):
        raise EmotError(f"output_clipping of {actuator[:60]!r} must be [low, high]")
    return lohi


class PortableController:
    """A controller built from a `best.json` alone, driving plain MuJoCo data."""

    def __init__(self, content: dict[str, Any], model: mujoco.MjModel):
        unknown = set(content["functions"]) - set(BY_NAME)
        if unknown:
            raise EmotError(f"controller uses functions this emot lacks: {sorted(unknown)}")
        self.terminals = content["terminals"]
        names = set(self.terminals)
        self.genes = [(self._actuator(model, g["actuator"]),
                       parse_expression(g["expression"], set(content["functions"]), names))
                      for g in content["genes"]]
        self.clip = {g["actuator"]: _clip(content["output_clipping"], g["actuator"])
                     for g in content["genes"]}
        self.addresses = {}
        for name, t in self.terminals.items():
            if t["kind"] == "sensor":
                sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, t["sensor"])
                if sid < 0:
                    raise EmotError(f"the model has no sensor {t['sensor'][:60]!r}")
                if t["index"] >= model.sensor_dim[sid]:
                    raise EmotError(f"terminal {name[:40]!r}: sensor {t['sensor']!r} has "
                                    f"{model.sensor_dim[sid]} channels, not {t['index'] + 1}")
                self.addresses[name] = int(model.sensor_adr[sid]) + int(t["index"])

    @staticmethod
    def _actuator(model: mujoco.MjModel, name: str) -> int:
        index = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, name)
        if index < 0:
            raise EmotError(f"the model has no actuator {name[:60]!r}")
        return index

    def control(self, data: mujoco.MjData) -> None:
        """Read the terminals from `data`, write the clipped outputs to `data.ctrl`."""
        env = {n: (data.time if t["kind"] == "time" else data.sensordata[self.addresses[n]])
               for n, t in self.terminals.items()}
        env = {n: float(v) for n, v in env.items()}
        for (actuator, expr), lohi in zip(self.genes, self.clip.values(), strict=True):
            value = expr(env)
            data.ctrl[actuator] = np.clip(value, lohi[0], lohi[1]) if np.isfinite(value) else 0.0
