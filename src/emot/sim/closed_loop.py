"""A population's closed loop inside MuJoCo's physics threads: one `Batch.rollout`.

Why: stepping a batch from Python costs one call per physics step (about 1.6 µs per
simulation per call more than `Batch.rollout`, measured) and the controller between steps as
much again (benchmarks/rollout_overhead.py). MuJoCo calls `mjcb_control` inside every
`mj_step`, after the position and velocity stages, in the batch's own threads; installed as a
compiled C function, it records the frame, reads the simulation's sensors, runs the policy and
writes `ctrl` there.

The policy is injected: this module knows MuJoCo, not what computes the controls. A caller
compiles a callback (a numba `cfunc`) that calls `begin`, then its own policy on `inputs` into
`outputs`, then `finish`; `emot.run.program_loop` is the one for GEP programs. Same result as
`emot.sim.rollout.rollout` with the same policy, bit for bit: at the callback of step c the
position and velocity sensors describe the state after c steps and the acceleration-stage
ones the step before, exactly what the Python loop reads after `Batch.step(stage=VEL)`. A
simulation that fails (a non-finite output, a MuJoCo warning) is stopped by MuJoCo and then
simulated again by the Python loop, so its flags and frames are the Python loop's too.

Everything the callback needs is one `CONTEXT` record, found through a process-wide slot (a
linker symbol, so a callback cached on disk finds it too); a simulation is found by the
address of its mjData (a probe `forward` with `time` set to each simulation's index fills the
table). MjData's fields are read at the offsets of `emot.sim.layout`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numba
import numpy as np
from mujoco.batch import Batch

from emot.sim import pointers
from emot.sim.hooks import control_callback
from emot.sim.kernels import NONFINITE_OUTPUT, OK
from emot.sim.layout import mjdata_offsets
from emot.sim.model import Character
from emot.sim.rollout import Policy, Recording, Trace, n_frames, rollout
from emot.threads import default_threads

RECORDABLE = ("sensordata", "qpos", "qvel", "xpos", "xquat")
RUNNING, PROBING, IDLE = 0, 1, 2  # CONTEXT.mode
DEFAULT_RECORDING = Recording()

CONTEXT = np.dtype([
    ("mode", np.int64),
    ("n_sim", np.int64),
    ("table", np.int64),  # -> int64[n_sim]: each simulation's mjData address
    ("order", np.int64),  # -> int64[n_sim]: the table's argsort, for a binary search
    ("status", np.int64),  # -> int8[n_sim]: emot.sim.kernels status
    ("failed", np.int64),  # -> int64[n_sim]: physics step of a failure
    ("counter", np.int64),  # -> int64[n_sim]: callbacks so far (= physics steps taken)
    ("interval", np.int64),  # physics steps per control step
    ("every", np.int64),  # physics steps per recorded frame
    ("n_frames", np.int64),
    ("n_steps", np.int64),
    ("times", np.int64),  # -> float64[n_sim, n_frames]
    ("o_time", np.int64), ("o_ctrl", np.int64), ("o_sensordata", np.int64),  # mjData offsets
    ("n_sensordata", np.int64),
    ("n_rec", np.int64),  # recorded fields
    ("rec_offset", np.int64, (len(RECORDABLE),)),  # mjData offset of each one's pointer
    ("rec_out", np.int64, (len(RECORDABLE),)),  # -> float64[n_sim, n_frames, width]
    ("rec_width", np.int64, (len(RECORDABLE),)),
    ("n_inputs", np.int64),  # t, then one sensordata channel each
    ("channels", np.int64),  # -> int64[n_inputs - 1]: sensordata index of each channel
    ("inputs", np.int64),  # -> float64[n_sim, n_inputs]
    ("n_outputs", np.int64),
    ("outputs", np.int64),  # -> float64[n_sim, n_outputs]
    ("lo", np.int64), ("hi", np.int64),  # -> float64[n_outputs]: ctrlrange
    ("policy", np.int64),  # -> the policy's own data
], align=True)

# Address of the running rollout's CONTEXT, 0 when none. Process-wide like mjcb_control
# itself, so it is written only while `control_callback` holds the hooks' lock.
_SLOT = np.zeros(1, np.int64)
context_address = pointers.external_int64("emot_closed_loop_context", _SLOT)
_context = pointers.record(CONTEXT)


@numba.njit(cache=True, inline="always")
def _field(base, offset, n):
    """The float64[n] array whose pointer sits at `base + offset` (an mjData field)."""
    return numba.carray(pointers.f64(numba.carray(pointers.i64(base + offset), 1)[0]), n)


@numba.njit(cache=True)
def _index(ctx, base):
    """The simulation whose mjData is at `base` (binary search of the sorted table), or -1."""
    n = ctx.n_sim
    table = numba.carray(pointers.i64(ctx.table), n)
    order = numba.carray(pointers.i64(ctx.order), n)
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) // 2
        if table[order[mid]] < base:
            lo = mid + 1
        else:
            hi = mid
    if lo == n or table[order[lo]] != base:  # another simulation of this process
        return -1
    return order[lo]


@numba.njit(cache=True)
def _record(ctx, base, p, frame, now):
    numba.carray(pointers.f64(ctx.times + 8 * (p * ctx.n_frames + frame)), 1)[0] = now
    for r in range(ctx.n_rec):
        width = ctx.rec_width[r]
        src = _field(base, ctx.rec_offset[r], width)
        dst = numba.carray(pointers.f64(ctx.rec_out[r] + 8 * width * (p * ctx.n_frames + frame)),
                           width)
        for j in range(width):
            dst[j] = src[j]


@numba.njit(cache=True)
def begin(address, base):
    """At a callback for the mjData at `base`: record the frame when one is due; if this is
    a control step, fill the simulation's `inputs` row and return its index, else -1."""
    ctx = numba.carray(_context(address), 1)[0]
    if ctx.mode == IDLE:
        return -1
    now = numba.carray(pointers.f64(base + ctx.o_time), 1)[0]
    if ctx.mode == PROBING:  # time holds the simulation's index during the probe
        k = np.int64(now)
        if 0 <= k < ctx.n_sim:
            numba.carray(pointers.i64(ctx.table), ctx.n_sim)[k] = base
        return -1
    p = _index(ctx, base)
    if p < 0 or numba.carray(pointers.i8(ctx.status), ctx.n_sim)[p] != OK:
        return -1
    counter = numba.carray(pointers.i64(ctx.counter), ctx.n_sim)
    c = counter[p]
    counter[p] = c + 1
    if c % ctx.every == 0 and c // ctx.every < ctx.n_frames:
        _record(ctx, base, p, c // ctx.every, now)
    if c >= ctx.n_steps or c % ctx.interval != 0:
        return -1
    x = inputs(address, p)
    sensors = _field(base, ctx.o_sensordata, ctx.n_sensordata)
    channels = numba.carray(pointers.i64(ctx.channels), ctx.n_inputs - 1)
    x[0] = now
    for k in range(1, ctx.n_inputs):
        x[k] = sensors[channels[k - 1]]
    return p


@numba.njit(cache=True)
def inputs(address, p):
    """Simulation p's inputs row: t, then the channels."""
    ctx = numba.carray(_context(address), 1)[0]
    return numba.carray(pointers.f64(ctx.inputs + 8 * ctx.n_inputs * p), ctx.n_inputs)


@numba.njit(cache=True)
def outputs(address, p):
    """Simulation p's outputs row, for the policy to fill."""
    ctx = numba.carray(_context(address), 1)[0]
    return numba.carray(pointers.f64(ctx.outputs + 8 * ctx.n_outputs * p), ctx.n_outputs)


@numba.njit(cache=True)
def policy_data(address):
    """The address of the policy's own data."""
    return numba.carray(_context(address), 1)[0].policy


@numba.njit(cache=True)
def finish(address, base, p):
    """Write simulation p's outputs, clipped, to `ctrl`; a non-finite output flags it and
    writes NaN, which MuJoCo flags (BADCTRL) and stops that simulation on."""
    ctx = numba.carray(_context(address), 1)[0]
    out = outputs(address, p)
    ctrl = _field(base, ctx.o_ctrl, ctx.n_outputs)
    for g in range(ctx.n_outputs):
        if not np.isfinite(out[g]):
            numba.carray(pointers.i8(ctx.status), ctx.n_sim)[p] = NONFINITE_OUTPUT
            step = numba.carray(pointers.i64(ctx.counter), ctx.n_sim)[p] - 1
            numba.carray(pointers.i64(ctx.failed), ctx.n_sim)[p] = step
            for j in range(ctx.n_outputs):
                ctrl[j] = np.nan
            return
    lo = numba.carray(pointers.f64(ctx.lo), ctx.n_outputs)
    hi = numba.carray(pointers.f64(ctx.hi), ctx.n_outputs)
    for g in range(ctx.n_outputs):
        ctrl[g] = min(max(out[g], lo[g]), hi[g])


Setup = Callable[[Batch, np.ndarray], None]  # (batch, the simulations' rows) -> None


@dataclass(frozen=True)
class CompiledPolicy:
    """What a closed loop runs: the compiled callback, the address of the policy's data
    (kept alive by `keep`), and the same policy as Python for any rows, the fallback."""

    callback: object  # a ctypes `void(const mjModel*, mjData*)` C function (cfunc.ctypes)
    data: int
    keep: object
    python: Callable[[np.ndarray], Policy]  # rows -> their Policy


def available(character: Character, recording: Recording) -> bool:
    """Whether this recording can run in the closed loop (else the Python loop runs it)."""
    return all(f in RECORDABLE for f in recording.fields) and mjdata_offsets() is not None


def _widths(m: mujoco.MjModel) -> dict[str, int]:
    return {"sensordata": m.nsensordata, "qpos": m.nq, "qvel": m.nv, "xpos": 3 * m.nbody,
            "xquat": 4 * m.nbody}


@dataclass
class _Buffers:
    """The arrays a CONTEXT points into, kept alive for the rollout."""

    n: int
    frames: int
    data: dict[str, np.ndarray]
    times: np.ndarray
    status: np.ndarray
    failed: np.ndarray
    counter: np.ndarray
    table: np.ndarray
    order: np.ndarray
    channels: np.ndarray
    inputs: np.ndarray
    outputs: np.ndarray
    lo: np.ndarray
    hi: np.ndarray


def _buffers(character: Character, n: int, frames: int, recording: Recording) -> _Buffers:
    widths = _widths(character.model)
    nu = character.model.nu
    return _Buffers(
        n, frames, {f: np.zeros((n, frames, widths[f])) for f in recording.fields},
        np.zeros((n, frames)), np.zeros(n, np.int8), np.full(n, -1, np.int64),
        np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64),
        np.ascontiguousarray(character.sensor_addresses, np.int64),
        np.zeros((n, len(character.channels))), np.zeros((n, nu)),
        np.ascontiguousarray(character.ctrlrange[:, 0], np.float64),
        np.ascontiguousarray(character.ctrlrange[:, 1], np.float64))


