"""GEP controllers inside MuJoCo's physics threads: a population's closed loop as one
`Batch.rollout`.

Why: stepping a batch from Python costs one call per physics step (about 1.6 µs per
simulation per call more than `Batch.rollout`, measured) and the controller between steps as
much again (benchmarks/rollout_overhead.py). MuJoCo calls `mjcb_control` inside every
`mj_step`, after the position and velocity stages, in the batch's own threads; installed as a
compiled C function (a numba cfunc), it records the frame, reads the simulation's sensors,
evaluates its programs and writes `ctrl` there.

Same result as `emot.sim.rollout` driven by `emot.gep.evaluate.evaluate_each`, bit for bit
(tested): at the callback of step c the position and velocity sensors describe the state
after c steps and the acceleration-stage ones the step before, exactly what the Python loop
reads after `Batch.step(stage=VEL)`. A simulation that fails (a non-finite output, a MuJoCo
warning) is stopped by MuJoCo and then simulated again by the Python loop, so its flags and
frames are the Python loop's too; failures are rare, so this costs nothing in practice.

The callback finds the running rollout's context through a slot at a fixed address, and its
simulation by the address of its mjData (a probe `forward` with `time` set to each
simulation's index fills the table). It reads MjData fields at byte offsets found by probing a
real MjData of the model. A recording of other fields goes through the Python loop.
"""

from __future__ import annotations

import ctypes
import functools
import threading
from collections.abc import Callable

import mujoco
import numba
import numpy as np
from mujoco.batch import Batch
from numba import types
from numba.extending import intrinsic

from emot.gep.evaluate import apply, evaluate_each
from emot.gep.karva import Programs
from emot.sim.kernels import NONFINITE_OUTPUT, OK
from emot.sim.model import Character
from emot.sim.rollout import (
    Recording,
    Trace,
    default_threads,
    mujoco_warnings_as_data,
    n_frames,
    rollout,
)

RECORDABLE = ("sensordata", "qpos", "qvel", "xpos", "xquat")
_FIELDS = ("time", "ctrl", *RECORDABLE)
# MuJoCo's control callback is process-global, so one native rollout runs at a time per
# process; the callback finds that rollout's context through a slot at a fixed address.
_CALLBACK_LOCK = threading.Lock()
_SLOT = np.zeros(1, np.int64)  # address of the running rollout's context, 0 when none

# context layout (an int64 array)
(MODE, N_SIM, DATA, OP, ARG, VALUE, SIZE, N_GENES, LENGTH, ADDRESSES, N_CHANNELS, LO, HI,
 STATUS, FAILED, COUNTER, INTERVAL, EVERY, N_FRAMES, N_STEPS, SCRATCH, WIDTH, TIMES, N_SENSORS,
 N_REC, ORDER) = range(26)
REC0 = 26  # then, per recorded field: kind (index into RECORDABLE), output address, width
CONTEXT_LENGTH = REC0 + 3 * len(RECORDABLE)
RUNNING, PROBING, IDLE = 0, 1, 2  # ctx[MODE]


def _pointer_cast(numba_type: types.Type):
    """An intrinsic turning an integer address into a typed pointer (for numba.carray)."""
    @intrinsic
    def cast(typingctx, address):
        sig = types.CPointer(numba_type)(types.int64)

        def codegen(context, builder, signature, args):
            return builder.inttoptr(args[0], context.get_value_type(signature.return_type))
        return sig, codegen
    return cast


_f64 = _pointer_cast(types.float64)
_i64 = _pointer_cast(types.int64)
_i32 = _pointer_cast(types.int32)
_i8 = _pointer_cast(types.int8)


@intrinsic
def _address(typingctx, pointer):
    sig = types.int64(types.voidptr)

    def codegen(context, builder, signature, args):
        return builder.ptrtoint(args[0], context.get_value_type(types.int64))
    return sig, codegen


