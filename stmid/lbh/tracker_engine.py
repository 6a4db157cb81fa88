"""The amplitude tracker's sample loop, compiled by numba as a C function
(see :mod:`.tracker_kernel`).

Imported only to compile (a cold start without a current shipped IR):
:func:`compile_tracker` returns the ``numba.cfunc``; :mod:`stmid.native` keeps
its machine code. The arguments are raw pointers: ``prm`` (float64) =
``b0, b1, b2, a1, a2, mu, dphi`` (the band-pass's coefficients with
``a0 = 1`` and the Lyapunov filter's ``gamma / fs`` and ``2 pi Omega / fs``),
``dims`` (int64) = ``n, n0, bandpass, lyapunov`` (samples, time index of the
first one, which stages run), ``x`` (n) the input, ``state`` (4) the
band-pass's ``z0, z1`` and the filter's ``theta1, theta2`` (updated in place),
``v_out`` (n) the band-passed signal and ``amp_out`` (n) the amplitude
estimates ``|theta|``.
"""

from __future__ import annotations

import math

from ..cache import use_numba_cache

use_numba_cache()  # before numba compiles: its cache lives in the user cache directory

import numba  # noqa: E402
from numba import types as nt  # noqa: E402

__all__ = ["compile_tracker"]


def _track(prm, dims, x, state, v_out, amp_out):  # pragma: no cover - compiled
    """Band-pass (direct form II transposed, the operations of
    ``scipy.signal.lfilter`` in its order) then the Lyapunov update (4.8) of
    :meth:`stmid.lbh.filters.LyapunovFilter._loop`, in its order: the same
    numbers as those two, checked in the tests."""
    n, n0, bandpass, lyapunov = dims[0], dims[1], dims[2], dims[3]
    b0, b1, b2, a1, a2, mu, dphi = prm[0], prm[1], prm[2], prm[3], prm[4], prm[5], prm[6]
    z0, z1, t1, t2 = state[0], state[1], state[2], state[3]
    for k in range(n):
        v = x[k]
        if bandpass:
            y = z0 + b0 * v
            z0 = z1 + v * b1 - y * a1
            z1 = v * b2 - y * a2
            v = y
            v_out[k] = v
        if lyapunov:
            ph = dphi * (n0 + k)
            s = math.sin(ph)
            c = math.cos(ph)
            e = v - (t1 * s + t2 * c)
            t1 += mu * e * s
            t2 += mu * e * c
            amp_out[k] = math.sqrt(t1 * t1 + t2 * t2)
    state[0], state[1], state[2], state[3] = z0, z1, t1, t2


def compile_tracker(*, cache: bool = False):
    """numba ``cfunc`` of :func:`_track`; ``cache``: in numba's own cache too
    (when :mod:`stmid.native` cannot keep the machine code)."""
    f64p, i64p = nt.CPointer(nt.float64), nt.CPointer(nt.int64)
    sig = nt.void(f64p, i64p, f64p, f64p, f64p, f64p)
    return numba.cfunc(sig, error_model="numpy", boundscheck=False, cache=cache)(_track)