def _fill(ctx: np.ndarray, b: _Buffers, character: Character, n_steps: int,
          recording: Recording, control_interval: int, policy: int) -> None:
    offsets = mjdata_offsets()
    assert offsets is not None
    ctx["mode"] = PROBING
    ctx["n_sim"], ctx["n_frames"], ctx["n_steps"] = b.n, b.frames, n_steps
    ctx["interval"], ctx["every"] = control_interval, recording.every
    for name in ("table", "order", "status", "failed", "counter", "times", "channels",
                 "inputs", "outputs", "lo", "hi"):
        ctx[name] = getattr(b, name).ctypes.data
    ctx["o_time"], ctx["o_ctrl"] = offsets["time"], offsets["ctrl"]
    ctx["o_sensordata"], ctx["n_sensordata"] = offsets["sensordata"], character.model.nsensordata
    ctx["n_inputs"], ctx["n_outputs"] = b.inputs.shape[1], b.outputs.shape[1]
    ctx["n_rec"] = len(b.data)
    for r, (name, array) in enumerate(b.data.items()):
        ctx["rec_offset"][0, r] = offsets[name]
        ctx["rec_out"][0, r] = array.ctypes.data
        ctx["rec_width"][0, r] = array.shape[2]
    ctx["policy"] = policy


