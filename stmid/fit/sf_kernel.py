"""The structured fit's residual, its Jacobian and its bounded least-squares
solver as a C function (numba ``cfunc``).

Imported only to compile (a cold start whose shipped IR is not current,
``scripts/make_kernel_ir.py``, or where the machine code cannot be kept):
:func:`compile_entry` returns the ``numba.cfunc`` whose machine code
:mod:`stmid.fit.sf_native` keeps in the user cache directory. The caller's
buffers (:data:`stmid.fit.sf_interface.ARGS`, sizes in
:data:`stmid.fit.sf_interface.DIMS`) are viewed as arrays (``numba.carray``).

What it computes is :class:`stmid.fit.structured._Residual`'s residual
(module docstring of :mod:`stmid.fit.structured`), in closed form on the
imaginary axis ``s = i w``. With ``t = w / (2 pi p)`` for a corner ``p``:

* real pole: ``ln(1 + i t) = ln(1 + t^2) / 2 + i atan t``,
  ``d/d ln p`` of ``-ln(1 + i t)`` is ``i t / (1 + i t) = (t^2 + i t) / (1 + t^2)``;
* real zero, ``nu = f_ref / z`` and ``v = w / (2 pi f_ref)``:
  ``ln(1 + i nu v)`` and ``d/d nu = i v / (1 + i nu v)``;
* pair ``(ln f, zeta)``: ``q = 1 - t^2 + 2 i zeta t``, ``ln q = ln|q| + i arg q``
  (the principal value of each factor, as ``numpy.log``),
  ``d ln q / d ln f = (2 t^2 - 2 i zeta t) / q`` and ``d ln q / d zeta = 2 i t / q``;
* gain and delay: ``ln|C| + i pi [C < 0] - i w T`` (T in
  :data:`stmid.fit.sf_interface.DELAY_UNIT_S`).

Each factor's corner is computed once, then its terms are added over the
points (factors outer, points inner); the last pass forms the weighted log
residual (phase wrapped to (-pi, pi]) or, for ``"complex"`` and at the noisy
points of a log fit, ``w (G - h)`` with the Jacobian ``w G d ln G``.

:func:`solve` is the bounded Levenberg-Marquardt method of
:mod:`stmid.fit.bounded_lm` on this residual, step for step (that module is
its reference, written with numpy; the tests hold the two together), with
the QR and the SVD from SciPy's LAPACK (:func:`stmid.fit.vf_lapack.geqrt`,
:func:`~stmid.fit.vf_lapack.svd`) and every other product an explicit loop:
one call runs a whole refinement.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import types as nt

from ..cache import numba_cache_keyed_by
from .lm_parameters import INITIAL_DAMPING, NOT_FINITE_AT_START, ON_BOUND_RTOL, TO_BOUND
from .sf_interface import ARGS, CONSTS, DELAY_UNIT_S, DIMS, JOB_SOLVE
from .vf_interface import NUMBA_SOURCES as _VF_NUMBA_SOURCES

# vf_lapack's numba cache is the vector fit's group's, whichever kernel imports it first
with numba_cache_keyed_by(_VF_NUMBA_SOURCES):
    from .vf_lapack import geqrt, svd

__all__ = ["compile_entry", "residual_jacobian", "solve"]

_D = {name: i for i, name in enumerate(DIMS)}
_N_DIMS = len(DIMS)
_N_CONSTS = len(CONSTS)
_REF, _SIGN, _TOL = (CONSTS.index(k) for k in ("f_ref_hz", "sign", "tol"))
_JOB, _NF, _NPAR, _NRP, _NRZ, _NPP, _NZP, _FITD, _LOG, _MAXF, _NFEV, _STATUS = (
    _D[k] for k in ("job", "n_freqs", "n_params", "n_real_poles", "n_real_zeros", "n_pole_pairs", "n_zero_pairs",
                    "fit_delay", "log_kind", "max_nfev", "nfev", "status")
)
_TWO_PI = 2.0 * math.pi
#: solve's status when LAPACK's SVD fails (the caller raises LinAlgError).
SVD_FAILED = -1
_JIT = {"nogil": True, "error_model": "numpy"}
#: Inner block size of the step's ``dgeqrt`` (as :mod:`stmid.fit.vf_linalg`'s).
_QR_BLOCK = 8


def compile_entry(*, cache: bool = False):
    """The ``numba.cfunc`` ``void(voidptr * len(ARGS))``: job ``JOB_SOLVE``
    runs :func:`solve`, any other job one :func:`residual_jacobian`."""
    signature = nt.void(*[nt.voidptr] * len(ARGS))
    return numba.cfunc(signature, cache=cache, **_JIT)(_entry)


def _entry(dims_p, consts_p, x_p, lo_p, hi_p, om_p, ln_h_p, h_p, wt_p, noisy_p, delay_p, r_p,
           j_p):  # pragma: no cover - compiled
    dims = numba.carray(dims_p, _N_DIMS, np.int64)
    n = dims[_NF]
    n_par = dims[_NPAR]
    consts = numba.carray(consts_p, _N_CONSTS, np.float64)
    x = numba.carray(x_p, n_par, np.float64)
    om = numba.carray(om_p, n, np.float64)
    ln_h = numba.carray(ln_h_p, n, np.complex128)
    h = numba.carray(h_p, n, np.complex128)
    wt = numba.carray(wt_p, n, np.float64)
    noisy = numba.carray(noisy_p, n, np.uint8)
    delay = numba.carray(delay_p, n, np.complex128)
    r = numba.carray(r_p, 2 * n, np.float64)
    jac = numba.carray(j_p, (2 * n, n_par), np.float64)
    if dims[_JOB] != JOB_SOLVE:
        residual_jacobian(dims, consts[_REF], consts[_SIGN], x, om, ln_h, h, wt, noisy, delay, r, jac)
        return
    lo = numba.carray(lo_p, n_par, np.float64)
    hi = numba.carray(hi_p, n_par, np.float64)
    nfev, status = solve(dims, consts[_REF], consts[_SIGN], consts[_TOL], dims[_MAXF], x, lo, hi, om, ln_h, h, wt,
                         noisy, delay, r, jac)
    dims[_NFEV] = nfev
    dims[_STATUS] = status


@numba.njit(**_JIT)
def residual_jacobian(dims, f_ref_hz, sign, x, om, ln_h, h, wt, noisy, delay, r, jac):  # pragma: no cover - compiled
    """Residual ``r`` (2N: real parts, then imaginary parts) and Jacobian
    ``jac`` (2N x P, row-major) at ``x`` into the given arrays; ``dims`` holds
    the sizes (:data:`stmid.fit.sf_interface.DIMS`), ``sign`` that of C."""
    n = dims[_NF]
    n_par = dims[_NPAR]
    negative = sign < 0.0
    # r holds ln G (real part, then imaginary part) until the last pass
    phase0 = math.pi if negative else 0.0
    fit_delay = dims[_FITD] != 0
    for k in range(n):
        r[k] = x[0]
        r[n + k] = phase0 - om[k] * (x[1] * DELAY_UNIT_S)
        jac[k, 0] = 1.0
        jac[n + k, 0] = 0.0
        jac[k, 1] = 0.0
        jac[n + k, 1] = -om[k] * DELAY_UNIT_S if fit_delay else 0.0
    c = 2
    for _ in range(dims[_NRP]):
        inv = 1.0 / (_TWO_PI * math.exp(x[c]))
        for k in range(n):
            t = om[k] * inv
            d = 1.0 + t * t
            r[k] -= 0.5 * math.log1p(t * t)
            r[n + k] -= math.atan(t)
            jac[k, c] = t * t / d
            jac[n + k, c] = t / d
        c += 1
    v_scale = 1.0 / (_TWO_PI * f_ref_hz)
    for _ in range(dims[_NRZ]):
        nu = x[c]
        for k in range(n):
            v = om[k] * v_scale
            u = nu * v
            d = 1.0 + u * u
            r[k] += 0.5 * math.log1p(u * u)
            r[n + k] += math.atan(u)
            jac[k, c] = nu * v * v / d
            jac[n + k, c] = v / d
        c += 1
    for group in range(2):
        sg = -1.0 if group == 0 else 1.0
        for _ in range(dims[_NPP] if group == 0 else dims[_NZP]):
            inv = 1.0 / (_TWO_PI * math.exp(x[c]))
            zeta = x[c + 1]
            for k in range(n):
                t = om[k] * inv
                qr = 1.0 - t * t
                qi = 2.0 * zeta * t
                q2 = qr * qr + qi * qi
                r[k] += sg * 0.5 * math.log(q2)
                r[n + k] += sg * math.atan2(qi, qr)
                ar = 2.0 * t * t
                ai = -2.0 * zeta * t
                jac[k, c] = sg * (ar * qr + ai * qi) / q2
                jac[n + k, c] = sg * (ai * qr - ar * qi) / q2
                jac[k, c + 1] = sg * (2.0 * t * qi) / q2
                jac[n + k, c + 1] = sg * (2.0 * t * qr) / q2
            c += 2
    log_kind = dims[_LOG] != 0
    for k in range(n):
        lr = r[k] + delay[k].real
        li = r[n + k] + delay[k].imag
        w = wt[k]
        if log_kind and noisy[k] == 0:
            d_im = li - ln_h[k].imag
            r[k] = w * (lr - ln_h[k].real)
            r[n + k] = w * math.atan2(math.sin(d_im), math.cos(d_im))
            for p in range(n_par):
                jac[k, p] *= w
                jac[n + k, p] *= w
        else:
            mag = w * math.exp(lr)
            gr = mag * math.cos(li)
            gi = mag * math.sin(li)
            r[k] = gr - w * h[k].real
            r[n + k] = gi - w * h[k].imag
            for p in range(n_par):
                a = jac[k, p]
                b = jac[n + k, p]
                jac[k, p] = gr * a - gi * b
                jac[n + k, p] = gr * b + gi * a


@numba.njit(**_JIT)
def _dot(a, b):  # pragma: no cover - compiled
    total = 0.0
    for i in range(a.size):
        total += a[i] * b[i]
    return total


@numba.njit(**_JIT)
def _scaled_svd(jc, rc, scale, free, n_free, sv, vt, ut_r):  # pragma: no cover - compiled
    """:func:`stmid.fit.bounded_lm._scaled_svd` of the free columns of ``jc``
    divided by ``scale``: ``sv``, ``vt`` (column-major) and ``ut_r`` filled.
    With more rows than columns: a Householder QR of ``[J D^-1, r]``
    (LAPACK ``dgeqrt``), then the SVD of its ``n_free`` x ``n_free``
    triangle; else the thin SVD. Returns LAPACK's ``info``."""
    n2 = jc.shape[0]
    if n2 <= n_free:
        a = np.empty((n_free, n2)).T  # column-major, as LAPACK takes it
        for c in range(n_free):
            for k in range(n2):
                a[k, c] = jc[k, free[c]] / scale[free[c]]
        u = np.empty((n2, n2)).T
        info = svd(a, sv, u, vt)
        for c in range(n2):
            for k in range(n2):
                ut_r[c] += u[k, c] * rc[k]
        return info
    a = np.empty((n_free + 1, n2)).T
    for c in range(n_free):
        for k in range(n2):
            a[k, c] = jc[k, free[c]] / scale[free[c]]
    for k in range(n2):
        a[k, n_free] = rc[k]
    nb = min(_QR_BLOCK, n_free + 1)
    t = np.empty(nb * (n_free + 1))
    work = np.empty(nb * (n_free + 1))
    info = geqrt(a, nb, t, work)
    if info != 0:
        return info
    tri = np.zeros((n_free, n_free)).T
    for j in range(n_free):
        for i in range(j + 1):
            tri[i, j] = a[i, j]
    u = np.empty((n_free, n_free)).T
    info = svd(tri, sv, u, vt)
    for c in range(n_free):
        for i in range(n_free):
            ut_r[c] += u[i, c] * a[i, n_free]
    return info


