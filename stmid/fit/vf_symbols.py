"""Names of the LAPACK and BLAS routines that compiled vector fitting calls.

One job, without numba: the C symbol under which :mod:`stmid.fit.vf_lapack`
declares each routine of ``scipy.linalg.cython_lapack`` (``dgeqrt``,
``dgesdd``, ``dgeev``, ``dpotrf``, ``dtrtri``) and ``scipy.linalg.cython_blas``
(``dsyrk``) it uses. The names are compiled into the kernels, so this file
is part of their cache keys; their addresses are looked up at run time by
:mod:`stmid.fit.externals`, which is not.
"""

from __future__ import annotations

__all__ = ["LAPACK_ROUTINES", "lapack_symbol"]

#: The routines of SciPy's LAPACK (``dsyrk``: its BLAS) that vector fitting calls.
LAPACK_ROUTINES = ("dgeqrt", "dgesdd", "dgeev", "dpotrf", "dtrtri", "dsyrk")


def lapack_symbol(routine: str) -> str:
    """C name of ``routine`` in stmid's compiled code."""
    return f"stmid_cython_lapack_{routine}"
