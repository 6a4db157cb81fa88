"""Compiled sample loop of the amplitude tracker: band-pass and Lyapunov filter
over a whole array (:meth:`~stmid.lbh.filters.BandPass.process`,
:meth:`~stmid.lbh.filters.LyapunovFilter.process`, and so ``stmid lbh``).

The Lyapunov update (4.8) is a recursion, one sample after the other, that
numpy cannot vectorise; in Python it cost 0.3-0.4 CPU-s per 500 000 samples
of each of ``y`` and ``w`` (``benchmarks/bench_lbh.py``). The band-pass in front of it was
``scipy.signal.lfilter``, whose import costs 0.85 CPU-s. Compiled, both run
at a few nanoseconds per sample, and ``stmid lbh`` on a recording imports
neither. The code is the Python loop's (and lfilter's) operations in their
order, so the numbers are the same (tests: to the last bit against the
Python loop and ``scipy.signal.lfilter``).

As for the simulator's engine (:mod:`stmid.sim.kernel`), the machine code is
kept in the user cache directory (:mod:`stmid.native`): a warm start loads it
without numba, a cold one builds it from the LLVM IR shipped in
:data:`IR_FILE` (``scripts/make_kernel_ir.py`` writes it), and only sources
that no longer match that IR are compiled by numba.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..cached_kernel import CachedKernel

__all__ = ["IR_FILE", "IR_SOURCES", "KERNEL", "track"]

_HERE = Path(__file__).parent
#: The file numba compiles the loop from, and the LLVM IR made from it.
IR_SOURCES = (_HERE / "tracker_engine.py",)
IR_FILE = _HERE / "tracker.ll"

#: The loop as a cached kernel; its code calls no numba runtime function.
KERNEL = CachedKernel("lbh-tracker", IR_SOURCES, "stmid.lbh.tracker_engine", shipped_ir=IR_FILE,
                      builder="compile_tracker", entry_function="_track", numba_runtime=False)


def track(
    x: NDArray[np.float64],
    state: NDArray[np.float64],
    *,
    ba: tuple[NDArray[np.float64], NDArray[np.float64]] | None,
    lyapunov: tuple[float, float, int] | None,
) -> tuple[NDArray[np.float64] | None, NDArray[np.float64] | None]:
    """Run ``x`` through the band-pass ``ba`` (``b``, ``a`` of a 2nd-order
    section with ``a[0] = 1``; None: no band-pass) and then the Lyapunov filter
    ``lyapunov`` = ``(mu, dphi, n0)`` (``gamma / fs``, rad per sample, time
    index of ``x[0]``; None: no filter).

    ``state`` (4,) = band-pass ``z0, z1``, filter ``theta1, theta2``, updated
    in place. Returns the band-passed signal and the amplitude estimates (None
    for a stage not run).
    """
    x = np.ascontiguousarray(x, dtype=float)
    if state.shape != (4,) or state.dtype != np.float64 or not state.flags.c_contiguous:
        raise ValueError("state must be a contiguous float64 array of 4")
    n = x.size
    prm = np.zeros(7)
    if ba is not None:
        b, a = ba
        if len(b) != 3 or len(a) != 3 or a[0] != 1.0:
            raise ValueError("the band-pass must be a second-order section with a[0] = 1")
        prm[:5] = b[0], b[1], b[2], a[1], a[2]
    n0 = 0
    if lyapunov is not None:
        prm[5], prm[6], n0 = lyapunov[0], lyapunov[1], int(lyapunov[2])
    dims = np.array([n, n0, ba is not None, lyapunov is not None], dtype=np.int64)
    v_out = np.empty(n) if ba is not None else np.empty(1)
    amp_out = np.empty(n) if lyapunov is not None else np.empty(1)
    if n:
        KERNEL.load([ctypes.c_void_p] * 6)(prm.ctypes.data, dims.ctypes.data, x.ctypes.data, state.ctypes.data,
                                           v_out.ctypes.data, amp_out.ctypes.data)
    return (v_out if ba is not None else None), (amp_out if lyapunov is not None else None)