@numba.njit(**_JIT)
def solve(dims, f_ref_hz, sign, tol, max_nfev, x, lo, hi, om, ln_h, h, wt, noisy, delay, r,
          jac):  # pragma: no cover - compiled
    """:func:`stmid.fit.bounded_lm.least_squares_bounded` of the residual from
    ``x`` (strictly inside ``lo``-``hi``; the solution is written back), the
    solution's residual and Jacobian into ``r`` and ``jac``. Returns
    ``(nfev, status)``: status :data:`SVD_FAILED` if LAPACK failed,
    :data:`~stmid.fit.lm_parameters.NOT_FINITE_AT_START` if the residual at ``x`` is not finite."""
    n2, n_par = jac.shape
    xc = x.copy()
    rc = np.empty(n2)
    jc = np.empty((n2, n_par))
    x_try = np.empty(n_par)
    r_try = np.empty(n2)
    j_try = np.empty((n2, n_par))
    residual_jacobian(dims, f_ref_hz, sign, xc, om, ln_h, h, wt, noisy, delay, rc, jc)
    nfev = 1
    cost = _dot(rc, rc)
    if not math.isfinite(cost):
        x[:] = xc
        r[:] = rc
        jac[:, :] = jc
        return nfev, NOT_FINITE_AT_START
    fin_lo = np.empty(n_par, np.bool_)
    fin_hi = np.empty(n_par, np.bool_)
    lo_f = np.zeros(n_par)
    hi_f = np.zeros(n_par)
    for p in range(n_par):
        fin_lo[p] = not math.isinf(lo[p])
        fin_hi[p] = not math.isinf(hi[p])
        if fin_lo[p]:
            lo_f[p] = lo[p]
        if fin_hi[p]:
            hi_f[p] = hi[p]
    scale = np.zeros(n_par)
    grad = np.empty(n_par)
    free = np.empty(n_par, np.int64)
    low = np.empty(n_par)
    high = np.empty(n_par)
    step = np.empty(n_par)
    lin = np.empty(n2)
    damping = INITIAL_DAMPING
    growth = 2.0
    status = 0
    while status == 0 and nfev < max_nfev:
        n_free = 0
        g_max = 0.0
        for p in range(n_par):
            norm2 = 0.0
            g = 0.0
            for k in range(n2):
                norm2 += jc[k, p] * jc[k, p]
                g += jc[k, p] * rc[k]
            scale[p] = max(scale[p], math.sqrt(norm2))
            if scale[p] == 0.0:
                scale[p] = 1.0
            grad[p] = g
            held = (fin_lo[p] and xc[p] <= lo_f[p] + ON_BOUND_RTOL * max(1.0, abs(lo_f[p])) and g > 0) or (
                fin_hi[p] and xc[p] >= hi_f[p] - ON_BOUND_RTOL * max(1.0, abs(hi_f[p])) and g < 0)
            if not held:
                free[n_free] = p
                n_free += 1
                g_max = max(g_max, abs(g) / scale[p])
        if g_max < tol:
            status = 1
            break
        n_k = min(n2, n_free)
        sv = np.empty(n_k)
        vt = np.empty((n_free, n_k)).T
        ut_r = np.zeros(n_k)
        if _scaled_svd(jc, rc, scale, free, n_free, sv, vt, ut_r) != 0:
            status = SVD_FAILED
            break
        for p in range(n_par):
            low[p] = xc[p] - TO_BOUND * (xc[p] - lo_f[p]) if fin_lo[p] else -np.inf
            high[p] = xc[p] + TO_BOUND * (hi_f[p] - xc[p]) if fin_hi[p] else np.inf
        coef = np.empty(n_k)
        while nfev < max_nfev:
            for c in range(n_k):
                coef[c] = sv[c] / (sv[c] * sv[c] + damping) * ut_r[c]
            step[:] = 0.0
            for j in range(n_free):
                total = 0.0
                for c in range(n_k):
                    total += vt[c, j] * coef[c]
                step[free[j]] = -total / scale[free[j]]
            dx2 = 0.0
            x2 = 0.0
            for p in range(n_par):
                x_try[p] = min(max(xc[p] + step[p], low[p]), high[p])
                step[p] = x_try[p] - xc[p]
                dx2 += step[p] * step[p]
                x2 += xc[p] * xc[p]
            for k in range(n2):
                total = rc[k]
                for p in range(n_par):
                    total += jc[k, p] * step[p]
                lin[k] = total
            predicted = cost - _dot(lin, lin)
            residual_jacobian(dims, f_ref_hz, sign, x_try, om, ln_h, h, wt, noisy, delay, r_try, j_try)
            nfev += 1
            cost_try = _dot(r_try, r_try)
            actual = cost - cost_try if math.isfinite(cost_try) else -np.inf
            ratio = actual / predicted if predicted > 0 else -1.0
            short = math.sqrt(dx2) < tol * (tol + math.sqrt(x2))
            if actual > 0:
                damping *= max(1.0 / 3.0, 1.0 - (2.0 * ratio - 1.0) ** 3) if ratio > 0 else 1.0
                growth = 2.0
                if actual < tol * cost and ratio > 0.25:
                    status = 2
                elif short:
                    status = 3
                xc, x_try = x_try, xc
                rc, r_try = r_try, rc
                jc, j_try = j_try, jc
                cost = cost_try
                break
            damping *= growth
            growth *= 2.0
            if short:
                status = 3
                break
    x[:] = xc
    r[:] = rc
    jac[:, :] = jc
    return nfev, status
