"""LAPACK for compiled code: the routines vector fitting calls (numba).

One job: make LAPACK's ``dgeqrt`` (blocked Householder QR), ``dgesdd``
(SVD), ``dgeev`` (eigenvalues of a real matrix), ``dpotrf`` (Cholesky) and
``dtrtri`` (triangular inverse), and BLAS's ``dsyrk`` (Gram matrix), callable
from ``numba.njit`` functions, so that a whole pole relocation of
:mod:`stmid.fit.vectfit` runs without returning to the interpreter between
its small steps. The routines are the ones SciPy exports for compiled code
(``scipy.linalg.cython_lapack``, ``scipy.linalg.cython_blas``), i.e. the same
library and the same arithmetic as ``scipy.linalg.lapack``; they are called through named external
symbols (registered with ``llvmlite.binding.add_symbol``), which -- unlike
ctypes pointers -- keep the callers cacheable on disk.

Fortran conventions: every argument is a pointer, matrices are column-major
(the wrappers take Fortran-ordered 2-D arrays or views and refuse others),
``int`` is the C ``int`` of SciPy's LP64 LAPACK.
"""

from __future__ import annotations

from ..cache import use_numba_cache

use_numba_cache()  # before the first cached decoration

import llvmlite.binding as _llvm  # noqa: E402
import numba  # noqa: E402
import numpy as np  # noqa: E402
from numba import types  # noqa: E402

from .externals import lapack_symbols  # noqa: E402
from .vf_symbols import lapack_symbol  # noqa: E402

__all__ = ["cholesky_upper", "eigenvalues", "geqrt", "gram_upper", "invert_upper", "singular_values", "svd"]

_INT = types.CPointer(types.intc)
_DBL = types.CPointer(types.float64)
_CHR = types.CPointer(types.uint8)


for _symbol, _address in lapack_symbols().items():
    _llvm.add_symbol(_symbol, _address)


def _external(name: str, *args):
    """SciPy's LAPACK (or BLAS) routine ``name``, as ``scipy.linalg.cython_lapack``
    (``cython_blas``) calls it, as a numba external function (its address
    registered above, :mod:`stmid.fit.externals`)."""
    return types.ExternalFunction(lapack_symbol(name), types.void(*args))


# dgeqrt(m, n, nb, a, lda, t, ldt, work, info)
_dgeqrt = _external("dgeqrt", _INT, _INT, _INT, _DBL, _INT, _DBL, _INT, _DBL, _INT)
# dgesdd(jobz, m, n, a, lda, s, u, ldu, vt, ldvt, work, lwork, iwork, info)
_dgesdd = _external("dgesdd", _CHR, _INT, _INT, _DBL, _INT, _DBL, _DBL, _INT, _DBL, _INT, _DBL, _INT, _INT, _INT)
# dgeev(jobvl, jobvr, n, a, lda, wr, wi, vl, ldvl, vr, ldvr, work, lwork, info)
_dgeev = _external("dgeev", _CHR, _CHR, _INT, _DBL, _INT, _DBL, _DBL, _DBL, _INT, _DBL, _INT, _DBL, _INT, _INT)
# dpotrf(uplo, n, a, lda, info)
_dpotrf = _external("dpotrf", _CHR, _INT, _DBL, _INT, _INT)
# dtrtri(uplo, diag, n, a, lda, info)
_dtrtri = _external("dtrtri", _CHR, _CHR, _INT, _DBL, _INT, _INT)
# dsyrk(uplo, trans, n, k, alpha, a, lda, beta, c, ldc) (BLAS)
_dsyrk = _external("dsyrk", _CHR, _CHR, _INT, _INT, _DBL, _DBL, _INT, _DBL, _DBL, _INT)

