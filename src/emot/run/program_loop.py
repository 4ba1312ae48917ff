"""GEP programs as the policy of the compiled closed loop (`emot.sim.closed_loop`).

Each simulation runs one individual: every control step its genes' programs are evaluated
with `emot.gep.evaluate.eval_one` (the kernel the Python loop runs too) on the simulation's
inputs. The callback is compiled once and cached on disk with the engine's kernels, so a
process after the first pays no compile.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from numba import types

from emot.gep.evaluate import eval_one, evaluate_each
from emot.gep.karva import Programs
from emot.sim import closed_loop, pointers
from emot.sim.closed_loop import DEFAULT_RECORDING, CompiledPolicy, Setup
from emot.sim.model import Character
from emot.sim.rollout import Policy, Recording, Trace

PROGRAMS = np.dtype([
    ("op", np.int64),  # -> int32[n_sim, n_genes, length]
    ("arg", np.int64),  # -> int32[n_sim, n_genes, length]
    ("value", np.int64),  # -> float64[n_sim, n_genes, length]
    ("size", np.int64),  # -> int32[n_sim, n_genes]
    ("n_genes", np.int64),
    ("length", np.int64),
    ("buffer", np.int64),  # -> float64[n_sim, length + 3]: each simulation's scratch
], align=True)
_programs = pointers.record(PROGRAMS)


@numba.njit(cache=True)
def _evaluate(address, p, x, out):
    """Simulation p's programs on its inputs `x` into `out` (one output per gene)."""
    pr = numba.carray(_programs(address), 1)[0]
    n_genes, length = pr.n_genes, pr.length
    cells = n_genes * length
    op = numba.carray(pointers.i32(pr.op + 4 * cells * p), (n_genes, length))
    arg = numba.carray(pointers.i32(pr.arg + 4 * cells * p), (n_genes, length))
    value = numba.carray(pointers.f64(pr.value + 8 * cells * p), (n_genes, length))
    size = numba.carray(pointers.i32(pr.size + 4 * n_genes * p), n_genes)
    buf = numba.carray(pointers.f64(pr.buffer + 8 * (length + 3) * p), length + 3)
    for g in range(n_genes):
        out[g] = eval_one(op[g], arg[g], value[g], size[g], x, buf)


@numba.cfunc(types.void(types.voidptr, types.voidptr), cache=True)
def _control(m, d):
    address = closed_loop.context_address()
    if address == 0:
        return
    base = pointers.address_of(d)
    p = closed_loop.begin(address, base)
    if p < 0:
        return
    _evaluate(closed_loop.policy_data(address), p, closed_loop.inputs(address, p),
              closed_loop.outputs(address, p))
    closed_loop.finish(address, base, p)


@dataclass(frozen=True)
class _Arrays:
    op: np.ndarray
    arg: np.ndarray
    value: np.ndarray
    size: np.ndarray
    buffer: np.ndarray
    record: np.ndarray


def compiled(programs: Programs) -> CompiledPolicy:
    """`programs` (one row per simulation) as a policy of the closed loop."""
    n, n_genes = programs.shape
    length = programs.op.shape[2]
    arrays = _Arrays(np.ascontiguousarray(programs.op, np.int32),
                     np.ascontiguousarray(programs.arg, np.int32),
                     np.ascontiguousarray(programs.value, np.float64),
                     np.ascontiguousarray(programs.size, np.int32),
                     np.zeros((n, length + 3)), np.zeros(1, PROGRAMS))
    for name in ("op", "arg", "value", "size", "buffer"):
        arrays.record[name] = getattr(arrays, name).ctypes.data
    arrays.record["n_genes"], arrays.record["length"] = n_genes, length

    def python(rows: np.ndarray) -> Policy:
        sub = Programs(programs.op[rows], programs.arg[rows], programs.value[rows],
                       programs.size[rows])
        return lambda inputs, out: evaluate_each(sub, inputs, out)

    return CompiledPolicy(_control.ctypes, arrays.record.ctypes.data, arrays, python)


def rollout_programs(character: Character, programs: Programs, n_steps: int,
                     recording: Recording = DEFAULT_RECORDING, control_interval: int = 1,
                     nthread: int | None = None, setup: Setup | None = None) -> Trace:
    """Each row of `programs` drives one simulation for `n_steps` physics steps, inside
    MuJoCo's threads when the recording allows: the same Trace as `rollout_python`."""
    return closed_loop.closed_loop(character, compiled(programs), programs.shape[0], n_steps,
                                   recording, control_interval, nthread, setup)


def rollout_python(character: Character, programs: Programs, n_steps: int,
                   recording: Recording = DEFAULT_RECORDING, control_interval: int = 1,
                   nthread: int | None = None, setup: Setup | None = None) -> Trace:
    """The same rollout through the Python loop (`emot.sim.rollout`): the oracle."""
    n = programs.shape[0]
    return closed_loop.python_loop(character, compiled(programs), np.arange(n), n_steps,
                                   recording, control_interval, nthread, setup)
