"""Compiled pole relocation of vector fitting (numba; imported on first use).

One job: the iteration of :func:`stmid.fit.vectfit.vector_fit` on scaled
data -- relocation steps until the poles settle, then the residues for the
final poles -- in compiled code from start to end, so that a step costs its
arithmetic (one tall Gram matrix or QR, one small least-squares solve, one
small eigenproblem) and not the interpreter's dispatch of two dozen small
array operations.

Poles are ordered as :mod:`stmid.fit.vectfit` keeps them: complex pairs as
``a, conj(a)`` (``Im a > 0``) first, then the real poles; frequencies are the
scaled ``om = omega / omega_ref``, ``s = j om``. The equations are those of
:mod:`stmid.fit.vectfit` (Gustavsen & Semlyen 1999; relaxed non-triviality,
Gustavsen 2006; the trailing block of the QR factor, Deschrijver et al. 2008).
"""

from __future__ import annotations

from ..cache import use_numba_cache

use_numba_cache()  # before the first cached decoration

import math  # noqa: E402

import numba  # noqa: E402
import numpy as np  # noqa: E402

from .vf_kernel import model_values  # noqa: E402
from .vf_lapack import eigenvalues  # noqa: E402
from .vf_linalg import (  # noqa: E402
    BLOCK_FREQS,
    RANK_RTOL,
    lstsq_truncated,
    r_factor,
    relocation_factor,
    work_size,
)

__all__ = ["fit_scaled", "order_paired_poles", "relocate_poles", "fit_residues", "residual_rms", "split_poles"]

#: Below this magnitude the relaxed ``d~`` is fixed (Gustavsen 2006, TOLlow).
D_TILDE_MIN = 1e-8

