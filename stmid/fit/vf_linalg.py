"""Orthogonal-factorisation kernels of vector fitting (:mod:`stmid.fit.vectfit`; numba).

Three jobs, all on tall real least-squares systems built from a frequency
response (SPEC §4, vector fitting):

* :func:`r_factor` -- the triangular factor ``R`` of ``M = Q R`` for the
  vector-fitting matrix, whose rows :func:`~stmid.fit.vf_kernel.fill_rows`
  writes a block of frequencies at a time. The blocks are folded into ``R``
  one after the other (``R_new = qr([R_old; M_block])``, the sequential form
  of the tall-skinny QR of Demmel, Grigori, Hoemmen & Langou, SIAM J. Sci.
  Comput. 34(1), 2012), so the working set stays in cache and the full matrix
  is never stored. Each fold is a Householder QR (LAPACK ``dgeqrt``); no Gram
  matrix ``M^T M`` is formed, so the condition number is not squared.
* :func:`gram_r_factor` -- the same ``R`` for a well-conditioned relocation
  matrix at half the flops: the Cholesky factor of its column-scaled Gram
  matrix (BLAS ``dsyrk``, LAPACK ``dpotrf``), accepted only when a bound of
  the scaled matrix's condition number ``kappa`` is at most
  :data:`GRAM_KAPPA_MAX`. The Gram matrix squares ``kappa``, so its ``R``
  carries relative errors of order ``eps kappa^2`` (Golub & Van Loan §5.3, normal equations versus QR)
  where the Householder ``R`` has ``eps kappa``; below the threshold that is
  at most about 1e-7 -- a decade under vector fitting's default pole
  tolerance -- and elsewhere :func:`r_factor` is used.
* :func:`lstsq_truncated` -- the rank-revealing solve of the small system
  that is left (a few tens of unknowns): column scaling, singular values,
  those below ``RANK_RTOL * s_max`` dropped (minimum-norm solution in the
  retained subspace, Golub & Van Loan, *Matrix Computations*, 4th ed., §5.5).
  It returns the condition number and the numerical rank alongside the
  solution. At full rank the truncated-SVD solution is the least-squares
  solution, which is then computed from Givens rotations (Golub & Van Loan
  §5.2.5) of the nearly triangular system instead of from singular vectors.
  When the caller can do without the condition number now, full rank is
  proven by ``||T||_F ||T^-1||_F`` (an upper bound of ``s_max / s_min``)
  without any singular value.

All are compiled (:mod:`stmid.fit.vf_lapack` gives them LAPACK and BLAS) so
that a relocation step does not go back to the interpreter between its parts;
:func:`relocation_factor` chooses a step's factor.
"""

from __future__ import annotations

from ..cache import use_numba_cache

use_numba_cache()  # before the first cached decoration

import numba  # noqa: E402
import numpy as np  # noqa: E402

from .vf_kernel import fill_rows  # noqa: E402
from .vf_lapack import (  # noqa: E402
    cholesky_upper,
    geqrt,
    gram_upper,
    invert_upper,
    singular_values,
    svd,
)

__all__ = [
    "BLOCK_FREQS",
    "GRAM_KAPPA_MAX",
    "RANK_RTOL",
    "condition_bound",
    "gram_r_factor",
    "lstsq_truncated",
    "r_factor",
    "relocation_factor",
    "work_size",
]

#: Relative singular-value threshold of the numerical rank. Rounding in a
#: Householder QR of a column-scaled matrix leaves null directions near
#: ``eps * sqrt(rows)`` (about 3e-14 at 20 000 rows); genuine directions of
#: exact data (lightly damped, nearly cancelling pole-zero pairs) stay above
#: 1e-10 on the reference models, so 1e-12 separates the two.
RANK_RTOL = 1e-12

