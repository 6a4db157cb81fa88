"""The structured fit's residual and Jacobian as a C function (numba ``cfunc``).

Imported only to compile (a cold start, or where the machine code cannot be
kept): :func:`compile_entry` returns the ``numba.cfunc`` whose machine code
:mod:`stmid.fit.sf_native` keeps in the user cache directory. The caller's
buffers (:data:`stmid.fit.sf_native.ARGS`, sizes in
:data:`stmid.fit.sf_native.DIMS`) are viewed as arrays (``numba.carray``).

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
  :data:`stmid.fit.structured.DELAY_UNIT_S`).

Each factor's corner is computed once, then its terms are added over the
points (factors outer, points inner); the last pass forms the weighted log
residual (phase wrapped to (-pi, pi]) or, for ``"complex"`` and at the noisy
points of a log fit, ``w (G - h)`` with the Jacobian ``w G d ln G``.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import types as nt

from .sf_native import ARGS, DIMS

__all__ = ["compile_entry"]

_D = {name: i for i, name in enumerate(DIMS)}
_N_DIMS = len(DIMS)
_NF, _NPAR, _NRP, _NRZ, _NPP, _NZP, _FITD, _LOG = (
    _D[k] for k in ("n_freqs", "n_params", "n_real_poles", "n_real_zeros", "n_pole_pairs", "n_zero_pairs",
                    "fit_delay", "log_kind")
)
_TWO_PI = 2.0 * math.pi
#: stmid.fit.structured.DELAY_UNIT_S (a constant of the compiled code; checked by the tests).
_DELAY_UNIT_S = 1e-6


def compile_entry(*, cache: bool = False):
    """The ``numba.cfunc`` ``void(voidptr * len(ARGS))`` of the residual and Jacobian."""
    signature = nt.void(*[nt.voidptr] * len(ARGS))
    return numba.cfunc(signature, cache=cache, nogil=True, error_model="numpy")(_entry)


def _entry(dims_p, consts_p, x_p, om_p, ln_h_p, h_p, wt_p, noisy_p, delay_p, r_p, j_p):  # pragma: no cover - compiled
    """Residual ``r`` (2N: real parts, then imaginary parts) and Jacobian
    ``J`` (2N x P, row-major) at ``x``; see the module docstring."""
    dims = numba.carray(dims_p, _N_DIMS, np.int64)
    n = dims[_NF]
    n_par = dims[_NPAR]
    consts = numba.carray(consts_p, 2, np.float64)
    f_ref_hz = consts[0]
    negative = consts[1] < 0.0
    x = numba.carray(x_p, n_par, np.float64)
    om = numba.carray(om_p, n, np.float64)
    ln_h = numba.carray(ln_h_p, n, np.complex128)
    h = numba.carray(h_p, n, np.complex128)
    wt = numba.carray(wt_p, n, np.float64)
    noisy = numba.carray(noisy_p, n, np.uint8)
    delay = numba.carray(delay_p, n, np.complex128)
    r = numba.carray(r_p, 2 * n, np.float64)
    jac = numba.carray(j_p, (2 * n, n_par), np.float64)
    # r holds ln G (real part, then imaginary part) until the last pass
    phase0 = math.pi if negative else 0.0
    fit_delay = dims[_FITD] != 0
    for k in range(n):
        r[k] = x[0]
        r[n + k] = phase0 - om[k] * (x[1] * _DELAY_UNIT_S)
        jac[k, 0] = 1.0
        jac[n + k, 0] = 0.0
        jac[k, 1] = 0.0
        jac[n + k, 1] = -om[k] * _DELAY_UNIT_S if fit_delay else 0.0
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