#: A pair whose ``|Im| <= NEAR_REAL * |a|`` is two real poles.
NEAR_REAL = 1e-7


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def split_poles(poles):  # pragma: no cover - compiled
    """Ordered poles as the row builder takes them: the upper poles of the
    pairs (complex) and the real poles (float), contiguous."""
    n2 = 0
    for p in poles:
        if p.imag > 0:
            n2 += 2
    return poles[0:n2:2].copy(), poles[n2:].real.copy()


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _column_norms(r, j0):  # pragma: no cover - compiled
    """Euclidean norms of the columns ``j0 ..`` of ``r``."""
    out = np.empty(r.shape[1] - j0)
    for j in range(j0, r.shape[1]):
        acc = 0.0
        for i in range(r.shape[0]):
            acc += r[i, j] * r[i, j]
        out[j - j0] = np.sqrt(acc)
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _scaling_function(r, nf, n, n_s, re_phi, beta, relaxed):  # pragma: no cover - compiled
    """Coefficients ``c~`` and ``d~`` of sigma from the trailing block ``R22``
    of the relocation's triangular factor ``r``, with the condition number
    and rank of the small system solved and its triangle when the condition
    number was left for later (:func:`lstsq_truncated` with ``prove_rank``).

    Relaxed: ``[R22; beta row] x = [0; beta N]``, the row being
    ``Re sum_k sigma(s_k) = N`` (Gustavsen 2006) weighted by ``beta``; when
    ``|d~| < D_TILDE_MIN`` it is fixed there and ``R22 [c~] = -R22[:, n] d~``
    solved instead. Not relaxed: ``d~ = 1``. The columns are scaled by the
    full system's column norms (those of ``r``)."""
    col_norm = _column_norms(r, nf)
    r22 = r[nf:, nf:]
    if relaxed:
        a = np.zeros((n + 1, n + 2)).T
        for j in range(n + 1):
            for i in range(n + 1):
                a[i, j] = r22[i, j]
        for j in range(n):
            a[n + 1, j] = beta * re_phi[j]
        a[n + 1, n] = beta * n_s
        b = np.zeros(n + 2)
        b[n + 1] = beta * n_s
        x, cond, rank, tri = lstsq_truncated(a, b, col_norm, RANK_RTOL, True)
        dt = x[n]
        if abs(dt) < D_TILDE_MIN:
            dt = np.copysign(D_TILDE_MIN, dt) if dt != 0 else D_TILDE_MIN
            x, cond, rank, tri = lstsq_truncated(r22[:, :n], -r22[:, n] * dt, col_norm[:n].copy(), RANK_RTOL, True)
        return x[:n].copy(), dt, cond, rank, tri
    x, cond, rank, tri = lstsq_truncated(r22[:, :n], -r22[:, n], col_norm[:n].copy(), RANK_RTOL, True)
    return x, 1.0, cond, rank, tri


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _sigma_zeros(poles, ct, dt, wr, wi):  # pragma: no cover - compiled
    """Zeros of ``sigma(s) = sum c~ phi(s) + d~``: eigenvalues (into ``wr``,
    ``wi``) of ``A - b c~^T / d~`` with ``A, b`` the real block state space of
    Gustavsen & Semlyen (1999) for the ordered poles (``[[Re a, Im a],
    [-Im a, Re a]]`` and ``b = [2, 0]`` per pair, ``a`` and 1 per real pole),
    whose ``c`` row the real basis coefficients are. False when that matrix
    or its eigenvalues are not finite."""
    n = poles.size
    g = ct / dt
    h = np.zeros((n, n)).T
    b = np.empty(n)
    j = 0
    while j < n:
        p = poles[j]
        if p.imag > 0:
            h[j, j] = h[j + 1, j + 1] = p.real
            h[j, j + 1] = p.imag
            h[j + 1, j] = -p.imag
            b[j], b[j + 1] = 2.0, 0.0
            j += 2
        else:
            h[j, j] = p.real
            b[j] = 1.0
            j += 1
    for col in range(n):
        for i in range(n):
            h[i, col] = h[i, col] - b[i] * g[col]
            if not np.isfinite(h[i, col]):
                return False
    if eigenvalues(h, wr, wi) != 0:
        return False
    for i in range(n):
        if not (np.isfinite(wr[i]) and np.isfinite(wi[i])):
            return False
    return True


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _stable_ordered(wr, wi, mag_floor):  # pragma: no cover - compiled
    """Roots ``wr + j wi`` closed under conjugation (eigenvalues of a real
    matrix, LAPACK ``dgeev``: pairs exact conjugates) as ordered stable
    poles: unstable ones reflected (``Re -> -|Re|``), pairs ``a, conj a`` with
    ``Im a > 0`` sorted by ``|a|`` (stable sort), then real poles by ``|a|``.
    A pair with ``|Im| <= NEAR_REAL max(|a|, mag_floor)`` becomes two real
    poles; of the other pairs only the upper root is read."""
    n = wr.size
    pair_mag = np.empty(n)
    pair_idx = np.empty(n, np.int64)
    reals = np.empty(n)
    n_pair = 0
    n_real = 0
    for i in range(n):
        mag = np.hypot(wr[i], wi[i])
        if abs(wi[i]) <= NEAR_REAL * max(mag, mag_floor):
            # insertion into the sorted real magnitudes
            v = abs(wr[i])
            k = n_real
            while k > 0 and reals[k - 1] > v:
                reals[k] = reals[k - 1]
                k -= 1
            reals[k] = v
            n_real += 1
        elif wi[i] > 0:
            k = n_pair  # stable insertion by magnitude
            while k > 0 and pair_mag[k - 1] > mag:
                pair_mag[k] = pair_mag[k - 1]
                pair_idx[k] = pair_idx[k - 1]
                k -= 1
            pair_mag[k] = mag
            pair_idx[k] = i
            n_pair += 1
    out = np.empty(2 * n_pair + n_real, np.complex128)
    for k in range(n_pair):
        i = pair_idx[k]
        out[2 * k] = complex(-abs(wr[i]), wi[i])
        out[2 * k + 1] = complex(-abs(wr[i]), -wi[i])
    for k in range(n_real):
        out[2 * n_pair + k] = complex(-reals[k], 0.0)
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _pole_change(old, new):  # pragma: no cover - compiled
    """Largest relative distance from each new pole to the nearest old one
    (nearest by squared distance, one square root per pole)."""
    worst = 0.0
    for p in new:
        dist2 = np.inf
        for q in old:
            d = p - q
            dist2 = min(dist2, d.real * d.real + d.imag * d.imag)
        worst = max(worst, np.sqrt(dist2) / max(abs(p), 1e-12))
    return worst


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _relocate(om, w, whr, whi, beta, poles, n_extra, relaxed, work, block_freqs, try_gram):  # pragma: no cover - compiled
    """One relocation step: ``(new poles, ok, condition, rank, triangle,
    gram)`` (:func:`_scaling_function`); the old poles and ``ok = False``
    when the step is degenerate (rank 0, non-finite scaling function or
    eigenvalues). The triangular factor is
    :func:`~stmid.fit.vf_linalg.relocation_factor`'s: from the Gram matrix
    when ``try_gram`` and it is accepted (``gram`` true), else Householder."""
    n = poles.size
    nf = n + n_extra
    up, real = split_poles(poles)
    re_phi = np.zeros(n)
    r, gram = relocation_factor(om, w, whr, whi, up, real, n_extra, re_phi, work, block_freqs, try_gram)
    ct, dt, cond, rank, tri = _scaling_function(r, nf, n, om.size, re_phi, beta, relaxed)
    if rank == 0 or not np.isfinite(dt):
        return poles, False, cond, rank, tri, gram
    for c in ct:
        if not np.isfinite(c):
            return poles, False, cond, rank, tri, gram
    wr = np.empty(n)
    wi = np.empty(n)
    if not _sigma_zeros(poles, ct, dt, wr, wi):
        return poles, False, cond, rank, tri, gram
    return _stable_ordered(wr, wi, 0.0), True, cond, rank, tri, gram


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def relocate_poles(
    om, w, wh, beta, poles, n_extra, relaxed, max_iterations, tol, block_freqs, conditions, ranks, triangles
):  # pragma: no cover - compiled
    """Relocate the ordered ``poles`` until ``max |a_new - a_old| / |a_new| <
    tol`` or ``max_iterations`` steps, stopping early (old poles kept) at a
    degenerate step. ``w`` are the weights, ``wh = w h``, ``beta`` the weight
    of the relaxation row. Each step's condition number and rank go into
    ``conditions`` and ``ranks`` (length >= ``max_iterations``); where the
    condition number was left for later (NaN), the small system's triangle
    ``T`` (k x k) goes into ``triangles[step, :k, :k]`` (its ``s_max /
    s_min`` is the condition number). The steps take their triangular factor
    from the Gram matrix (:func:`~stmid.fit.vf_linalg.gram_r_factor`) until
    one refuses it, and from Householder QR from then on. Returns ``(poles,
    steps done, converged)``."""
    n = poles.size
    work = np.empty(work_size(om.size, 2 * n + n_extra + 1, block_freqs))
    whr, whi = wh.real.copy(), wh.imag.copy()
    converged = False
    steps = 0
    try_gram = True  # until a step's Gram factor is refused: the condition changes slowly between steps
    for it in range(max_iterations):
        new, ok, cond, rank, tri, try_gram = _relocate(
            om, w, whr, whi, beta, poles, n_extra, relaxed, work, block_freqs, try_gram
        )
        conditions[it] = cond
        ranks[it] = rank
        k = tri.shape[0]
        for i in range(k):  # element by element: a slice assignment compiles numba's
            for j in range(k):  # shape-mismatch error path, seconds of the first compile
                triangles[it, i, j] = tri[i, j]
        steps = it + 1
        if not ok:
            break
        change = _pole_change(poles, new)
        poles = new
        if change < tol:
            converged = True
            break
    return poles, steps, converged


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def fit_residues(om, w, wh, poles, n_extra, block_freqs):  # pragma: no cover - compiled
    """Residues (real basis coefficients), then ``d`` and ``e``, for fixed
    poles: the triangular factor of ``[A_f | w h]`` gives ``R11 x = r12``,
    solved by :func:`lstsq_truncated` (columns scaled by the full system's
    column norms; no condition number)."""
    n = poles.size
    nf = n + n_extra
    up, real = split_poles(poles)
    work = np.empty(work_size(om.size, nf + 1, block_freqs))
    r = r_factor(om, w, wh.real.copy(), wh.imag.copy(), up, real, n_extra, False, np.zeros(n), work, block_freqs)
    col_norm = _column_norms(r[:, :nf], 0)
    return lstsq_truncated(r[:nf, :nf], r[:nf, nf].copy(), col_norm, RANK_RTOL, True)[0]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def residual_rms(om, w, h, poles, x, n_extra):  # pragma: no cover - compiled
    """rms of the fit error ``e = f - h`` of the model with real basis
    coefficients ``x`` (then ``d, e``): weighted, ``sqrt(sum w^2 |e|^2 /
    sum w^2)``, and relative, ``sqrt(mean |e / h|^2)`` (``h = 0`` counted
    as 1)."""
    up, real = split_poles(poles)
    fit_r = np.empty(om.size)
    fit_i = np.empty(om.size)
    model_values(om, up, real, x, n_extra, fit_r, fit_i)
    sum_we = 0.0
    sum_w = 0.0
    sum_rel = 0.0
    for k in range(om.size):
        err = complex(fit_r[k], fit_i[k]) - h[k]
        sum_we += (w[k] * abs(err)) ** 2
        sum_w += w[k] ** 2
        sum_rel += abs(err / (h[k] if h[k] != 0 else 1.0)) ** 2
    return np.sqrt(sum_we / sum_w), np.sqrt(sum_rel / om.size)


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _lexicographic_sort(z):  # pragma: no cover - compiled
    """``z`` sorted by real part, then imaginary part (as ``np.sort_complex``)."""
    out = z.copy()
    for i in range(1, out.size):
        v = out[i]
        k = i
        while k > 0 and (out[k - 1].real > v.real or (out[k - 1].real == v.real and out[k - 1].imag > v.imag)):
            out[k] = out[k - 1]
            k -= 1
        out[k] = v
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def order_paired_poles(p):  # pragma: no cover - compiled
    """Starting poles in the order of :func:`_stable_ordered` when they are
    closed under conjugation -- the lexicographically sorted upper roots and
    conjugated lower roots (``|Im| > NEAR_REAL |a|``) agree to ``1e-9``
    relative; otherwise an empty array (the caller pairs them up itself)."""
    n = p.size
    up = np.empty(n, np.complex128)
    low = np.empty(n, np.complex128)
    n_up = 0
    n_low = 0
    for z in p:
        if abs(z.imag) <= NEAR_REAL * max(abs(z), 1e-300):
            continue
        if z.imag > 0:
            up[n_up] = z
            n_up += 1
        else:
            low[n_low] = np.conj(z)
            n_low += 1
    if n_up != n_low:
        return np.empty(0, np.complex128)
    a = _lexicographic_sort(low[:n_low])
    b = _lexicographic_sort(up[:n_up])
    for i in range(n_up):
        if not abs(a[i] - b[i]) <= 1e-9 * abs(b[i]):
            return np.empty(0, np.complex128)
    return _stable_ordered(p.real.copy(), p.imag.copy(), 1e-300)


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _power_of_two_exponent(x):  # pragma: no cover - compiled
    """``e`` with ``x = m 2^e``, ``0.5 <= m < 1`` (``np.frexp``); 0 for 0."""
    return math.frexp(x)[1]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _complex_residues(x, poles):  # pragma: no cover - compiled
    """Complex residues from the real basis coefficients (ordered poles):
    ``x_1 + j x_2`` and its conjugate for a pair, ``x`` for a real pole."""
    out = np.empty(poles.size, np.complex128)
    j = 0
    while j < poles.size:
        if poles[j].imag > 0:
            out[j] = complex(x[j], x[j + 1])
            out[j + 1] = complex(x[j], -x[j + 1])
            j += 2
        else:
            out[j] = x[j]
            j += 1
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def fit_scaled(om, w, hd, poles, n_extra, relaxed, max_iterations, tol, conditions, ranks, triangles):  # pragma: no cover - compiled
    """The whole vector fit on scaled frequencies ``om = omega / omega_ref``
    for ordered starting ``poles``, weights ``w`` and delay-free data ``hd``.

    The problem is homogeneous in ``w`` and in ``h``: it is solved for ``w``
    and ``h`` scaled by powers of two (exact) so that ``max w = max |w h| ~
    1`` -- no overflow or underflow in the column norms -- and ``c, d, e``
    are scaled back at the end. Then :func:`relocate_poles` (``conditions``,
    ``ranks``, ``triangles`` filled), :func:`fit_residues`, :func:`residual_rms`.

    Returns ``(poles, complex residues, x, rms, rms_rel, steps, converged,
    finite)`` with ``x`` the real coefficients (basis, then ``d, e``), ``rms``
    in units of ``hd`` and ``finite`` False when ``x`` or ``rms`` overflowed.
    """
    block_freqs = BLOCK_FREQS
    n_s = om.size
    e_w = _power_of_two_exponent(np.max(w))
    ws = np.empty(n_s)
    for k in range(n_s):
        ws[k] = math.ldexp(w[k], -e_w)
    big = 0.0
    for k in range(n_s):
        big = max(big, ws[k] * abs(hd[k]))
    e_h = _power_of_two_exponent(big)
    hn = np.empty(n_s, np.complex128)
    wh = np.empty(n_s, np.complex128)
    wh_sq = 0.0
    for k in range(n_s):
        hn[k] = complex(math.ldexp(hd[k].real, -e_h), math.ldexp(hd[k].imag, -e_h))
        wh[k] = ws[k] * hn[k]
        wh_sq += wh[k].real * wh[k].real + wh[k].imag * wh[k].imag
    # weight of the relaxation row: ||wh|| / n_s, summed here (|wh| <= 1 after the
    # scaling, so no overflow) rather than by np.linalg.norm, whose BLAS dznrm2 numba
    # looks up by importing scipy.linalg.cython_blas on its first call
    beta = math.sqrt(wh_sq) / n_s
    poles, steps, converged = relocate_poles(
        om, ws, wh, beta, poles, n_extra, relaxed, max_iterations, tol, block_freqs, conditions, ranks, triangles
    )
    x = fit_residues(om, ws, wh, poles, n_extra, block_freqs)
    rms_n, rms_rel = residual_rms(om, ws, hn, poles, x, n_extra)
    rms = math.ldexp(rms_n, e_h)
    finite = np.isfinite(rms)
    for j in range(x.size):
        x[j] = math.ldexp(x[j], e_h)
        finite &= np.isfinite(x[j])
    return poles, _complex_residues(x, poles), x, rms, rms_rel, steps, converged, finite