#: Frequencies per block of :func:`r_factor` (2 rows each): 2048 x ~40
#: doubles stay in the L2 cache, where ``dgeqrt`` runs about twice as fast
#: as on the whole tall matrix.
BLOCK_FREQS = 1024

#: Inner block size of ``dgeqrt`` (fastest measured for 20-45 columns).
_DGEQRT_NB = 8

#: Largest ``||R_s||_F ||R_s^-1||_F`` -- an upper bound of the condition
#: number ``kappa`` of the column-scaled relocation matrix, 2 to 8 times it on
#: the example fits -- at which :func:`gram_r_factor` accepts its factor:
#: ``eps kappa^2 <= 9e-8``, a decade under vector fitting's default pole
#: tolerance (1e-6). Measured (``scripts/check_gram_threshold.py``): one
#: relocation step from the starting poles of each of the 1702 vector fits of
#: the ten fits of ``benchmarks/bench_fit.py``, with the Householder and with
#: the Gram factor, gave poles that agreed to 8.5e-8 relative at worst for
#: bounds up to 2e4 (77 % of the steps), to 6.3e-7 between 2e4 and 3e4 and
#: to 2.3e-6 between 3e4 and 5e4.
GRAM_KAPPA_MAX = 2e4


@numba.njit(cache=True, nogil=True, error_model="numpy")
def work_size(n_freqs, n_cols, block_freqs):  # pragma: no cover - compiled
    """Doubles of workspace :func:`r_factor` needs for this problem size."""
    block = max(block_freqs, n_cols)
    rows = 2 * n_freqs if n_freqs <= block else n_cols + 2 * block
    return rows * n_cols


@numba.njit(
    "float64[::1, :](float64[::1], float64[::1], float64[::1], float64[::1], complex128[::1], float64[::1], int64,"
    " boolean, float64[::1], float64[::1], int64)",
    cache=True,
    nogil=True,
    error_model="numpy",
)  # one signature: constant flags at the call sites do not each compile a copy
def r_factor(om, w, whr, whi, up, real, n_extra, sigma, re_phi, work, block_freqs):  # pragma: no cover - compiled
    """Upper-triangular ``R`` (``n_cols x n_cols``, column-major) of the
    ``2 N x n_cols`` matrix of :func:`~stmid.fit.vf_kernel.fill_rows` (same
    arguments; ``n_cols = 2 n + n_extra + 1`` with ``sigma``, ``n + n_extra +
    1`` without), folded ``block_freqs`` frequencies at a time.

    ``R^T R = M^T M`` holds mathematically, but ``R`` comes from Householder
    reflections of ``M`` itself, so its columnwise backward error is of order
    ``eps * ||M_j||``. Requires ``2 N >= n_cols``. ``work`` (1-D, at least
    :func:`work_size` doubles) holds the blocks; ``re_phi`` accumulates
    ``sum_k Re phi(s_k)``. Raises ``ValueError`` only for arguments that no
    caller in stmid passes (LAPACK's illegal-argument ``info``).
    """
    n_freqs = om.size
    n = 2 * up.size + real.size
    n_cols = n + n_extra + (n + 1 if sigma else 1)
    block = max(block_freqs, n_cols)
    if 2 * min(n_freqs, block) < n_cols or work.size < work_size(n_freqs, n_cols, block_freqs):
        raise ValueError("r_factor: too few rows or too small a workspace")
    nb = min(_DGEQRT_NB, n_cols)
    t = np.empty(nb * n_cols)
    lwork = np.empty(nb * n_cols)
    scratch = np.empty(2 * min(n_freqs, block))
    r = np.zeros((n_cols, n_cols)).T  # column-major
    top = 0
    k0 = 0
    while k0 < n_freqs:
        k1 = min(n_freqs, k0 + block)
        rows = top + 2 * (k1 - k0)
        a = work[: rows * n_cols].reshape((n_cols, rows)).T  # column-major view: LAPACK works in place
        for j in range(n_cols):
            for i in range(top):
                a[i, j] = r[i, j] if i <= j else 0.0
        fill_rows(om, w, whr, whi, up, real, n_extra, sigma, k0, k1, work, rows, top, re_phi, scratch)
        if geqrt(a, nb, t, lwork) != 0:
            raise ValueError("LAPACK dgeqrt rejected its arguments")
        for j in range(n_cols):
            for i in range(j + 1):
                r[i, j] = a[i, j]
        top = n_cols
        k0 = k1
    return r


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _column_major_copy(a):  # pragma: no cover - compiled
    """A column-major copy of the 2-D ``a`` (LAPACK overwrites its input)."""
    out = np.empty((a.shape[1], a.shape[0])).T
    for j in range(a.shape[1]):
        for i in range(a.shape[0]):
            out[i, j] = a[i, j]
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _givens_triangularize(q, b):  # pragma: no cover - compiled
    """Givens rotations (Golub & Van Loan §5.2.5) that zero the entries of
    the column-major ``q`` (m x k, m >= k) below the diagonal -- only the
    non-zero ones: one pass over each extra row of a triangle plus a few rows
    -- applied to ``b`` as well; both overwritten."""
    m, k = q.shape
    for j in range(k):
        for i in range(j + 1, m):
            if q[i, j] != 0.0:
                rr = np.hypot(q[j, j], q[i, j])
                c, s = q[j, j] / rr, q[i, j] / rr
                for col in range(j, k):
                    x, y = q[j, col], q[i, col]
                    q[j, col], q[i, col] = c * x + s * y, c * y - s * x
                x, y = b[j], b[i]
                b[j], b[i] = c * x + s * y, c * y - s * x
                q[i, j] = 0.0


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _back_substitute(t, b):  # pragma: no cover - compiled
    """``y`` with ``T y = b`` for the leading ``k x k`` upper triangle of ``t``
    (``k`` = its number of columns)."""
    k = t.shape[1]
    y = np.empty(k)
    for j in range(k - 1, -1, -1):
        acc = b[j]
        for col in range(j + 1, k):
            acc -= t[j, col] * y[col]
        y[j] = acc / t[j, j]
    return y


