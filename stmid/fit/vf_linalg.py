"""Orthogonal-factorisation kernels of vector fitting (:mod:`stmid.fit.vectfit`).

Two jobs, both on tall real least-squares systems built from a frequency
response (SPEC §4, vector fitting):

* :func:`r_factor` -- the triangular factor ``R`` of ``M = Q R`` for a matrix
  whose rows are produced a block of frequencies at a time. The blocks are
  folded into ``R`` one after the other (``R_new = qr([R_old; M_block])``,
  the sequential form of the tall-skinny QR of Demmel, Grigori, Hoemmen &
  Langou, SIAM J. Sci. Comput. 34(1), 2012), so the working set stays in
  cache and the full matrix is never stored. Each fold is a Householder QR
  (LAPACK ``dgeqrt``); no Gram matrix ``M^T M`` is formed, so the condition
  number is not squared.
* :func:`lstsq_truncated` -- the rank-revealing solve of the small system
  that is left (a few tens of unknowns): column scaling, SVD, singular values
  below ``RANK_RTOL * s_max`` dropped (minimum-norm solution in the retained
  subspace, Golub & Van Loan, *Matrix Computations*, 4th ed., §5.5). It
  returns the condition number and the numerical rank alongside the solution.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lapack

__all__ = ["RANK_RTOL", "SmallSolution", "lstsq_truncated", "r_factor", "work_size"]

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

#: ``fill(k0, k1, out)`` writes the ``2 (k1 - k0)`` real rows of frequencies
#: ``k0 .. k1-1`` into ``out`` (a Fortran-ordered view of that many rows).
RowFiller = Callable[[int, int, NDArray[np.float64]], None]


def r_factor(
    n_freqs: int,
    n_cols: int,
    fill: RowFiller,
    work: NDArray[np.float64] | None = None,
    *,
    block_freqs: int = BLOCK_FREQS,
) -> NDArray[np.float64]:
    """Upper-triangular ``R`` (``n_cols x n_cols``) of the ``2 n_freqs x n_cols``
    matrix whose rows ``fill`` produces, folded block by block.

    ``R^T R = M^T M`` holds mathematically, but ``R`` comes from Householder
    reflections of ``M`` itself, so its columnwise backward error is of
    order ``eps * ||M_j||``. Requires ``2 n_freqs >= n_cols``. ``work``
    (1-D, at least :func:`work_size` doubles) is reused when given, so that
    repeated calls do not map fresh pages.
    """
    block = max(int(block_freqs), n_cols)
    first = min(n_freqs, block)
    if 2 * first < n_cols:
        raise ValueError(f"{2 * first} rows cannot give a {n_cols}-column triangular factor")
    size = work_size(n_freqs, n_cols, block_freqs=block_freqs)
    if work is None or work.size < size:
        work = np.empty(size)
    nb = min(_DGEQRT_NB, n_cols)
    below = _strictly_lower(n_cols)
    r = None
    k0 = 0
    while k0 < n_freqs:
        k1 = min(n_freqs, k0 + block)
        top = 0 if r is None else n_cols
        rows = top + 2 * (k1 - k0)
        a = work[: rows * n_cols].reshape((rows, n_cols), order="F")  # contiguous: LAPACK works in place
        if r is not None:
            a[:n_cols] = r
        fill(k0, k1, a[top:])
        qr, _, info = lapack.dgeqrt(nb, a, overwrite_a=1)
        _check_info(info)
        r = qr[:n_cols].copy()
        r[below] = 0.0
        k0 = k1
    return r


def work_size(n_freqs: int, n_cols: int, *, block_freqs: int = BLOCK_FREQS) -> int:
    """Doubles of workspace :func:`r_factor` needs for this problem size."""
    block = max(int(block_freqs), n_cols)
    rows = 2 * n_freqs if n_freqs <= block else n_cols + 2 * block
    return rows * n_cols


@functools.lru_cache(maxsize=64)
def _strictly_lower(n: int) -> NDArray[np.bool_]:
    """Mask of the entries below the diagonal (where dgeqrt leaves its
    Householder vectors)."""
    return np.tri(n, n, -1, dtype=bool)


def _check_info(info: int) -> None:
    if info != 0:  # pragma: no cover - dgeqrt only fails on illegal arguments
        raise ValueError(f"LAPACK dgeqrt returned info={info}")


@dataclass(frozen=True)
class SmallSolution:
    """Solution of a small least-squares system and what the SVD says about it.

    Attributes
    ----------
    x
        Minimum-norm solution in the retained singular subspace (unscaled
        unknowns); NaN when the SVD failed.
    condition
        ``s_max / s_min`` of the column-scaled matrix (``inf`` if ``s_min = 0``
        or the SVD failed).
    rank
        Number of singular values above ``RANK_RTOL * s_max``.
    """

    x: NDArray[np.float64]
    condition: float
    rank: int


def lstsq_truncated(
    a: NDArray[np.float64],
    b: NDArray[np.float64],
    scale: NDArray[np.float64] | None = None,
    *,
    rtol: float = RANK_RTOL,
) -> SmallSolution:
    """``argmin |a x - b|`` by truncated SVD of ``a / scale`` (columns divided).

    ``scale`` defaults to the column norms of ``a``. When ``a`` is a block of
    the triangular factor of a larger matrix, pass that matrix's column norms:
    the rank is then judged against the size of the columns before the
    elimination, which is where the rounding error comes from. Zero scales
    become 1. Never raises on rank deficiency; a failed SVD (non-finite input)
    gives ``x = NaN``, rank 0.
    """
    scale = np.sqrt(np.einsum("ij,ij->j", a, a)) if scale is None else np.array(scale, dtype=float)
    scale[~(scale > 0)] = 1.0
    a_scaled = a / scale
    if not np.all(np.isfinite(a_scaled)):
        return SmallSolution(np.full(a.shape[1], np.nan), np.inf, 0)
    u, sv, vt, info = lapack.dgesdd(a_scaled, compute_uv=1, full_matrices=0)
    if info != 0:  # pragma: no cover - gesdd's own convergence failure
        return SmallSolution(np.full(a.shape[1], np.nan), np.inf, 0)
    if sv.size == 0 or not sv[0] > 0:
        return SmallSolution(np.zeros(a.shape[1]), np.inf, 0)
    rank = int(np.count_nonzero(sv > rtol * sv[0]))
    cond = float(sv[0] / sv[-1]) if sv[-1] > 0 else np.inf
    y = vt[:rank].T @ ((u[:, :rank].T @ b) / sv[:rank])
    return SmallSolution(y / scale, cond, rank)
