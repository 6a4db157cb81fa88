"""Compiled row builder of vector fitting (numba; imported on first use).

One job: write the weighted real rows of the vector-fitting least-squares
systems (:mod:`stmid.fit.vectfit`) for a block of frequencies straight into
the column-major block that :func:`stmid.fit.vf_linalg.r_factor` factors (or
:func:`~stmid.fit.vf_linalg.gram_r_factor` sums into a Gram matrix). The basis
is the real-coefficient one of Gustavsen & Semlyen (IEEE TPWRD 14(3), 1999): for a pole pair
``a, conj(a)`` the columns ``1/(s-a) + 1/(s-conj a)`` and
``j/(s-a) - j/(s-conj a)``, for a real pole ``1/(s-a)``, at ``s = j omega``.
"""

from __future__ import annotations

from ..cache import use_numba_cache

use_numba_cache()  # the compiled kernel is cached in the user cache directory

import numba  # noqa: E402

__all__ = ["fill_rows", "model_values"]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _pair_columns(o, ar, ai):  # pragma: no cover - compiled
    """``g1 + g2`` and ``j (g1 - g2)`` at ``s = j o`` for the pair with
    ``-Re a = ar``, ``Im a = ai`` (``g1 = 1/(s-a)``, ``g2 = 1/(s-conj a)``),
    as real and imaginary parts."""
    x1 = o - ai
    d1 = 1.0 / (ar * ar + x1 * x1)
    x2 = o + ai
    d2 = 1.0 / (ar * ar + x2 * x2)
    g1r, g1i = ar * d1, -x1 * d1
    g2r, g2i = ar * d2, -x2 * d2
    return g1r + g2r, g1i + g2i, g2i - g1i, g1r - g2r


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _real_column(o, ar):  # pragma: no cover - compiled
    """``1/(j o - a)`` for the real pole ``a = -ar``, as real and imaginary parts."""
    d = 1.0 / (ar * ar + o * o)
    return ar * d, -o * d


#: One compiled signature (contiguous 1-D arrays; flags and offsets at run
#: time), so that callers' constant arguments do not each compile a copy.
_FILL_ROWS_SIGNATURE = (
    "void(float64[::1], float64[::1], float64[::1], float64[::1], complex128[::1], float64[::1], int64,"
    " boolean, int64, int64, float64[::1], int64, int64, float64[::1], float64[::1])"
)