@numba.njit(cache=True, nogil=True, error_model="numpy")
def condition_bound(t):  # pragma: no cover - compiled
    """``||T||_F ||T^-1||_F`` for the upper triangle ``T`` of the square
    ``t``: an upper bound of ``s_max / s_min`` (``inf`` when a diagonal entry
    is zero or not finite). ``T^-1`` (LAPACK ``dtrtri`` on a copy) costs
    ``k^3 / 3`` flops, an SVD about ``20 k^3``."""
    k = t.shape[0]
    inv = np.zeros((k, k)).T  # column-major copy of the triangle
    norm_t = 0.0
    for j in range(k):
        if not (t[j, j] != 0.0 and np.isfinite(t[j, j])):
            return np.inf
        for i in range(j + 1):
            inv[i, j] = t[i, j]
            norm_t += t[i, j] * t[i, j]
    if invert_upper(inv) != 0:
        return np.inf
    norm_inv = 0.0
    for j in range(k):
        for i in range(j + 1):
            norm_inv += inv[i, j] * inv[i, j]
    return np.sqrt(norm_t) * np.sqrt(norm_inv)


@numba.njit(
    "Tuple((float64[::1, :], boolean))(float64[::1], float64[::1], float64[::1], float64[::1], complex128[::1],"
    " float64[::1], int64, float64[::1], float64[::1], int64, float64)",
    cache=True,
    nogil=True,
    error_model="numpy",
)
def gram_r_factor(om, w, whr, whi, up, real, n_extra, re_phi, work, block_freqs, kappa_max):  # pragma: no cover - compiled
    """``(R, accepted)``: the triangular factor of the relocation matrix of
    :func:`r_factor` (``sigma`` true, same arguments otherwise) from its
    Gram matrix, ``R = R_s D`` with ``D`` the column norms and ``R_s`` the
    Cholesky factor of ``D^-1 M^T M D^-1``.

    The Gram matrix is summed ``block_freqs`` frequencies at a time (BLAS
    ``dsyrk`` on each block of rows as :func:`~stmid.fit.vf_kernel.fill_rows`
    writes it; ``re_phi`` accumulates as there). Accepted when every column
    norm is non-zero and finite, the Cholesky factorisation succeeds and
    :func:`condition_bound` ``(R_s) <= kappa_max``; otherwise ``accepted`` is
    False, ``R`` is not the factor and ``re_phi`` holds this call's sums
    (:func:`relocation_factor` falls back to :func:`r_factor`).
    """
    n_freqs = om.size
    n = 2 * up.size + real.size
    n_cols = 2 * n + n_extra + 1
    block = max(block_freqs, n_cols)
    if 2 * min(n_freqs, block) < n_cols or work.size < work_size(n_freqs, n_cols, block_freqs):
        raise ValueError("gram_r_factor: too few rows or too small a workspace")
    scratch = np.empty(2 * min(n_freqs, block))
    g = np.zeros((n_cols, n_cols)).T  # column-major; the strictly lower triangle stays 0
    k0 = 0
    while k0 < n_freqs:
        k1 = min(n_freqs, k0 + block)
        rows = 2 * (k1 - k0)
        fill_rows(om, w, whr, whi, up, real, n_extra, True, k0, k1, work, rows, 0, re_phi, scratch)
        if gram_upper(work[: rows * n_cols].reshape((n_cols, rows)).T, g, k0 > 0) != 0:
            raise ValueError("BLAS dsyrk rejected its arguments")
        k0 = k1
    d = np.empty(n_cols)
    for j in range(n_cols):
        d[j] = np.sqrt(g[j, j])
        if not (d[j] > 0 and np.isfinite(d[j])):
            return g, False
    for j in range(n_cols):
        for i in range(j + 1):
            g[i, j] /= d[i] * d[j]
    if cholesky_upper(g) != 0:
        return g, False
    if not condition_bound(g) <= kappa_max:
        return g, False
    for j in range(n_cols):
        for i in range(j + 1):
            g[i, j] *= d[j]
    return g, True


