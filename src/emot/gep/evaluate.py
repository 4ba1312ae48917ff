"""The hot kernel: all programs of a population on a batch of inputs, in one call.

Two shapes of input cover every use:
- `evaluate_each`: each individual has its own inputs `[P, C]` (a controller reads its own
  simulation's sensors) and every gene gives one output `[P, G]`;
- `evaluate_cases`: all individuals share fitness cases `[N, C]` (symbolic regression), giving
  `[P, G, N]`.
The scalar definitions come from the primitive table; `_apply` only dispatches on opcodes.
"""

from __future__ import annotations

import numba
import numpy as np

from emot.gep.karva import CONSTANT, VARIABLE, Programs
from emot.gep.primitives import BY_NAME

_ADD = numba.njit(BY_NAME["add"].scalar)
_SUB = numba.njit(BY_NAME["sub"].scalar)
_MUL = numba.njit(BY_NAME["mul"].scalar)
_DIV = numba.njit(BY_NAME["div"].scalar)
_SQRT = numba.njit(BY_NAME["sqrt"].scalar)
_IFNEG = numba.njit(BY_NAME["ifneg"].scalar)
_NEG = numba.njit(BY_NAME["neg"].scalar)
_ABS = numba.njit(BY_NAME["abs"].scalar)
_MIN = numba.njit(BY_NAME["min"].scalar)
_MAX = numba.njit(BY_NAME["max"].scalar)
_SIN = numba.njit(BY_NAME["sin"].scalar)
_COS = numba.njit(BY_NAME["cos"].scalar)
_TANH = numba.njit(BY_NAME["tanh"].scalar)
_EXP = numba.njit(BY_NAME["exp"].scalar)
_LOG = numba.njit(BY_NAME["log"].scalar)
_SQ = numba.njit(BY_NAME["sq"].scalar)
_AQ = numba.njit(BY_NAME["aq"].scalar)


@numba.njit(cache=True, inline="always")
def apply(op, a, b, c):
    """Primitive `op` (its opcode) on arguments a, b, c (extra ones ignored)."""
    if op == 0:
        return _ADD(a, b)
    if op == 1:
        return _SUB(a, b)
    if op == 2:
        return _MUL(a, b)
    if op == 3:
        return _DIV(a, b)
    if op == 4:
        return _SQRT(a)
    if op == 5:
        return _IFNEG(a, b, c)
    if op == 6:
        return _NEG(a)
    if op == 7:
        return _ABS(a)
    if op == 8:
        return _MIN(a, b)
    if op == 9:
        return _MAX(a, b)
    if op == 10:
        return _SIN(a)
    if op == 11:
        return _COS(a)
    if op == 12:
        return _TANH(a)
    if op == 13:
        return _EXP(a)
    if op == 14:
        return _LOG(a)
    if op == 15:
        return _SQ(a)
    if op == 16:
        return _AQ(a, b)
    return np.nan


@numba.njit(cache=True)
def eval_one(op, arg, value, size, x, buf):
    """One gene's program (level order, `size` nodes) on inputs `x`; `buf` holds at least
    size + 3 floats. Children follow their parent, so the last node is computed first."""
    for i in range(size - 1, -1, -1):
        k = op[i]
        if k == VARIABLE:
            buf[i] = x[arg[i]]
        elif k == CONSTANT:
            buf[i] = value[i]
        else:
            c = arg[i]
            buf[i] = apply(k, buf[c], buf[c + 1], buf[c + 2])
    return buf[0]


@numba.njit(cache=True)
def _each(op, arg, value, size, inputs, out):
    n_pop, n_genes, length = op.shape
    buf = np.empty(length + 3)
    for p in range(n_pop):
        for g in range(n_genes):
            out[p, g] = eval_one(op[p, g], arg[p, g], value[p, g], size[p, g], inputs[p], buf)


@numba.njit(cache=True)
def case_work(cases, length):
    """`gene_cases`' buffers for fitness cases `[N, C]` and genes of `length` symbols: the
    work rows `[C + length + 3, N]`, the cases' columns first (a terminal's values side by
    side), and the row map, every node on a row of its own until a gene says otherwise."""
    n_columns = cases.shape[1]
    work = np.empty((n_columns + length + 3, cases.shape[0]))
    work[:n_columns] = cases.T
    row = np.arange(n_columns, n_columns + length + 3).astype(np.int64)
    return work, row