_N = ord("N")
_S = ord("S")
_T = ord("T")
_U = ord("U")


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _lead(a):  # pragma: no cover - compiled
    """Leading dimension of a column-major 2-D array or view (its column
    stride in elements); -1 if the rows are not contiguous."""
    if a.shape[0] > 1 and a.strides[0] != a.itemsize:
        return -1
    return max(1, a.strides[1] // a.itemsize) if a.shape[1] > 1 else max(1, a.shape[0])


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _ints(v0, v1, v2, v3):  # pragma: no cover - compiled
    out = np.empty(5, np.intc)
    out[0], out[1], out[2], out[3], out[4] = v0, v1, v2, v3, 0
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def geqrt(a, nb, t, work):  # pragma: no cover - compiled
    """In-place blocked Householder QR of the column-major ``a`` (m x n,
    m >= n): ``R`` in the upper triangle, the reflectors below (LAPACK
    ``dgeqrt`` with inner block ``nb``). ``t`` and ``work`` hold at least
    ``nb * n`` doubles each. Returns LAPACK's ``info`` (0 on success)."""
    m, n = a.shape
    lda = _lead(a)
    if lda < 0 or t.size < nb * n or work.size < nb * n:
        return -100
    ints = _ints(m, n, nb, lda)
    ldt = np.full(1, nb, np.intc)
    _dgeqrt(
        ints[0:].ctypes, ints[1:].ctypes, ints[2:].ctypes, a.ctypes, ints[3:].ctypes,
        t.ctypes, ldt.ctypes, work.ctypes, ints[4:].ctypes,
    )
    return ints[4]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _gesdd(jobz, a, s, u, vt):  # pragma: no cover - compiled
    """``dgesdd`` with a workspace query; ``a`` (column-major) is destroyed."""
    m, n = a.shape
    ldu = _lead(u) if jobz == _S else 1
    ldvt = _lead(vt) if jobz == _S else 1
    lda = _lead(a)
    if lda < 0 or ldu < 0 or ldvt < 0:
        return -100
    job = np.full(1, jobz, np.uint8)
    ints = _ints(m, n, lda, -1)
    ld = np.empty(2, np.intc)
    ld[0], ld[1] = ldu, ldvt
    iwork = np.empty(8 * max(1, min(m, n)), np.intc)
    query = np.empty(1)
    _dgesdd(
        job.ctypes, ints[0:].ctypes, ints[1:].ctypes, a.ctypes, ints[2:].ctypes, s.ctypes,
        u.ctypes, ld[0:].ctypes, vt.ctypes, ld[1:].ctypes, query.ctypes, ints[3:].ctypes,
        iwork.ctypes, ints[4:].ctypes,
    )
    if ints[4] != 0:
        return ints[4]
    ints[3] = max(1, int(query[0]))
    work = np.empty(ints[3])
    _dgesdd(
        job.ctypes, ints[0:].ctypes, ints[1:].ctypes, a.ctypes, ints[2:].ctypes, s.ctypes,
        u.ctypes, ld[0:].ctypes, vt.ctypes, ld[1:].ctypes, work.ctypes, ints[3:].ctypes,
        iwork.ctypes, ints[4:].ctypes,
    )
    return ints[4]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def singular_values(a, s):  # pragma: no cover - compiled
    """Singular values of the column-major ``a`` into ``s`` (descending,
    ``min(m, n)`` of them); ``a`` is destroyed. Returns ``info``."""
    dummy = np.empty((1, 1))
    return _gesdd(_N, a, s, dummy, dummy)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def svd(a, s, u, vt):  # pragma: no cover - compiled
    """Thin SVD ``a = u diag(s) vt`` (``jobz = 'S'``) of the column-major
    ``a`` (m x n, k = min(m, n)): ``u`` m x k and ``vt`` k x n column-major;
    ``a`` is destroyed. Returns ``info``."""
    return _gesdd(_S, a, s, u, vt)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def eigenvalues(h, wr, wi):  # pragma: no cover - compiled
    """Eigenvalues ``wr + j wi`` of the real column-major ``h`` (n x n; no
    eigenvectors; complex pairs consecutive, positive imaginary part first,
    exact conjugates); ``h`` is destroyed. Returns ``info``."""
    n = h.shape[0]
    lda = _lead(h)
    if lda < 0 or h.shape[1] != n:
        return -100
    jobs = np.full(2, _N, np.uint8)
    ints = _ints(n, lda, 1, -1)
    dummy = np.empty(1)
    query = np.empty(1)
    _dgeev(
        jobs[0:].ctypes, jobs[1:].ctypes, ints[0:].ctypes, h.ctypes, ints[1:].ctypes, wr.ctypes, wi.ctypes,
        dummy.ctypes, ints[2:].ctypes, dummy.ctypes, ints[2:].ctypes, query.ctypes, ints[3:].ctypes,
        ints[4:].ctypes,
    )
    if ints[4] != 0:
        return ints[4]
    ints[3] = max(1, int(query[0]))
    work = np.empty(ints[3])
    _dgeev(
        jobs[0:].ctypes, jobs[1:].ctypes, ints[0:].ctypes, h.ctypes, ints[1:].ctypes, wr.ctypes, wi.ctypes,
        dummy.ctypes, ints[2:].ctypes, dummy.ctypes, ints[2:].ctypes, work.ctypes, ints[3:].ctypes,
        ints[4:].ctypes,
    )
    return ints[4]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def gram_upper(a, c, accumulate):  # pragma: no cover - compiled
    """The upper triangle of ``c`` (n x n, column-major) becomes ``a^T a``,
    plus its old value with ``accumulate``, for the column-major ``a`` (k x
    n; BLAS ``dsyrk``, ``uplo = 'U'``, ``trans = 'T'``); the strictly lower
    triangle is not touched. Returns 0, or -100 for a bad layout or shape."""
    k, n = a.shape
    lda = _lead(a)
    ldc = _lead(c)
    if lda < 0 or ldc < 0 or c.shape[0] != n or c.shape[1] != n:
        return -100
    jobs = np.empty(2, np.uint8)
    jobs[0], jobs[1] = _U, _T
    ints = _ints(n, k, lda, ldc)
    scalars = np.empty(2)
    scalars[0], scalars[1] = 1.0, 1.0 if accumulate else 0.0
    _dsyrk(
        jobs[0:].ctypes, jobs[1:].ctypes, ints[0:].ctypes, ints[1:].ctypes, scalars[0:].ctypes, a.ctypes,
        ints[2:].ctypes, scalars[1:].ctypes, c.ctypes, ints[3:].ctypes,
    )
    return 0


@numba.njit(cache=True, nogil=True, error_model="numpy")
def cholesky_upper(c):  # pragma: no cover - compiled
    """In-place Cholesky factor ``R`` (``R^T R = C``) in the upper triangle
    of the column-major symmetric ``c``, read from its upper triangle (LAPACK
    ``dpotrf``, ``uplo = 'U'``; the strictly lower triangle is not touched).
    Returns ``info``: ``> 0`` when ``C`` is not positive definite."""
    n = c.shape[0]
    ldc = _lead(c)
    if ldc < 0 or c.shape[1] != n:
        return -100
    uplo = np.full(1, _U, np.uint8)
    ints = _ints(n, ldc, 0, 0)
    _dpotrf(uplo.ctypes, ints[0:].ctypes, c.ctypes, ints[1:].ctypes, ints[4:].ctypes)
    return ints[4]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def invert_upper(t):  # pragma: no cover - compiled
    """In-place inverse of the upper triangle of the column-major square
    ``t`` (LAPACK ``dtrtri``, ``uplo = 'U'``, non-unit diagonal; the strictly
    lower triangle is not touched). Returns ``info``: ``> 0`` for a zero
    diagonal entry."""
    n = t.shape[0]
    ldt = _lead(t)
    if ldt < 0 or t.shape[1] != n:
        return -100
    jobs = np.empty(2, np.uint8)
    jobs[0], jobs[1] = _U, _N
    ints = _ints(n, ldt, 0, 0)
    _dtrtri(jobs[0:].ctypes, jobs[1:].ctypes, ints[0:].ctypes, t.ctypes, ints[1:].ctypes, ints[4:].ctypes)
    return ints[4]