@numba.njit(cache=True, nogil=True, error_model="numpy")
def relocation_factor(om, w, whr, whi, up, real, n_extra, re_phi, work, block_freqs, try_gram):  # pragma: no cover - compiled
    """``(R, gram)``: the triangular factor of the relocation matrix
    (:func:`r_factor` with ``sigma``), from :func:`gram_r_factor` when
    ``try_gram`` and it accepts (``gram`` true, at most
    :data:`GRAM_KAPPA_MAX`), else from Householder QR. ``re_phi`` (zeros on
    entry) holds ``sum_k Re phi(s_k)`` either way."""
    if try_gram:
        r, gram = gram_r_factor(om, w, whr, whi, up, real, n_extra, re_phi, work, block_freqs, GRAM_KAPPA_MAX)
        if gram:
            return r, True
        re_phi[:] = 0.0
    return r_factor(om, w, whr, whi, up, real, n_extra, True, re_phi, work, block_freqs), False


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _truncated_svd_solve(a_scaled, b, rtol):  # pragma: no cover - compiled
    """``y = V_r S_r^-1 U_r^T b`` over the singular values above ``rtol *
    s_max``, with that rank and ``s_max / s_min``; ``a_scaled`` destroyed."""
    m, k = a_scaled.shape
    p = min(m, k)
    sv = np.empty(p)
    u = np.empty((p, m)).T
    vt = np.empty((k, p)).T
    if svd(a_scaled, sv, u, vt) != 0:  # pragma: no cover - gesdd's own convergence failure
        return np.full(k, np.nan), np.inf, 0
    rank = 0
    for i in range(p):
        if sv[i] > rtol * sv[0]:
            rank += 1
    cond = sv[0] / sv[p - 1] if sv[p - 1] > 0 else np.inf
    y = np.zeros(k)
    for i in range(rank):
        c = 0.0
        for r in range(m):
            c += u[r, i] * b[r]
        c /= sv[i]
        for j in range(k):
            y[j] += vt[i, j] * c
    return y, cond, rank


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _no_triangle():  # pragma: no cover - compiled
    """The empty column-major matrix :func:`lstsq_truncated` returns when it
    computed the condition number itself."""
    return np.empty((0, 0)).T