@numba.njit(_FILL_ROWS_SIGNATURE, cache=True, nogil=True, error_model="numpy")
def fill_rows(om, w, whr, whi, up, real, n_extra, sigma, k0, k1, buf, ld, top, re_phi, tmp):  # pragma: no cover - compiled
    """Rows of frequencies ``k0 .. k1-1`` (``2 (k1-k0)`` rows: real parts,
    then imaginary parts) into the column-major matrix held by the 1-D
    ``buf`` with leading dimension ``ld``, from row ``top`` on.

    Columns: the basis at the poles (pairs ``up`` with ``Im > 0`` first, then
    ``real``) times ``w``; ``w`` if ``n_extra >= 1``; ``w s`` if
    ``n_extra == 2``; then with ``sigma`` the basis times ``-w h`` and
    ``-w h``, without it ``w h`` (a right-hand side). ``om`` is the angular
    frequency (``s = j om``), ``whr + j whi = w h``. ``re_phi`` accumulates
    the real parts of the basis, ``sum_k Re phi_j(s_k)`` (in the order of
    ``k``); ``tmp`` holds at least ``2 (k1-k0)`` doubles of scratch.

    Each column is written by its own unit-stride loop over the frequencies
    (division by zero gives inf, no exception: ``error_model="numpy"``), which
    the compiler turns into SIMD code.
    """
    npair = up.size
    n = 2 * npair + real.size
    nf = n + n_extra
    c = k1 - k0
    o, wk, hr, hi = om[k0:k1], w[k0:k1], whr[k0:k1], whi[k0:k1]
    t1, t2 = tmp[:c], tmp[c : 2 * c]
    for j in range(npair + real.size):
        col = 2 * j if j < npair else npair + j  # pairs take two columns
        b1 = col * ld + top
        f_r, f_i = buf[b1 : b1 + c], buf[b1 + c : b1 + 2 * c]
        s1 = (nf + col) * ld + top
        s_r, s_i = buf[s1 : s1 + c], buf[s1 + c : s1 + 2 * c]
        if j < npair:
            ar, ai = -up[j].real, up[j].imag
            b2, s2 = b1 + ld, s1 + ld
            f2_r, f2_i = buf[b2 : b2 + c], buf[b2 + c : b2 + 2 * c]
            s2_r, s2_i = buf[s2 : s2 + c], buf[s2 + c : s2 + 2 * c]
            for i in range(c):
                p1r, p1i, p2r, p2i = _pair_columns(o[i], ar, ai)
                t1[i], t2[i] = p1r, p2r
                f_r[i], f_i[i] = wk[i] * p1r, wk[i] * p1i
                f2_r[i], f2_i[i] = wk[i] * p2r, wk[i] * p2i
                if sigma:
                    s_r[i] = hi[i] * p1i - hr[i] * p1r
                    s_i[i] = -(hr[i] * p1i + hi[i] * p1r)
                    s2_r[i] = hi[i] * p2i - hr[i] * p2r
                    s2_i[i] = -(hr[i] * p2i + hi[i] * p2r)
            acc1, acc2 = re_phi[col], re_phi[col + 1]
            for i in range(c):
                acc1 += t1[i]
                acc2 += t2[i]
            re_phi[col], re_phi[col + 1] = acc1, acc2
        else:
            ar = -real[j - npair]
            for i in range(c):
                gr, gi = _real_column(o[i], ar)
                t1[i] = gr
                f_r[i], f_i[i] = wk[i] * gr, wk[i] * gi
                if sigma:
                    s_r[i] = hi[i] * gi - hr[i] * gr
                    s_i[i] = -(hr[i] * gi + hi[i] * gr)
            acc1 = re_phi[col]
            for i in range(c):
                acc1 += t1[i]
            re_phi[col] = acc1
    if n_extra >= 1:  # d: real rows w, imaginary rows 0
        b1 = n * ld + top
        for i in range(c):
            buf[b1 + i], buf[b1 + c + i] = wk[i], 0.0
    if n_extra == 2:  # e s: real rows 0, imaginary rows w om
        b1 = (n + 1) * ld + top
        for i in range(c):
            buf[b1 + i], buf[b1 + c + i] = 0.0, wk[i] * o[i]
    last = (nf + n if sigma else nf) * ld + top
    sign = -1.0 if sigma else 1.0
    for i in range(c):
        buf[last + i] = sign * hr[i]
        buf[last + c + i] = sign * hi[i]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def model_values(om, up, real, x, n_extra, out_r, out_i):  # pragma: no cover - compiled
    """``out_r[k] + j out_i[k] = sum_j x_j phi_j(j om_k) + d + j om_k e``: the
    rational model with real basis coefficients ``x`` (layout of
    :func:`fill_rows`; ``d, e`` follow the pole coefficients as ``n_extra``
    says). Summed pole by pole, each pole in a unit-stride (SIMD) loop over
    the frequencies."""
    npair = up.size
    n = 2 * npair + real.size
    out_r[:] = 0.0
    out_i[:] = 0.0
    for j in range(npair):
        ar, ai = -up[j].real, up[j].imag
        cr, ci = x[2 * j], x[2 * j + 1]
        for k in range(om.size):
            p1r, p1i, p2r, p2i = _pair_columns(om[k], ar, ai)
            out_r[k] += cr * p1r + ci * p2r
            out_i[k] += cr * p1i + ci * p2i
    for j in range(real.size):
        ar = -real[j]
        c = x[2 * npair + j]
        for k in range(om.size):
            gr, gi = _real_column(om[k], ar)
            out_r[k] += c * gr
            out_i[k] += c * gi
    for k in range(om.size):
        if n_extra >= 1:
            out_r[k] += x[n]
        if n_extra == 2:
            out_i[k] += x[n + 1] * om[k]
