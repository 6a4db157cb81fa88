"""The structured fit's residual and Jacobian, compiled and loaded as native
object code without numba.

:func:`native_residual` gives :class:`NativeResidual`, which evaluates the
weighted residual vector and its Jacobian of :func:`stmid.fit.structured.refine_structured`
with the C function of :mod:`stmid.fit.sf_kernel` (machine code kept by
:mod:`stmid.native` in the user cache directory; compiled on first use). It
is pure arithmetic on the caller's buffers: no allocation, no runtime calls,
nothing that can fail inside.
"""

from __future__ import annotations

import ctypes
import functools
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from .cached_kernel import CachedKernel

__all__ = ["ARGS", "DIMS", "KERNEL", "SOURCES", "NativeResidual", "is_cached", "native_residual"]

#: The C function's arguments, in order (all pointers).
ARGS = ("dims", "consts", "x", "om", "ln_h", "h", "wt", "noisy", "delay", "out_r", "out_j")
#: Slots of ``dims`` (int64).
DIMS = ("n_freqs", "n_params", "n_real_poles", "n_real_zeros", "n_pole_pairs", "n_zero_pairs", "fit_delay",
        "log_kind")

_X, _R, _J = (ARGS.index(name) for name in ("x", "out_r", "out_j"))

_HERE = Path(__file__).parent
#: Files whose compiled code the object is (its cache key, with numba's runtime).
SOURCES = (_HERE / "sf_kernel.py", _HERE / "sf_native.py")
KERNEL = CachedKernel("structured_residual", SOURCES, "sf_kernel")


def is_cached() -> bool:
    """Whether the object of the compiled residual is in the cache."""
    return KERNEL.is_cached()


@functools.cache
def native_residual() -> NativeResidual:
    """The compiled residual from the object cache (built on a miss; loaded once a process)."""
    return NativeResidual(KERNEL.load([ctypes.c_void_p] * len(ARGS)))


class NativeResidual:
    """Residual and Jacobian of one structured-fit problem through the C function ``fun``."""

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
        dims = np.array([n, n_par, *counts, int(bool(fit_delay)), int(bool(log_kind))], np.int64)
        arrays = {
            "consts": np.array([float(f_ref_hz), float(sign)]),
            "om": np.ascontiguousarray(om, np.float64),
            "ln_h": np.ascontiguousarray(ln_h, np.complex128),
            "h": np.ascontiguousarray(h, np.complex128),
            "wt": np.ascontiguousarray(wt, np.float64),
            "noisy": np.ascontiguousarray(noisy, np.uint8),
            "delay": np.ascontiguousarray(delay, np.complex128),
        }
        for name, a in arrays.items():
            if name != "consts" and a.shape != (n,):
                raise ValueError(f"structured residual: {name} has shape {a.shape}, expected ({n},)")
        return BoundResidual(self._fun, dims, arrays)


class BoundResidual:
    """:meth:`NativeResidual.bind`'s result: ``evaluate(x)`` gives fresh
    arrays ``(r, J)``, shape (2N,) and (2N, P)."""

    def __init__(self, fun, dims: NDArray[np.int64], arrays: dict[str, NDArray]) -> None:
        self._fun = fun
        self._keep = (dims, arrays)  # the buffers the pointers below point into
        buffers = {"dims": dims, **arrays}
        self._pointers = [buffers[name].ctypes.data if name in buffers else 0 for name in ARGS]
        self._n, self._n_par = int(dims[0]), int(dims[1])

    def evaluate(self, x: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Residual and Jacobian at ``x`` (length P)."""
        xx = np.ascontiguousarray(x, np.float64)
        if xx.shape != (self._n_par,):
            raise ValueError(f"structured residual: x has shape {xx.shape}, expected ({self._n_par},)")
        r = np.empty(2 * self._n)
        jac = np.empty((2 * self._n, self._n_par))
        pointers = self._pointers
        pointers[_X], pointers[_R], pointers[_J] = xx.ctypes.data, r.ctypes.data, jac.ctypes.data
        self._fun(*pointers)
        return r, jac