def closed_loop(character: Character, policy: CompiledPolicy, n_sim: int, n_steps: int,
                recording: Recording = DEFAULT_RECORDING, control_interval: int = 1,
                nthread: int | None = None, setup: Setup | None = None) -> Trace:
    """`n_sim` closed loops for `n_steps` physics steps inside MuJoCo's threads: the same
    Trace as `emot.sim.rollout.rollout` with `policy.python(all rows)`."""
    if not available(character, recording):
        return python_loop(character, policy, np.arange(n_sim), n_steps, recording,
                       control_interval, nthread, setup)
    b = _buffers(character, n_sim, n_frames(n_steps, recording.every), recording)
    ctx = np.zeros(1, CONTEXT)
    _fill(ctx, b, character, n_steps, recording, control_interval, policy.data)
    with control_callback(policy.callback):
        warned = _run(character, ctx, b, n_steps, nthread, setup)
    # A simulation MuJoCo stopped (a warning, a non-finite output) runs again in the Python
    # loop, which flags and freezes it exactly as a plain loop would.
    again = np.flatnonzero((b.status != OK) | warned | (b.counter != n_steps + 1))
    trace = Trace(b.times[0], b.data, b.status, b.failed, {})
    if again.size:
        trace = _splice(trace, again, python_loop(character, policy, again, n_steps, recording,
                                              control_interval, nthread, setup))
    m = character.model
    for name, shape in (("xpos", (m.nbody, 3)), ("xquat", (m.nbody, 4))):
        if name in trace.data:
            trace.data[name] = trace.data[name].reshape(n_sim, b.frames, *shape)
    ok = np.setdiff1d(np.arange(n_sim), again)
    return Trace(b.times[ok[0]] if ok.size else trace.time, trace.data, trace.status,
                 trace.failed_step, trace.warnings)