@numba.njit(
    "Tuple((float64[::1], float64, int64, float64[::1, :]))(float64[:, :], float64[::1], float64[::1], float64, boolean)",
    cache=True,
    nogil=True,
    error_model="numpy",
)  # one signature for the F-ordered system and the triangular-factor views
def lstsq_truncated(a, b, scale, rtol, prove_rank):  # pragma: no cover - compiled
    """``argmin |a x - b|`` by truncated SVD of ``a / scale`` (columns divided);
    returns ``(x, condition, rank, triangle)``.

    ``a`` (m x k) is a block of the triangular factor of a larger matrix,
    ``scale`` that matrix's column norms: the rank is then judged against the
    size of the columns before the elimination, which is where the rounding
    error comes from. Zero scales become 1. The condition number is ``s_max /
    s_min`` of the scaled matrix (``inf`` if ``s_min = 0``), the rank the
    number of singular values above ``rtol * s_max``. Never raises on rank
    deficiency; non-finite input gives ``x = NaN``, rank 0; a zero matrix
    ``x = 0``, rank 0. ``a``, ``b`` and ``scale`` are not modified.

    With ``prove_rank`` (and ``m >= k``) the scaled system is first reduced
    to a triangle ``T`` by Givens rotations; when :func:`condition_bound`
    ``(T) < 1 / rtol`` every singular value is above ``rtol s_max``, the
    truncated-SVD solution is the plain one (back substitution), and no
    singular value is computed: the condition number is then returned as
    NaN with ``T`` (k x k, whose ``s_max / s_min`` it is) for the caller to
    evaluate if it wants it. Otherwise ``triangle`` is empty.
    """
    m, k = a.shape
    sc = np.empty(k)
    for j in range(k):
        sc[j] = scale[j] if scale[j] > 0 else 1.0
    a_scaled = np.empty((k, m)).T  # column-major
    finite = True
    for j in range(k):
        for i in range(m):
            a_scaled[i, j] = a[i, j] / sc[j]
            finite &= np.isfinite(a_scaled[i, j])
    if not finite:
        return np.full(k, np.nan), np.inf, 0, _no_triangle()
    if prove_rank and m >= k:
        q = _column_major_copy(a_scaled)
        rhs = b.copy()
        _givens_triangularize(q, rhs)
        if condition_bound(q[:k, :k]) * rtol < 1.0:
            return _back_substitute(q, rhs) / sc, np.nan, k, _column_major_copy(q[:k, :k])
    p = min(m, k)
    sv = np.empty(p)
    if p == 0 or singular_values(_column_major_copy(a_scaled), sv) != 0:
        return np.full(k, np.nan), np.inf, 0, _no_triangle()
    if not sv[0] > 0:
        return np.zeros(k), np.inf, 0, _no_triangle()
    rank = 0
    for i in range(p):
        if sv[i] > rtol * sv[0]:
            rank += 1
    if rank == k:
        cond = sv[0] / sv[p - 1]
        rhs = b.copy()
        _givens_triangularize(a_scaled, rhs)
        y = _back_substitute(a_scaled, rhs)
    else:
        y, cond, rank = _truncated_svd_solve(a_scaled, b, rtol)
    return y / sc, cond, rank, _no_triangle()