def offsets(model: mujoco.MjModel) -> tuple[int, ...] | None:
    """Byte offsets in mjData of `time` and of the pointers of the other _FIELDS, found by
    probing an MjData of `model`; None if one cannot be located."""
    data = mujoco.MjData(model)
    data.time = 4321.123456789
    targets = [np.float64(data.time).view(np.int64)]
    targets += [getattr(data, name).ctypes.data for name in _FIELDS[1:]]
    page = 4096
    start = data._address
    end = (start // page + 1) * page
    # Read page by page and stop once every field is found: every page read then holds a
    # byte of the struct, so the scan never leaves mapped memory.
    while end - start < 1 << 20:
        words = np.frombuffer((ctypes.c_char * ((end - start) // 8 * 8)).from_address(start),
                              np.int64)
        hits = [np.flatnonzero(words == t) for t in targets]
        if all(h.size for h in hits):
            # An empty neighbouring array can share a pointer value; probing with the very
            # model to be simulated makes any hit right for it.
            return tuple(int(h[0]) * 8 for h in hits)
        end += page
    return None


@functools.cache
def _callback(offs: tuple[int, ...]):
    """The compiled control callback for these field offsets (compiled once per process)."""
    o_time, o_ctrl = offs[0], offs[1]
    o_rec = offs[2:]
    slot = _SLOT.ctypes.data

    def field(base, offset, n):
        return numba.carray(_f64(numba.carray(_i64(base + offset), 1)[0]), n)

    field = numba.njit(inline="always")(field)

    @numba.cfunc(types.void(types.voidptr, types.voidptr), nopython=True)
    def control(m, d):
        address = numba.carray(_i64(slot), 1)[0]
        if address == 0:
            return
        ctx = numba.carray(_i64(address), CONTEXT_LENGTH)
        base = _address(d)
        n = ctx[N_SIM]
        table = numba.carray(_i64(ctx[DATA]), n)  # each simulation's mjData address
        now = numba.carray(_f64(base + o_time), 1)[0]
        if ctx[MODE] == IDLE:
            return
        if ctx[MODE] == PROBING:  # time holds the simulation's index during the probe
            k = np.int64(now)
            if 0 <= k < n:
                table[k] = base
            return
        # the simulation's index: binary search of its address in the sorted table
        order = numba.carray(_i64(ctx[ORDER]), n)
        lo_k, hi_k = 0, n
        while lo_k < hi_k:
            mid = (lo_k + hi_k) // 2
            if table[order[mid]] < base:
                lo_k = mid + 1
            else:
                hi_k = mid
        if lo_k == n or table[order[lo_k]] != base:  # another simulation of this process
            return
        p = order[lo_k]
        status = numba.carray(_i8(ctx[STATUS]), n)
        if status[p] != OK:
            return
        counter = numba.carray(_i64(ctx[COUNTER]), n)
        c = counter[p]
        counter[p] = c + 1
        every, frames = ctx[EVERY], ctx[N_FRAMES]
        if c % every == 0 and c // every < frames:
            frame = c // every
            numba.carray(_f64(ctx[TIMES] + 8 * (p * frames + frame)), 1)[0] = now
            for r in range(ctx[N_REC]):
                kind, out, width = ctx[REC0 + 3 * r], ctx[REC0 + 3 * r + 1], ctx[REC0 + 3 * r + 2]
                src = field(base, o_rec[kind], width)
                dst = numba.carray(_f64(out + 8 * width * (p * frames + frame)), width)
                for j in range(width):
                    dst[j] = src[j]
        if c >= ctx[N_STEPS] or c % ctx[INTERVAL] != 0:
            return
        n_genes, length, n_ch, width = ctx[N_GENES], ctx[LENGTH], ctx[N_CHANNELS], ctx[WIDTH]
        scratch = numba.carray(_f64(ctx[SCRATCH] + 8 * width * p), width)
        x = scratch[:n_ch]
        buf = scratch[n_ch:n_ch + length + 3]
        outs = scratch[n_ch + length + 3:]
        sensors = field(base, o_rec[0], ctx[N_SENSORS])
        addresses = numba.carray(_i64(ctx[ADDRESSES]), n_ch)
        x[0] = now
        for k in range(1, n_ch):
            x[k] = sensors[addresses[k - 1]]
        cells = n_genes * length
        op = numba.carray(_i32(ctx[OP] + 4 * cells * p), cells)
        arg = numba.carray(_i32(ctx[ARG] + 4 * cells * p), cells)
        value = numba.carray(_f64(ctx[VALUE] + 8 * cells * p), cells)
        size = numba.carray(_i32(ctx[SIZE] + 4 * n_genes * p), n_genes)
        finite = True
        for g in range(n_genes):  # emot.gep.evaluate._each, for one individual
            row = g * length
            for i in range(size[g] - 1, -1, -1):
                k = op[row + i]
                if k == -1:
                    buf[i] = x[arg[row + i]]
                elif k == -2:
                    buf[i] = value[row + i]
                else:
                    a = arg[row + i]
                    buf[i] = apply(k, buf[a], buf[a + 1], buf[a + 2])
            outs[g] = buf[0]
            finite = finite and np.isfinite(buf[0])
        ctrl = field(base, o_ctrl, n_genes)
        if not finite:
            status[p] = NONFINITE_OUTPUT
            numba.carray(_i64(ctx[FAILED]), n)[p] = c
            for g in range(n_genes):
                ctrl[g] = np.nan  # MuJoCo flags it (BADCTRL) and stops this simulation
            return
        lo = numba.carray(_f64(ctx[LO]), n_genes)
        hi = numba.carray(_f64(ctx[HI]), n_genes)
        for g in range(n_genes):
            ctrl[g] = min(max(outs[g], lo[g]), hi[g])

    return control


Setup = Callable[[Batch, np.ndarray], None]  # (batch, the simulations' rows) -> None
DEFAULT_RECORDING = Recording()


def available(character: Character, recording: Recording) -> bool:
    """Whether this rollout can run natively (else `rollout_programs` uses the Python loop)."""
    return all(f in RECORDABLE for f in recording.fields) and offsets(character.model) is not None


def _widths(m: mujoco.MjModel) -> dict[str, int]:
    return {"sensordata": m.nsensordata, "qpos": m.nq, "qvel": m.nv, "xpos": 3 * m.nbody,
            "xquat": 4 * m.nbody}


def rollout_programs(character: Character, programs: Programs, n_steps: int,
                     recording: Recording = DEFAULT_RECORDING, control_interval: int = 1,
                     nthread: int | None = None, setup: Setup | None = None) -> Trace:
    """Each row of `programs` drives one simulation for `n_steps` physics steps: the same
    Trace as `emot.sim.rollout.rollout` with `evaluate_each` as the policy."""
    offs = offsets(character.model) if all(f in RECORDABLE for f in recording.fields) else None
    if offs is None:
        return rollout_python(character, programs, n_steps, recording, control_interval,
                              nthread, setup)
    n, n_genes = programs.shape
    length = programs.op.shape[2]
    frames = n_frames(n_steps, recording.every)
    widths = _widths(character.model)
    data = {f: np.zeros((n, frames, widths[f])) for f in recording.fields}
    times = np.zeros((n, frames))
    status = np.zeros(n, np.int8)
    failed = np.full(n, -1, np.int64)
    counter = np.zeros(n, np.int64)
    table = np.zeros(n, np.int64)
    order = np.zeros(n, np.int64)
    n_channels = len(character.channels)
    width = n_channels + length + 3 + n_genes
    scratch = np.zeros((n, width))
    op = np.ascontiguousarray(programs.op, np.int32)
    arg = np.ascontiguousarray(programs.arg, np.int32)
    value = np.ascontiguousarray(programs.value, np.float64)
    size = np.ascontiguousarray(programs.size, np.int32)
    addresses = np.ascontiguousarray(character.sensor_addresses, np.int64)
    lo = np.ascontiguousarray(character.ctrlrange[:, 0], np.float64)
    hi = np.ascontiguousarray(character.ctrlrange[:, 1], np.float64)
    ctx = np.zeros(CONTEXT_LENGTH, np.int64)
    for slot, v in ((MODE, PROBING), (N_SIM, n), (DATA, table.ctypes.data),
                    (OP, op.ctypes.data), (ARG, arg.ctypes.data), (VALUE, value.ctypes.data),
                    (SIZE, size.ctypes.data), (N_GENES, n_genes), (LENGTH, length),
                    (ADDRESSES, addresses.ctypes.data), (N_CHANNELS, n_channels),
                    (LO, lo.ctypes.data), (HI, hi.ctypes.data), (STATUS, status.ctypes.data),
                    (FAILED, failed.ctypes.data), (COUNTER, counter.ctypes.data),
                    (INTERVAL, control_interval), (EVERY, recording.every),
                    (N_FRAMES, frames), (N_STEPS, n_steps), (SCRATCH, scratch.ctypes.data),
                    (WIDTH, width), (TIMES, times.ctypes.data),
                    (N_SENSORS, character.model.nsensordata), (N_REC, len(data)),
                    (ORDER, order.ctypes.data)):
        ctx[slot] = v
    for r, (name, array) in enumerate(data.items()):
        ctx[REC0 + 3 * r:REC0 + 3 * r + 3] = (RECORDABLE.index(name), array.ctypes.data,
                                              widths[name])
    control = _callback(offs)
    with mujoco_warnings_as_data(), _CALLBACK_LOCK:
        batch = Batch(character.model, n, nthread=nthread or default_threads(),
                      persistent=True)
        batch.reset()
        if setup is not None:
            setup(batch, np.arange(n))
        clock = batch.bind("time")
        start = clock.copy()
        previous = mujoco.get_mjcb_control()
        _SLOT[0] = ctx.ctypes.data
        mujoco.set_mjcb_control(control.ctypes)
        try:
            clock[:] = np.arange(n)  # the probe: each simulation tells its mjData's address
            batch.forward()
            ctx[MODE] = IDLE
            if not (table != 0).all() or np.unique(table).size != n:
                raise RuntimeError("the control callback did not find every simulation")
            order[:] = np.argsort(table, kind="stable")
            clock[:] = start
            batch.forward()  # the start state's derived fields, as after reset (+ setup)
            ctx[MODE] = RUNNING
            # one step more than asked: its callback records the last frame
            batch.rollout(n_steps + 1, record=(int(mujoco.mjtState.mjSTATE_TIME),))
        finally:
            mujoco.set_mjcb_control(previous)
            _SLOT[0] = 0
        warned = np.asarray(batch.warning)[:, :, 1].sum(axis=1) > 0
    # A simulation MuJoCo stopped (a warning, a non-finite output) runs again in the Python
    # loop, which flags and freezes it exactly as a plain loop would.
    again = np.flatnonzero((status != OK) | warned | (counter != n_steps + 1))
    trace = Trace(times[0], data, status, failed, {})
    if again.size:
        trace = _splice(trace, again, _python(character, programs, again, n_steps, recording,
                                              control_interval, nthread, setup))
    m = character.model
    for name, shape in (("xpos", (m.nbody, 3)), ("xquat", (m.nbody, 4))):
        if name in trace.data:
            trace.data[name] = trace.data[name].reshape(n, frames, *shape)
    ok = np.setdiff1d(np.arange(n), again)
    return Trace(times[ok[0]] if ok.size else trace.time, trace.data, trace.status,
                 trace.failed_step, trace.warnings)


def _splice(trace: Trace, rows: np.ndarray, sub: Trace) -> Trace:
    for name, array in trace.data.items():
        array[rows] = sub.data[name].reshape(rows.size, *array.shape[1:])
    trace.status[rows] = sub.status
    trace.failed_step[rows] = sub.failed_step
    warnings = {int(rows[i]): text for i, text in sub.warnings.items()}
    return Trace(sub.time, trace.data, trace.status, trace.failed_step, warnings)


def rollout_python(character: Character, programs: Programs, n_steps: int,
                   recording: Recording = DEFAULT_RECORDING, control_interval: int = 1,
                   nthread: int | None = None, setup: Setup | None = None) -> Trace:
    """The same rollout through the Python loop (`emot.sim.rollout`): the oracle."""
    return _python(character, programs, np.arange(programs.shape[0]), n_steps, recording,
                   control_interval, nthread, setup)


def _python(character: Character, programs: Programs, rows: np.ndarray, n_steps: int,
            recording: Recording, control_interval: int, nthread: int | None,
            setup: Setup | None) -> Trace:
    sub = Programs(programs.op[rows], programs.arg[rows], programs.value[rows],
                   programs.size[rows])

    def policy(inputs: np.ndarray, out: np.ndarray) -> None:
        evaluate_each(sub, inputs, out)

    return rollout(character, policy, rows.size, n_steps, recording, control_interval,
                   nthread, None if setup is None else lambda b: setup(b, rows))