def _run(character: Character, ctx: np.ndarray, b: _Buffers, n_steps: int,
         nthread: int | None, setup: Setup | None) -> np.ndarray:
    """Probe, then roll out with the callback installed; which simulations MuJoCo warned."""
    batch = Batch(character.model, b.n, nthread=nthread or default_threads(), persistent=True)
    batch.reset()
    if setup is not None:
        setup(batch, np.arange(b.n))
    clock = batch.bind("time")
    start = clock.copy()
    _SLOT[0] = ctx.ctypes.data
    try:
        clock[:] = np.arange(b.n)  # the probe: each simulation tells its mjData's address
        batch.forward()
        ctx["mode"] = IDLE
        if not (b.table != 0).all() or np.unique(b.table).size != b.n:
            raise RuntimeError("the control callback did not find every simulation")
        b.order[:] = np.argsort(b.table, kind="stable")
        clock[:] = start
        batch.forward()  # the start state's derived fields, as after reset (+ setup)
        ctx["mode"] = RUNNING
        # one step more than asked: its callback records the last frame
        batch.rollout(n_steps + 1, record=(int(mujoco.mjtState.mjSTATE_TIME),))
    finally:
        _SLOT[0] = 0
    return np.asarray(batch.warning)[:, :, 1].sum(axis=1) > 0


def _splice(trace: Trace, rows: np.ndarray, sub: Trace) -> Trace:
    for name, array in trace.data.items():
        array[rows] = sub.data[name].reshape(rows.size, *array.shape[1:])
    trace.status[rows] = sub.status
    trace.failed_step[rows] = sub.failed_step
    warnings = {int(rows[i]): text for i, text in sub.warnings.items()}
    return Trace(sub.time, trace.data, trace.status, trace.failed_step, warnings)


def python_loop(character: Character, policy: CompiledPolicy, rows: np.ndarray, n_steps: int,
            recording: Recording, control_interval: int, nthread: int | None,
            setup: Setup | None) -> Trace:
    """These rows through the Python loop (`emot.sim.rollout`): the oracle and the fallback."""
    return rollout(character, policy.python(rows), rows.size, n_steps, recording,
                   control_interval, nthread, None if setup is None else lambda b: setup(b, rows))
