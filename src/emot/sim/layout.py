"""Byte offsets of MjData's fields, from MuJoCo's own description of its structs.

The compiled closed loop reads a simulation's fields through the bare `mjData*` MuJoCo hands
its control callback. The offsets come from `mujoco.introspect` (generated from the C headers
of the installed MuJoCo) laid out by ctypes with C's rules, and are then checked against a real
MjData: `time` must read back and every pointer must be the array the bindings show. Nothing is
read outside the struct; if a check fails the closed loop is unavailable and rollouts take the
Python loop (same result, slower).
"""

from __future__ import annotations

import ctypes
import functools

import mujoco
import numpy as np

POINTER_FIELDS = ("ctrl", "sensordata", "qpos", "qvel", "xpos", "xquat")
# every POINTER_FIELDS array non-empty, so that each pointer can be checked
_PROBE = """<mujoco><worldbody><body><joint name="j" type="hinge"/><geom size=".1"/></body>
</worldbody><actuator><motor joint="j"/></actuator><sensor><jointpos joint="j"/></sensor>
</mujoco>"""
_VALUES = {"int": ctypes.c_int, "mjtNum": ctypes.c_double, "mjtSize": ctypes.c_int64,
           "size_t": ctypes.c_size_t, "uint64_t": ctypes.c_uint64, "uintptr_t": ctypes.c_size_t,
           "mjtBool": ctypes.c_ubyte, "mjtByte": ctypes.c_ubyte, "float": ctypes.c_float,
           "char": ctypes.c_char, "void": None}


def _ctype(node):
    from mujoco.introspect import ast_nodes

    if isinstance(node, ast_nodes.PointerType):
        return ctypes.c_void_p
    if isinstance(node, ast_nodes.ArrayType):
        inner = _ctype(node.inner_type)
        for extent in reversed(node.extents):
            inner = inner * extent
        return inner
    if node.name in _VALUES and _VALUES[node.name] is not None:
        return _VALUES[node.name]
    return _struct(node.name)


@functools.cache
def _struct(name: str) -> type[ctypes.Structure]:
    from mujoco.introspect import structs

    fields = [(f.name, _ctype(f.type)) for f in structs.STRUCTS[name].fields]
    return type(name, (ctypes.Structure,), {"_fields_": fields})


@functools.cache
def mjdata_offsets() -> dict[str, int] | None:
    """{field: byte offset in mjData} for `time` and POINTER_FIELDS, or None when the layout
    cannot be trusted (an unknown field type, or a check against a real MjData failed)."""
    try:
        layout = _struct("mjData")
    except (KeyError, TypeError, AttributeError, ImportError):
        return None
    offsets = {name: getattr(layout, name).offset for name in ("time", *POINTER_FIELDS)}
    data = mujoco.MjData(mujoco.MjModel.from_xml_string(_PROBE))
    data.time = 4321.123456789
    # `_address` is the bindings' mjData* (tested by MuJoCo's own bindings_test); only the
    # struct's own bytes are read
    struct = layout.from_address(data._address)
    if struct.time != data.time:
        return None
    # Every array the bindings show inside the data's buffer must sit where the layout says
    # (arena arrays are set only during a step): one wrong offset shifts its neighbours
    # too, so this checks the layout as a whole, not field by field.
    start, end = struct.buffer, struct.buffer + struct.nbuffer
    checked = 0
    for name, kind in layout._fields_:
        array = getattr(data, name, None)
        if (kind is ctypes.c_void_p and isinstance(array, np.ndarray) and array.size
                and start <= array.ctypes.data < end):
            if getattr(struct, name) != array.ctypes.data:
                return None
            checked += 1
    if checked < 40 or any(getattr(struct, n) != getattr(data, n).ctypes.data
                           for n in POINTER_FIELDS):
        return None
    return offsets


def field_pointer(data: mujoco.MjData, name: str) -> int:
    """Where MjData field `name`'s array lives, read through the offsets (for tests)."""
    offsets = mjdata_offsets()
    assert offsets is not None
    return int(np.frombuffer((ctypes.c_char * 8).from_address(data._address + offsets[name]),
                             np.uint64)[0])
