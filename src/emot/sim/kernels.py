"""Per-step bookkeeping of the closed loop, compiled: output checks, clipping, failure flags.

Each would be several numpy calls per physics step; together they were a visible share of
the controller overhead (benchmarks/rollout_overhead.py).
"""

from __future__ import annotations

import numba
import numpy as np

OK, NONFINITE_OUTPUT, NONFINITE_STATE, UNSTABLE = 0, 1, 2, 3


@numba.njit(cache=True)
def _finite(row):
    return np.isfinite(row).all()


@numba.njit(cache=True)
def apply_controls(out, lo, hi, status, failed_step, step, ctrl):
    """Clip outputs to [lo, hi] into ctrl for simulations still running; an output that is
    not finite flags its simulation. Returns the number newly flagged."""
    n, nu = out.shape
    flagged = 0
    for i in range(n):
        if status[i] != OK:
            continue
        if not _finite(out[i]):
            status[i] = NONFINITE_OUTPUT
            failed_step[i] = step
            flagged += 1
            continue
        for j in range(nu):
            ctrl[i, j] = min(max(out[i, j], lo[j]), hi[j])
    return flagged


@numba.njit(cache=True)
def check_state(qpos, qvel, warnings, bad, counts, status, failed_step, step):
    """Flag running simulations whose state is not finite or whose bad-value warning
    counters rose. Returns the number newly flagged."""
    flagged = 0
    for i in range(qpos.shape[0]):
        if status[i] != OK:
            continue
        total = 0
        for w in bad:
            total += warnings[i, w, 1]
        if total > counts[i]:
            counts[i] = total
            status[i] = UNSTABLE
            failed_step[i] = step
            flagged += 1
            continue
        if not (_finite(qpos[i]) and _finite(qvel[i])):
            status[i] = NONFINITE_STATE
            failed_step[i] = step
            flagged += 1
    return flagged
