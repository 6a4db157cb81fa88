"""The compiled vector fit as a C function on raw pointers (numba ``cfunc``).

Imported only to compile (a cold start, or when the machine code cannot be
kept): :func:`compile_entry` returns the ``numba.cfunc`` whose machine code
:mod:`stmid.fit.vf_native` keeps in the user cache directory. It wraps the
same compiled functions :func:`stmid.fit.vectfit.vector_fit` calls through
numba (:func:`~stmid.fit.vf_relocation.order_paired_poles` and
:func:`~stmid.fit.vf_relocation.fit_scaled`), viewing the caller's buffers as
arrays of the same types (``numba.carray``: C-contiguous, writable), so the
arithmetic is the same. The buffers and the ``dims`` slots are those of
:data:`stmid.fit.vf_interface.ARGS` and :data:`stmid.fit.vf_interface.DIMS`.
"""

from __future__ import annotations

import numba
import numpy as np
from numba import types as nt

from .vf_interface import ARGS, DIMS, JOB_ORDER, numba_code

__all__ = ["compile_entry"]

_relocation = numba_code()
order_paired_poles = _relocation.order_paired_poles
fit_scaled = _relocation.fit_scaled

_D = {name: i for i, name in enumerate(DIMS)}
_N_DIMS = len(DIMS)
# the slots as constants the compiled code reads
_NS, _NP, _NX, _REL, _IT, _KT = (_D[k] for k in ("n_freqs", "n_poles", "n_extra", "relaxed", "max_iterations",
                                                   "triangle_side"))
_JOB, _DONE, _NOUT, _STEPS, _CONV, _FIN = (_D[k] for k in ("job", "done", "n_out", "steps", "converged", "finite"))


def compile_entry(*, cache: bool = False):
    """The ``numba.cfunc`` of the vector fit (``void(voidptr * len(ARGS))``).

    ``cache`` keeps numba's own compiled code on disk (used when
    :mod:`stmid.native` cannot keep the object). The modules it calls are
    imported with their numba cache keyed by their sources
    (:func:`stmid.fit.vf_interface.numba_code`).
    """
    signature = nt.void(*[nt.voidptr] * len(ARGS))
    return numba.cfunc(signature, cache=cache, nogil=True, error_model="numpy")(_entry)


def _entry(dims_p, tol_p, om_p, w_p, hd_p, poles_p, cond_p, ranks_p, tri_p, out_poles_p, out_res_p, out_x_p,
           out_f_p):  # pragma: no cover - compiled
    """Job ``JOB_ORDER``: ``order_paired_poles`` of the poles into
    ``out_poles`` (``n_out`` of them); otherwise ``fit_scaled`` with its
    results written out. ``done`` is set last: an exception inside leaves it 0."""
    dims = numba.carray(dims_p, _N_DIMS, np.int64)
    n = dims[_NP]
    poles = numba.carray(poles_p, n, np.complex128)
    out_poles = numba.carray(out_poles_p, n, np.complex128)
    if dims[_JOB] == JOB_ORDER:
        ordered = order_paired_poles(poles)
        for i in range(min(ordered.size, n)):
            out_poles[i] = ordered[i]
        dims[_NOUT] = ordered.size
        dims[_DONE] = 1
        return
    n_s = dims[_NS]
    n_extra = dims[_NX]
    n_it = dims[_IT]
    k = dims[_KT]
    om = numba.carray(om_p, n_s, np.float64)
    w = numba.carray(w_p, n_s, np.float64)
    hd = numba.carray(hd_p, n_s, np.complex128)
    conditions = numba.carray(cond_p, n_it, np.float64)
    ranks = numba.carray(ranks_p, n_it, np.int64)
    triangles = numba.carray(tri_p, (n_it, k, k), np.float64)
    tol = numba.carray(tol_p, 1, np.float64)[0]
    p, res, x, rms, rms_rel, steps, converged, finite = fit_scaled(
        om, w, hd, poles, n_extra, dims[_REL] != 0, n_it, tol, conditions, ranks, triangles
    )
    out_res = numba.carray(out_res_p, n, np.complex128)
    out_x = numba.carray(out_x_p, n + n_extra, np.float64)
    out_f = numba.carray(out_f_p, 2, np.float64)
    if p.size != n or x.size != n + n_extra:
        return  # not done: the caller runs numba's code, which shows what happened
    for i in range(n):
        out_poles[i] = p[i]
        out_res[i] = res[i]
    for i in range(n + n_extra):
        out_x[i] = x[i]
    out_f[0] = rms
    out_f[1] = rms_rel
    dims[_NOUT] = n
    dims[_STEPS] = steps
    dims[_CONV] = 1 if converged else 0
    dims[_FIN] = 1 if finite else 0
    dims[_DONE] = 1
