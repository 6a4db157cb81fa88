"""The structured fit's residual, Jacobian and solver, compiled and loaded as
native object code without numba.

:func:`native_residual` gives :class:`NativeResidual`; its :meth:`~NativeResidual.bind`
fixes one problem of :func:`stmid.fit.structured.refine_structured` (the
data, weights and model structure) and returns a :class:`BoundResidual`, which
evaluates the weighted residual and its Jacobian at a parameter vector, or
runs a whole bounded Levenberg-Marquardt refinement in one call
(:func:`stmid.fit.sf_kernel.solve`). The machine code is the C function of
:mod:`stmid.fit.sf_kernel`, kept by :mod:`stmid.native` in the user cache
directory (compiled on first use); it calls SciPy's LAPACK for the SVD and
numba's C runtime for its work arrays (:func:`stmid.native.numba_c_runtime`).
"""

from __future__ import annotations

import ctypes
import functools
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..cached_kernel import CachedKernel
from .bounded_lm import BoundedFit, active_mask
from .externals import kernel_symbols
from .lm_parameters import NOT_FINITE_AT_START
from .sf_interface import ARGS, CONSTS, DIMS, JOB_EVALUATE, JOB_SOLVE

__all__ = ["ARGS", "CONSTS", "DIMS", "JOB_EVALUATE", "JOB_SOLVE", "KERNEL", "SOURCES", "BoundResidual", "NativeResidual",
           "native_residual"]

_D = {name: i for i, name in enumerate(DIMS)}
_C = {name: i for i, name in enumerate(CONSTS)}
_SLOT = {name: i for i, name in enumerate(ARGS)}

_HERE = Path(__file__).parent
#: Files whose compiled code the object is (its cache key, with numba's runtime).
SOURCES = tuple(_HERE / name for name in ("sf_kernel.py", "sf_interface.py", "lm_parameters.py", "vf_lapack.py",
                                          "vf_symbols.py"))


#: The LLVM IR numba makes of SOURCES (``scripts/make_kernel_ir.py``; :mod:`stmid.shipped_ir`).
IR_FILE = _HERE / "structured_fit.ll.gz"
KERNEL = CachedKernel("structured_fit", SOURCES, "stmid.fit.sf_kernel", symbols=kernel_symbols, shipped_ir=IR_FILE)


@functools.cache
def native_residual() -> NativeResidual:
    """The compiled structured fit from the object cache (built on a miss; loaded once a process)."""
    return NativeResidual(KERNEL.load([ctypes.c_void_p] * len(ARGS)))


class NativeResidual:
    """The structured-fit problems of the C function ``fun``."""

    def __init__(self, fun) -> None:
        self._fun = fun

    def bind(
        self,
        counts: tuple[int, int, int, int],
        *,
        f_ref_hz: float,
        sign: float,
        fit_delay: bool,
        log_kind: bool,
        om: NDArray[np.float64],
        ln_h: NDArray[np.complex128],
        h: NDArray[np.complex128],
        wt: NDArray[np.float64],
        noisy: NDArray[np.bool_],
        delay: NDArray[np.complex128],
    ) -> BoundResidual:
        """The problem's fixed inputs, copied once into C-contiguous buffers:
        ``counts`` of real poles, real zeros, pole pairs and zero pairs, the
        angular frequencies ``om`` (rad/s), ``ln h``, ``h``, the weights, the
        noisy points and the fixed delay's factor ``-s T``."""
        n = int(np.size(om))
        n_par = 2 + counts[0] + counts[1] + 2 * (counts[2] + counts[3])
        dims = np.zeros(len(DIMS), np.int64)
        for slot, value in (("n_freqs", n), ("n_params", n_par), ("n_real_poles", counts[0]),
                            ("n_real_zeros", counts[1]), ("n_pole_pairs", counts[2]), ("n_zero_pairs", counts[3]),
                            ("fit_delay", int(bool(fit_delay))), ("log_kind", int(bool(log_kind)))):
            dims[_D[slot]] = value
        arrays = {
            "om": np.ascontiguousarray(om, np.float64),
            "ln_h": np.ascontiguousarray(ln_h, np.complex128),
            "h": np.ascontiguousarray(h, np.complex128),
            "wt": np.ascontiguousarray(wt, np.float64),
            "noisy": np.ascontiguousarray(noisy, np.uint8),
            "delay": np.ascontiguousarray(delay, np.complex128),
        }
        for name, a in arrays.items():
            if a.shape != (n,):
                raise ValueError(f"structured residual: {name} has shape {a.shape}, expected ({n},)")
        consts = np.zeros(len(CONSTS))
        consts[_C["f_ref_hz"]], consts[_C["sign"]] = float(f_ref_hz), float(sign)
        return BoundResidual(self._fun, dims, consts, arrays)