@numba.njit(cache=True)
def _cases(op, arg, value, size, cases, out):
    """Every gene on every case, node by node over all the cases at once (`gene_cases`)."""
    n_pop, n_genes, length = op.shape
    work, row = case_work(cases, length)
    for p in range(n_pop):
        for g in range(n_genes):
            gene_cases(op[p, g], arg[p, g], value[p, g], size[p, g], work, row, out[p, g])


@numba.njit(cache=True)
def gene_cases(o, a, value, size, work, row, out):
    """One gene's program on every case: one dispatch per node, then each primitive's own
    loop over the cases. The same scalar functions as `eval_one`, so the same bits.
    `work` and `row` come from `case_work` (allocated once by the caller). A terminal is
    read from its column where it lies (`row[i]` names the row holding node i's values):
    copying it would cost as much as the arithmetic, half the nodes being terminals
    (benchmarks/case_kernel.py). Rows are indexed in place, never sliced: a slice is a new
    array view whose reference counting cost more than a small problem's arithmetic."""
    n = work.shape[1]
    base = work.shape[0] - row.shape[0]  # the first node row, after the columns
    for i in range(size - 1, -1, -1):
        k = o[i]
        c = a[i]
        if k == VARIABLE:
            row[i] = c
            continue
        r = base + i
        row[i] = r
        if k == CONSTANT:
            x = value[i]
            for j in range(n):
                work[r, j] = x
            continue
        x, y, z = row[c], row[c + 1], row[c + 2]
        if k == 0:
            for j in range(n):
                work[r, j] = _ADD(work[x, j], work[y, j])
        elif k == 1:
            for j in range(n):
                work[r, j] = _SUB(work[x, j], work[y, j])
        elif k == 2:
            for j in range(n):
                work[r, j] = _MUL(work[x, j], work[y, j])
        elif k == 3:
            for j in range(n):
                work[r, j] = _DIV(work[x, j], work[y, j])
        elif k == 5:
            for j in range(n):
                work[r, j] = _IFNEG(work[x, j], work[y, j], work[z, j])
        else:
            for j in range(n):
                work[r, j] = apply(k, work[x, j], work[y, j], work[z, j])
    top = row[0]
    for j in range(n):
        out[j] = work[top, j]


def evaluate_each(programs: Programs, inputs: np.ndarray, out: np.ndarray | None = None
                  ) -> np.ndarray:
    """Outputs `[P, G]` of every gene, each individual on its own inputs `[P, C]`."""
    n_pop, n_genes = programs.shape
    if inputs.shape[0] != n_pop:
        raise ValueError(f"inputs have {inputs.shape[0]} rows for {n_pop} individuals")
    if out is None:
        out = np.empty((n_pop, n_genes))
    _each(programs.op, programs.arg, programs.value, programs.size,
          np.ascontiguousarray(inputs, dtype=np.float64), out)
    return out


def evaluate_cases(programs: Programs, cases: np.ndarray) -> np.ndarray:
    """Outputs `[P, G, N]` of every gene on shared fitness cases `[N, C]`."""
    n_pop, n_genes = programs.shape
    cases = np.ascontiguousarray(np.atleast_2d(cases), dtype=np.float64)
    out = np.empty((n_pop, n_genes, cases.shape[0]))
    _cases(programs.op, programs.arg, programs.value, programs.size, cases, out)
    return out


@numba.njit(cache=True)
def _link(outputs, opcode, linked):
    n_pop, n_genes, n_cases = outputs.shape
    for p in range(n_pop):
        for j in range(n_cases):
            acc = outputs[p, 0, j]
            for g in range(1, n_genes):
                acc = apply(opcode, acc, outputs[p, g, j], 0.0)
            linked[p, j] = acc


def link(outputs: np.ndarray, opcode: int) -> np.ndarray:
    """Genes linked left to right by a binary primitive: `[P, G, N]` -> `[P, N]`."""
    linked = np.empty((outputs.shape[0], outputs.shape[2]))
    _link(np.ascontiguousarray(outputs), opcode, linked)
    return linked
