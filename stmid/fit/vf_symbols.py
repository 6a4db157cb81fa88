"""Names and addresses of the LAPACK routines that compiled vector fitting calls.

One job, without numba: the C symbol under which :mod:`stmid.fit.vf_lapack`
declares each routine of ``scipy.linalg.cython_lapack`` it uses (``dgeqrt``,
``dgesdd``, ``dgeev``) and the routine's address, read from the module's
``__pyx_capi__`` capsules (the way Cython exports functions to other compiled
code). :mod:`stmid.fit.vf_lapack` registers them for numba;
:mod:`stmid.fit.vf_native` registers them before it loads the cached machine
code, in a process that never imports numba.
"""

from __future__ import annotations

import ctypes

__all__ = ["LAPACK_ROUTINES", "kernel_symbols", "lapack_symbol", "lapack_symbols"]

#: The routines of ``scipy.linalg.cython_lapack`` that vector fitting calls.
LAPACK_ROUTINES = ("dgeqrt", "dgesdd", "dgeev")

_capsule_name = ctypes.pythonapi.PyCapsule_GetName
_capsule_name.restype = ctypes.c_char_p
_capsule_name.argtypes = [ctypes.py_object]
_capsule_pointer = ctypes.pythonapi.PyCapsule_GetPointer
_capsule_pointer.restype = ctypes.c_void_p
_capsule_pointer.argtypes = [ctypes.py_object, ctypes.c_char_p]


def lapack_symbol(routine: str) -> str:
    """C name of ``routine`` in stmid's compiled code."""
    return f"stmid_cython_lapack_{routine}"


def lapack_symbols() -> dict[str, int]:
    """``{C name: address}`` of :data:`LAPACK_ROUTINES` (SciPy's LAPACK, the
    library ``scipy.linalg.lapack`` calls)."""
    from scipy.linalg import cython_lapack

    out = {}
    for routine in LAPACK_ROUTINES:
        capsule = cython_lapack.__pyx_capi__[routine]
        address = _capsule_pointer(capsule, _capsule_name(capsule))
        if not address:
            raise ImportError(f"scipy.linalg.cython_lapack.{routine} has no address")
        out[lapack_symbol(routine)] = int(address)
    return out


def kernel_symbols() -> dict[str, int]:
    """The externals of the fit's compiled kernels (the vector fit and the
    structured refinement): numba's C runtime (:func:`stmid.native.numba_c_runtime`,
    their work arrays) and :func:`lapack_symbols`."""
    from ..native import numba_c_runtime

    return {**numba_c_runtime(), **lapack_symbols()}
