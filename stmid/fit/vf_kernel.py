"""Compiled row builder of vector fitting (numba; imported on first use).

One job: write the weighted real rows of the vector-fitting least-squares
systems (:mod:`stmid.fit.vectfit`) for a block of frequencies, in one pass
over the data, straight into the Fortran-ordered block that
:func:`stmid.fit.vf_linalg.r_factor` factors. The basis is the real-coefficient
one of Gustavsen & Semlyen (IEEE TPWRD 14(3), 1999): for a pole pair
``a, conj(a)`` the columns ``1/(s-a) + 1/(s-conj a)`` and
``j/(s-a) - j/(s-conj a)``, for a real pole ``1/(s-a)``, at ``s = j omega``.
"""

from __future__ import annotations

from ..cache import use_numba_cache

use_numba_cache()  # the compiled kernel is cached in the user cache directory

import numba  # noqa: E402

__all__ = ["fill_rows", "model_values"]


@numba.njit(cache=True, nogil=True, inline="always")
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


@numba.njit(cache=True, nogil=True, inline="always")
def _real_column(o, ar):  # pragma: no cover - compiled
    """``1/(j o - a)`` for the real pole ``a = -ar``, as real and imaginary parts."""
    d = 1.0 / (ar * ar + o * o)
    return ar * d, -o * d


@numba.njit(cache=True, nogil=True)
def fill_rows(om, w, wh, up, real, n_extra, sigma, k0, k1, out, re_phi):  # pragma: no cover - compiled
    """Rows of frequencies ``k0 .. k1-1`` into ``out`` (``2 (k1-k0)`` rows:
    real parts, then imaginary parts).

    Columns: the basis at the poles (pairs ``up`` with ``Im > 0`` first, then
    ``real``) times ``w``; ``w`` if ``n_extra >= 1``; ``w s`` if
    ``n_extra == 2``; then with ``sigma`` the basis times ``-w h`` and
    ``-w h``, without it ``w h`` (a right-hand side). ``om`` is the angular
    frequency (``s = j om``), ``wh = w h``. ``re_phi`` accumulates the real
    parts of the basis, ``sum_k Re phi_j(s_k)``.
    """
    npair = up.size
    n = 2 * npair + real.size
    nf = n + n_extra
    c = k1 - k0
    for j in range(npair):
        ar = -up[j].real
        ai = up[j].imag
        for i in range(c):
            k = k0 + i
            wk = w[k]
            p1r, p1i, p2r, p2i = _pair_columns(om[k], ar, ai)
            re_phi[2 * j] += p1r
            re_phi[2 * j + 1] += p2r
            out[i, 2 * j], out[c + i, 2 * j] = wk * p1r, wk * p1i
            out[i, 2 * j + 1], out[c + i, 2 * j + 1] = wk * p2r, wk * p2i
            if sigma:
                hr, hi = wh[k].real, wh[k].imag
                out[i, nf + 2 * j] = hi * p1i - hr * p1r
                out[c + i, nf + 2 * j] = -(hr * p1i + hi * p1r)
                out[i, nf + 2 * j + 1] = hi * p2i - hr * p2r
                out[c + i, nf + 2 * j + 1] = -(hr * p2i + hi * p2r)
    for j in range(real.size):
        col = 2 * npair + j
        ar = -real[j]
        for i in range(c):
            k = k0 + i
            wk = w[k]
            gr, gi = _real_column(om[k], ar)
            re_phi[col] += gr
            out[i, col], out[c + i, col] = wk * gr, wk * gi
            if sigma:
                hr, hi = wh[k].real, wh[k].imag
                out[i, nf + col] = hi * gi - hr * gr
                out[c + i, nf + col] = -(hr * gi + hi * gr)
    for i in range(c):
        k = k0 + i
        if n_extra >= 1:
            out[i, n], out[c + i, n] = w[k], 0.0
        if n_extra == 2:
            out[i, n + 1], out[c + i, n + 1] = 0.0, w[k] * om[k]
        if sigma:
            out[i, nf + n], out[c + i, nf + n] = -wh[k].real, -wh[k].imag
        else:
            out[i, nf], out[c + i, nf] = wh[k].real, wh[k].imag


@numba.njit(cache=True, nogil=True)
def model_values(om, up, real, x, n_extra, out):  # pragma: no cover - compiled
    """``out[k] = sum_j x_j phi_j(j om_k) + d + j om_k e``: the rational model
    with real basis coefficients ``x`` (layout of :func:`fill_rows`; ``d, e``
    follow the pole coefficients as ``n_extra`` says)."""
    npair = up.size
    n = 2 * npair + real.size
    for k in range(om.size):
        o = om[k]
        accr = 0.0
        acci = 0.0
        for j in range(npair):
            p1r, p1i, p2r, p2i = _pair_columns(o, -up[j].real, up[j].imag)
            cr, ci = x[2 * j], x[2 * j + 1]
            accr += cr * p1r + ci * p2r
            acci += cr * p1i + ci * p2i
        for j in range(real.size):
            gr, gi = _real_column(o, -real[j])
            c = x[2 * npair + j]
            accr += c * gr
            acci += c * gi
        if n_extra >= 1:
            accr += x[n]
        if n_extra == 2:
            acci += x[n + 1] * o
        out[k] = complex(accr, acci)
