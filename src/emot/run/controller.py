"""The portable controller file `best.json` ("format": "emot-controller/1").

Data only: per gene its actuator, K-expression symbols, head length, Dc and constants, and the
expression as a Python-syntax string over terminal names, with the exact definition of every
function written in the file; the terminal -> sensor mapping; timestep, control interval,
duration and output clipping. Loading never executes anything: expressions are parsed with
`ast` into a tree that only calls the listed functions.
"""

from __future__ import annotations

import ast
import inspect
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.gep import export
from emot.gep.genome import GenomeSpec, Population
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


def controller_dict(spec: GenomeSpec, character: Character, individual: Population,
                    timestep: float, control_interval: int, duration: float,
                    fitness: dict[str, Any], frame_every: int = 1) -> dict[str, Any]:
    """The controller file's content for individual 0 of `individual` (`frame_every`: the
    physics steps between two frames of the run's trajectory.npz)."""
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
            "expression": export.gene_text(spec, gene, dc, consts),
        })
    terminals = {c.name: ({"kind": "time"} if c.kind == "time" else
                          {"kind": "sensor", "sensor": c.sensor, "index": c.index})
                 for c in character.channels}
    clip = {a: [float(v) for v in character.ctrlrange[i]]
            for i, a in enumerate(character.actuators)}
    return {"format": FORMAT, "model": "model.xml", "timestep": timestep,
            "control_interval": control_interval, "duration": duration,
            "frame_every": frame_every, "semantics": SEMANTICS, "terminals": terminals,
            "functions": function_table(spec), "output_clipping": clip, "genes": genes,
            "fitness": fitness}


def write(path: Path, content: dict[str, Any]) -> None:
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(content, indent=1))
    tmp.replace(path)


def read(path: Path) -> dict[str, Any]:
    try:
        content = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise EmotError(f"{path}: not a readable controller file ({exc})") from None
    if not isinstance(content, dict) or content.get("format") != FORMAT:
        got = content.get("format") if isinstance(content, dict) else None
        raise EmotError(f"{path}: format {got!r}; this emot reads {FORMAT!r}")
    return content


Expr = Callable[[dict[str, float]], float]


def parse_expression(text: str, functions: set[str], terminals: set[str]) -> Expr:
    """A safe evaluator of a controller expression: only + - *, unary -, numbers, terminal
    names (`name` or `name[i]`) and calls of the listed functions."""
    try:
        tree = ast.parse(text, mode="eval").body
    except SyntaxError as exc:
        raise EmotError(f"expression {text!r} is not valid: {exc.msg}") from None
    return _node(tree, functions, terminals, text)


_BINARY = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b,
           ast.Mult: lambda a, b: a * b}


def _node(node: ast.AST, functions: set[str], terminals: set[str], text: str) -> Expr:
    if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
        value = float(node.value)
        return lambda env: value
    if isinstance(node, ast.Name | ast.Subscript):
        name = ast.unparse(node)
        if name not in terminals:
            raise EmotError(f"expression {text!r} reads {name!r}, which is not a terminal")
        return lambda env: env[name]
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        inner = _node(node.operand, functions, terminals, text)
        return lambda env: -inner(env)
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        op = _BINARY[type(node.op)]
        left = _node(node.left, functions, terminals, text)
        right = _node(node.right, functions, terminals, text)
        return lambda env: op(left(env), right(env))
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
            and node.func.id in functions and not node.keywords):
        fn = BY_NAME[node.func.id].scalar
        args = [_node(a, functions, terminals, text) for a in node.args]
        return lambda env: fn(*(a(env) for a in args))
    raise EmotError(f"expression {text!r}: {ast.unparse(node)!r} is not allowed")


class PortableController:
    """A controller built from a `best.json` alone, driving plain MuJoCo data."""

    def __init__(self, content: dict[str, Any], model: mujoco.MjModel):
        unknown = set(content["functions"]) - set(BY_NAME)
        if unknown:
            raise EmotError(f"controller uses functions this emot lacks: {sorted(unknown)}")
        self.terminals = content["terminals"]
        names = set(self.terminals)
        self.genes = [(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, g["actuator"]),
                       parse_expression(g["expression"], set(content["functions"]), names))
                      for g in content["genes"]]
        self.clip = {g["actuator"]: content["output_clipping"][g["actuator"]]
                     for g in content["genes"]}
        self.addresses = {}
        for name, t in self.terminals.items():
            if t["kind"] == "sensor":
                sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, t["sensor"])
                if sid < 0:
                    raise EmotError(f"the model has no sensor {t['sensor']!r}")
                self.addresses[name] = int(model.sensor_adr[sid]) + int(t["index"])

    def control(self, data: mujoco.MjData) -> None:
        """Read the terminals from `data`, write the clipped outputs to `data.ctrl`."""
        env = {n: (data.time if t["kind"] == "time" else data.sensordata[self.addresses[n]])
               for n, t in self.terminals.items()}
        env = {n: float(v) for n, v in env.items()}
        for (actuator, expr), lohi in zip(self.genes, self.clip.values(), strict=True):
            value = expr(env)
            data.ctrl[actuator] = np.clip(value, lohi[0], lohi[1]) if np.isfinite(value) else 0.0
