"""Names and addresses of the LAPACK routines that compiled vector fitting calls.

One job, without numba: the C symbol under which :mod:`stmid.fit.vf_lapack`
declares each routine of ``scipy.linalg.cython_lapack`` it uses (``dgeqrt``,
``dgesdd``, ``dgeev``) and the routine's address in SciPy's LAPACK
(:mod:`stmid.scipy_lapack`). :mod:`stmid.fit.vf_lapack` registers them for numba;
:mod:`stmid.fit.vf_native` registers them before it loads the cached machine
code, in a process that never imports numba.
"""

from __future__ import annotations

__all__ = ["LAPACK_ROUTINES", "kernel_symbols", "lapack_symbol", "lapack_symbols"]

#: The routines of ``scipy.linalg.cython_lapack`` that vector fitting calls.
LAPACK_ROUTINES = ("dgeqrt", "dgesdd", "dgeev")


def lapack_symbol(routine: str) -> str:
    """C name of ``routine`` in stmid's compiled code."""
    return f"stmid_cython_lapack_{routine}"


def lapack_symbols() -> dict[str, int]:
    """``{C name: address}`` of :data:`LAPACK_ROUTINES`: SciPy's LAPACK, the
    library ``scipy.linalg.lapack`` calls, found without importing SciPy
    where it can be (:func:`stmid.scipy_lapack.routine_addresses`)."""
    from ..scipy_lapack import routine_addresses

    return {lapack_symbol(r): address for r, address in routine_addresses(LAPACK_ROUTINES).items()}


def kernel_symbols() -> dict[str, int]:
    """The externals of the fit's compiled kernels (the vector fit and the
    structured refinement): numba's C runtime (:func:`stmid.native.numba_c_runtime`,
    their work arrays) and :func:`lapack_symbols`."""
    from ..native import numba_c_runtime

    return {**numba_c_runtime(), **lapack_symbols()}
