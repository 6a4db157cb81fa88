"""Names of the LAPACK routines that compiled vector fitting calls.

One job, without numba: the C symbol under which :mod:`stmid.fit.vf_lapack`
declares each routine of ``scipy.linalg.cython_lapack`` it uses (``dgeqrt``,
``dgesdd``, ``dgeev``). The names are compiled into the kernels, so this file
is part of their cache keys; their addresses are looked up at run time by
:mod:`stmid.fit.externals`, which is not.
"""

from __future__ import annotations

__all__ = ["LAPACK_ROUTINES", "lapack_symbol"]

#: The routines of ``scipy.linalg.cython_lapack`` that vector fitting calls.
LAPACK_ROUTINES = ("dgeqrt", "dgesdd", "dgeev")


def lapack_symbol(routine: str) -> str:
    """C name of ``routine`` in stmid's compiled code."""
    return f"stmid_cython_lapack_{routine}"
