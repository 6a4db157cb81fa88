"""Addresses of what the fit's compiled kernels call, looked up at run time.

One job: ``{C name: address}`` of the externals of the vector fit and the
structured refinement -- SciPy's LAPACK routines under the names
:mod:`stmid.fit.vf_symbols` gives them, and numba's C runtime
(:func:`stmid.native.numba_c_runtime`, their work arrays). Kept out of the
kernels' cache keys (:data:`stmid.fit.vf_native.SOURCES`,
:data:`stmid.fit.sf_native.SOURCES`): how an address is found does not change
the compiled code, only the names do, and those are in ``vf_symbols``.
"""

from __future__ import annotations

from .vf_symbols import LAPACK_ROUTINES, lapack_symbol

__all__ = ["kernel_symbols", "lapack_symbols"]


def lapack_symbols() -> dict[str, int]:
    """``{C name: address}`` of :data:`~stmid.fit.vf_symbols.LAPACK_ROUTINES`:
    SciPy's LAPACK, the library ``scipy.linalg.lapack`` calls, found without
    importing SciPy where it can be (:func:`stmid.scipy_lapack.routine_addresses`)."""
    from ..scipy_lapack import routine_addresses

    return {lapack_symbol(r): address for r, address in routine_addresses(LAPACK_ROUTINES).items()}


def kernel_symbols() -> dict[str, int]:
    """The externals of the fit's compiled kernels (the vector fit and the
    structured refinement): numba's C runtime (:func:`stmid.native.numba_c_runtime`,
    their work arrays) and :func:`lapack_symbols`."""
    from ..native import numba_c_runtime

    return {**numba_c_runtime(), **lapack_symbols()}
