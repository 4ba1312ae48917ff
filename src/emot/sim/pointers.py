"""Raw addresses as typed values inside compiled code (numba intrinsics).

The closed loop runs as a C callback that MuJoCo calls with bare `mjModel*` / `mjData*`
pointers; these turn addresses (int64) into typed pointers for `numba.carray`, and back.
"""

from __future__ import annotations

import numba
import numpy as np
from llvmlite import binding, ir
from numba import types
from numba.extending import intrinsic


def _cast_to(numba_type: types.Type):
    """An intrinsic turning an integer address into a pointer to `numba_type`."""
    @intrinsic
    def cast(typingctx, address):
        sig = types.CPointer(numba_type)(types.int64)

        def codegen(context, builder, signature, args):
            return builder.inttoptr(args[0], context.get_value_type(signature.return_type))
        return sig, codegen
    return cast


f64 = _cast_to(types.float64)
i64 = _cast_to(types.int64)
i32 = _cast_to(types.int32)
i8 = _cast_to(types.int8)


def record(dtype: np.dtype):
    """An intrinsic turning an address into a pointer to one record of `dtype`."""
    return _cast_to(numba.from_dtype(dtype))


@intrinsic
def address_of(typingctx, pointer):
    """The address (int64) of a `void*`."""
    sig = types.int64(types.voidptr)

    def codegen(context, builder, signature, args):
        return builder.ptrtoint(args[0], context.get_value_type(types.int64))
    return sig, codegen


def external_int64(name: str, array: np.ndarray):
    """An intrinsic reading `array[0]` (int64) through a linker symbol called `name`.

    Compiled code cached on disk cannot hold an address of this process; a symbol is
    resolved each time the code is loaded, so a cached callback still finds `array`."""
    binding.add_symbol(name, array.ctypes.data)

    @intrinsic
    def read(typingctx):
        sig = types.int64()

        def codegen(context, builder, signature, args):
            variable = builder.module.globals.get(name)
            if variable is None:
                variable = ir.GlobalVariable(builder.module, ir.IntType(64), name)
                variable.linkage = "external"
            return builder.load(variable)
        return sig, codegen
    return read