class BoundResidual:
    """One problem of :meth:`NativeResidual.bind`: :meth:`evaluate` and :meth:`solve`."""

    def __init__(self, fun, dims: NDArray[np.int64], consts: NDArray[np.float64], arrays: dict[str, NDArray]) -> None:
        self._fun = fun
        self._dims = dims
        self._consts = consts
        self._keep = arrays  # the buffers the pointers below point into
        buffers = {"dims": dims, "consts": consts, **arrays}
        self._pointers = [buffers[name].ctypes.data if name in buffers else 0 for name in ARGS]
        self.n_freqs, self.n_params = int(dims[_D["n_freqs"]]), int(dims[_D["n_params"]])

    def _vector(self, x: ArrayLike, what: str) -> NDArray[np.float64]:
        out = np.array(x, dtype=np.float64)  # a copy: the kernel may write into it
        if out.shape != (self.n_params,):
            raise ValueError(f"structured residual: {what} has shape {out.shape}, expected ({self.n_params},)")
        return out

    def _run(self, job: int, x, r, jac, lo=None, hi=None) -> None:
        self._dims[_D["job"]] = job
        pointers = self._pointers
        pointers[_SLOT["x"]], pointers[_SLOT["out_r"]], pointers[_SLOT["out_j"]] = (
            x.ctypes.data, r.ctypes.data, jac.ctypes.data)
        pointers[_SLOT["lo"]] = 0 if lo is None else lo.ctypes.data
        pointers[_SLOT["hi"]] = 0 if hi is None else hi.ctypes.data
        self._fun(*pointers)

    def evaluate(self, x: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Residual (2N,) and Jacobian (2N, P) at ``x``."""
        xx = self._vector(x, "x")
        r, jac = np.empty(2 * self.n_freqs), np.empty((2 * self.n_freqs, self.n_params))
        self._run(JOB_EVALUATE, xx, r, jac)
        return r, jac

    def solve(self, x0: ArrayLike, lo: ArrayLike, hi: ArrayLike, *, max_nfev: int, tol: float) -> BoundedFit:
        """:func:`stmid.fit.bounded_lm.least_squares_bounded` of this residual
        from ``x0`` (strictly inside the bounds), compiled: the same method
        and result in one call."""
        x = self._vector(x0, "x0")
        lo_v, hi_v = self._vector(lo, "lo"), self._vector(hi, "hi")
        if not (np.all(lo_v < x) and np.all(x < hi_v)):
            raise ValueError("structured residual: x0 must lie strictly inside the bounds")
        if max_nfev < 1:
            raise ValueError(f"structured residual: max_nfev must be >= 1, got {max_nfev}")
        r, jac = np.empty(2 * self.n_freqs), np.empty((2 * self.n_freqs, self.n_params))
        self._dims[_D["max_nfev"]] = int(max_nfev)
        self._dims[_D["nfev"]] = 0
        self._consts[_C["tol"]] = float(tol)
        self._run(JOB_SOLVE, x, r, jac, lo_v, hi_v)
        status = int(self._dims[_D["status"]])
        if status == NOT_FINITE_AT_START:
            raise ValueError("structured residual: the residual is not finite at the start point")
        if status < 0:
            raise np.linalg.LinAlgError("SVD did not converge in the structured refinement")
        return BoundedFit(x=x, r=r, jac=jac, nfev=int(self._dims[_D["nfev"]]), status=status,
                          active_mask=active_mask(x, lo_v, hi_v, tol))
