"""The compiled vector fit loaded as native object code, without numba.

One job: run :func:`stmid.fit.vf_relocation.order_paired_poles` and
:func:`stmid.fit.vf_relocation.fit_scaled` -- the same compiled code -- from
the machine code :mod:`stmid.native` keeps in the user cache directory, so
that a warm ``stmid fit`` neither imports numba (0.15 CPU-s) nor loads numba's
cache (0.3 s: numba installs its lowering registries first). The entry point
is the C function of :mod:`stmid.fit.vf_entry` on raw pointers (:data:`ARGS`,
:data:`DIMS`); its code calls SciPy's LAPACK (:mod:`stmid.fit.externals`)
and numba's C runtime (array allocation and its C helpers,
:func:`stmid.native.numba_c_runtime`), whose addresses are registered
before the object is loaded.

:class:`NativeFit` has the two functions' call signatures and results. A
call whose compiled code did not finish (an exception inside, which the C
function cannot raise) runs numba's own function on the same input instead,
which raises it.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..cached_kernel import CachedKernel
from .externals import kernel_symbols
from .vf_interface import ARGS, DIMS, JOB_FIT, JOB_ORDER, NUMBA_SOURCES, numba_code

__all__ = ["ARGS", "DIMS", "KERNEL", "SOURCES", "NativeFit", "native_fit", "numba_code"]

_D = {name: i for i, name in enumerate(DIMS)}

_HERE = Path(__file__).parent
#: Files whose compiled code the object is (its cache key, with numba's runtime).
SOURCES = NUMBA_SOURCES + tuple(_HERE / name for name in ("vf_entry.py", "vf_interface.py"))


#: The LLVM IR numba makes of SOURCES (``scripts/make_kernel_ir.py``; :mod:`stmid.shipped_ir`).
IR_FILE = _HERE / "vectfit.ll.gz"
KERNEL = CachedKernel("vectfit", SOURCES, "stmid.fit.vf_entry", symbols=kernel_symbols, shipped_ir=IR_FILE)


def native_fit() -> NativeFit:
    """The compiled vector fit from the object cache (built on a miss)."""
    return NativeFit(KERNEL.load([ctypes.c_void_p] * len(ARGS)))


class NativeFit:
    """``order_paired_poles`` and ``fit_scaled`` of
    :mod:`stmid.fit.vf_relocation` through the C function ``fun``."""

    def __init__(self, fun) -> None:
        self._fun = fun

    def _call(self, dims: NDArray[np.int64], **arrays: NDArray) -> None:
        self._fun(*[(dims if name == "dims" else arrays[name]).ctypes.data for name in ARGS])

    def order_paired_poles(self, p: NDArray[np.complex128]) -> NDArray[np.complex128]:
        """As :func:`stmid.fit.vf_relocation.order_paired_poles`."""
        p = np.ascontiguousarray(p, dtype=np.complex128)
        dims = np.zeros(len(DIMS), np.int64)
        dims[_D["job"]], dims[_D["n_poles"]] = JOB_ORDER, p.size
        out = np.empty(p.size, np.complex128)
        empty = np.empty(1)
        self._call(dims, tol=empty, om=empty, w=empty, hd=empty, poles=p, conditions=empty, ranks=empty,
                   triangles=empty, out_poles=out, out_res=empty, out_x=empty, out_f=empty)
        if not dims[_D["done"]]:
            return numba_code().order_paired_poles(p)
        return out[: dims[_D["n_out"]]]

    def fit_scaled(self, om, w, hd, poles, n_extra, relaxed, max_iterations, tol, conditions, ranks, triangles):
        """As :func:`stmid.fit.vf_relocation.fit_scaled` (same arguments and
        results; ``conditions``, ``ranks`` and ``triangles`` C-contiguous,
        filled in place, each ``max_iterations`` long: ValueError otherwise)."""
        om, w = (np.ascontiguousarray(a, dtype=np.float64) for a in (om, w))
        hd, poles = (np.ascontiguousarray(a, dtype=np.complex128) for a in (hd, poles))
        n, n_it = poles.size, conditions.size
        # the C function takes one count for the iterations and the per-iteration buffers
        if not (om.size == w.size == hd.size and ranks.size == n_it == triangles.shape[0] == int(max_iterations)
                and triangles.ndim == 3 and triangles.shape[1] == triangles.shape[2]
                and all(a.flags.c_contiguous for a in (conditions, ranks, triangles))
                and conditions.dtype == triangles.dtype == np.float64 and ranks.dtype == np.int64):
            raise ValueError("fit_scaled: arrays of inconsistent shapes or types")
        dims = np.zeros(len(DIMS), np.int64)
        for slot, value in (("job", JOB_FIT), ("n_freqs", om.size), ("n_poles", n), ("n_extra", n_extra),
                            ("relaxed", int(bool(relaxed))), ("max_iterations", n_it),
                            ("triangle_side", triangles.shape[1])):
            dims[_D[slot]] = value
        out_poles = np.empty(n, np.complex128)
        out_res = np.empty(n, np.complex128)
        out_x = np.empty(n + int(n_extra))
        out_f = np.empty(2)
        self._call(dims, tol=np.array([float(tol)]), om=om, w=w, hd=hd, poles=poles, conditions=conditions,
                   ranks=ranks, triangles=triangles, out_poles=out_poles, out_res=out_res, out_x=out_x, out_f=out_f)
        if not dims[_D["done"]]:
            return numba_code().fit_scaled(om, w, hd, poles, n_extra, relaxed, max_iterations, tol, conditions,
                                            ranks, triangles)
        return (out_poles, out_res, out_x, float(out_f[0]), float(out_f[1]), int(dims[_D["steps"]]),
                bool(dims[_D["converged"]]), bool(dims[_D["finite"]]))
