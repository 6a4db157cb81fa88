"""Compiled sweep engine: the runs of a swept-sine plan, stepped and demodulated.

The per-sample arithmetic is that of :class:`.loop._Stepper` (the lane engine
of :func:`.loop.run_block`), in the same order of operations, written as
scalar loops and compiled with numba: a run of a swept-sine point is a few
thousand to a few hundred thousand samples of a small linear map, a few
exponentials (the junction at the Gauss nodes of the interval) and the
pre-amplifier filter, which is far below numpy's per-call overhead. Runs are
independent (each starts from its own equilibrium); the results do not depend
on how they are grouped.

Compiled for one thread, once per user, as a C function on raw pointers
(``numba.cfunc``) whose machine code :mod:`stmid.native` keeps in the user
cache directory: a warm start loads it in milliseconds without importing
numba, a first start builds it from the engine's LLVM IR shipped with the
package (:data:`IR_FILE`, see :mod:`stmid.shipped_ir`) in 0.1 CPU-s, and
only an engine whose sources no longer match that IR is compiled by numba. (The parallel ``prange`` build took 2.9 CPU-s to compile against 1.2 s
serial, and on a machine shared by other jobs its threads add CPU time
without making the command cheaper.)

Sample ``i`` of a run (see :mod:`.loop`): the injection
``a env(i) sin(c i)`` (``c = 2 pi f Ts``, raised-cosine fade-in over the
first ``ramp`` samples) on the log set-point or on the command;
``y = ln(ADC(V))``, ``e = r - y``, ``w = clip(ki (c1 e + s) + u)``,
``s += Ts e``; then one interval of the mechanics, junction and
pre-amplifier gives the node currents and
``V[i+1] = sum(nodes * w_r) + a V[i] + noise``, clipped at saturation. A run
stops at its first sample whose largest node current exceeds the crash limit
(``ln(i/i_d) > crash_log_ratio``, or not finite).

Where the work goes, and what the engine does about it (the values are those
of the lane engine's fused matrix, in the same order of summation, so the
results are the same to the last bit; per loop sample on a shared 2-core
machine: Pyadkin 74 ns, Lyding 67 ns, Omicron 64 ns, of which the C
library's exponentials, sines and logarithms are more than half):

* the fused matrix of :func:`.loop._engine_matrices` is mostly the delay
  line's shift; the engine multiplies only its ``n + 2`` rows that reach the
  mechanics and the nodes (the state ``x`` and the two delayed commands the
  interval sees), 8 columns at a time in registers (vector instructions from
  LLVM's SLP vectoriser, :func:`.engine.compile_engine`; the matrix is
  padded with zero columns), and shifts the delay line itself;
* ``ln`` of the A/D code (an integer) is read from a table filled with the
  same ``ln`` on first use;
* the crash test compares the nodes' largest log current with the limit
  (no exponential of the end-of-interval node, which weighs nothing in
  ``V`` nor in the phasor when the pre-amplifier has a pole);
* the C library calls (``exp`` of the nodes, the injection's ``sin``, 64
  samples ahead) sit in loops of their own: every floating-point register
  is caller-saved, so little should be live across them.

In the measuring windows (after ``n_settle`` samples, ``blocks`` windows of
``nb`` samples) the engine accumulates the window lock-ins that
:func:`.sweep._ratios` turns into FRF ratios (the same sums that
:func:`.sweep._lockins` forms from recorded signals):

====  =====================================================================
col   lock-in of
====  =====================================================================
0, 1  ``y`` (the controller's quantised sequence), plain basis
2, 3  ``w``, trend-removing basis (:func:`.sweep._sine_fit_basis`)
4, 5  ``ln(V/V_set)`` of the unquantised ``V`` (at least 1 LSB), plain
6, 7  ``V/V_set``, plain
8, 9  the pre-amplifier noise's share of ``V`` over ``V_set``, plain
10-13 real and imaginary parts of the node currents' per-sample phasor
      (``rows``) against the plain basis (re.cos, re.sin, im.cos, im.sin)
====  =====================================================================
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..cached_kernel import CachedKernel
from .engine_layout import ARGS, DIMS, MECH_COLUMN_BLOCK, N_LOCKIN_COLUMNS, SIG_CHUNK
from .loop import StmLoop, _Stepper

__all__ = ["IR_FILE", "IR_SOURCES", "KERNEL", "N_LOCKIN_COLUMNS", "run_jobs"]  # N_LOCKIN_COLUMNS from .engine_layout

_HERE = Path(__file__).parent
#: The files numba compiles the engine from, and the engine's LLVM IR made
#: from them, shipped with the package (``scripts/make_kernel_ir.py`` writes it).
IR_SOURCES = (_HERE / "engine.py", _HERE / "engine_layout.py")
IR_FILE = _HERE / "engine.ll"


#: The engine as a cached kernel. numba's cache of it (where the object cannot
#: be kept) is keyed by both sources: the engine bakes in engine_layout's
#: constants, and numba would notice an edit of engine.py alone. Its code
#: calls no numba runtime function.
KERNEL = CachedKernel("sweep", IR_SOURCES, "stmid.sim.engine", shipped_ir=IR_FILE, builder="compile_engine",
                      entry_function="_step_runs", numba_runtime=False)


def _kernel():
    """The engine as a C function (:mod:`stmid.native`: cached machine code,
    else built from the shipped IR, else compiled by numba)."""
    return KERNEL.load([ctypes.c_void_p] * len(ARGS))


_LOG_TABLES: dict[tuple[float, float], NDArray[np.float64]] = {}


def _log_table(qmax: float, ln_lsb: float) -> NDArray[np.float64]:
    """``ln(code) + ln(lsb)`` per A/D code, filled by the engine on first use (0 = not yet)."""
    key = (qmax, ln_lsb)
    if key not in _LOG_TABLES:
        _LOG_TABLES[key] = np.zeros(int(qmax) + 1)
    return _LOG_TABLES[key]


def _mechanics_rows(loop: StmLoop, st: _Stepper) -> NDArray[np.float64]:
    """The rows of the fused matrix that reach the mechanics and the nodes:
    the state's ``n``, then ``w[i-kd]`` and ``w[i-kd-1]``; their columns: the
    new state's ``n``, then the nodes', then zeros up to a multiple of
    :data:`MECH_COLUMN_BLOCK`."""
    p = loop.path
    n, kd, nf = p.order, p.kd, st.nf
    rows = [*range(n), st.iw + kd, st.iw + kd + 1]
    cols = [*range(n), *range(nf, st.m.shape[1])]
    width = -(-len(cols) // MECH_COLUMN_BLOCK) * MECH_COLUMN_BLOCK
    out = np.zeros((len(rows), width))
    out[:, : len(cols)] = st.m[np.ix_(rows, cols)]
    return out


def run_jobs(
    loop: StmLoop,
    *,
    runs: dict[str, NDArray],
    dist: NDArray[np.float64],
    noise: NDArray[np.float64],
) -> dict[str, NDArray]:
    """Step and demodulate ``J`` independent runs of ``loop``.

    Parameters
    ----------
    loop
        The :class:`~.loop.StmLoop`: its fused matrix and pre-amplifier
        filter (``_engine``), A/D, PI and limits (as :class:`.loop._Stepper`
        holds them), set-point and crash limit.
    runs
        Per-run arrays: ``offsets`` (J + 1, into ``dist``/``noise``),
        ``f0`` (J, nF), ``s0`` (J,), ``is_r``, ``amp``, ``c_arg``, ``ramp``,
        ``n_settle``, ``nb`` (J,), ``woff`` (J + 1, into the windows),
        ``boff`` (J + 1, into the bases), ``plain`` and ``trend`` (sum nb, 2)
        lock-in weights, ``rows`` (J, q + 1) complex node weights.
    dist, noise
        Flat ``k (d0 + h)`` (nepers) and pre-amplifier noise (V) per sample.

    Returns
    -------
    dict
        ``lockins`` (windows, 14) accumulated sums (module docstring),
        ``crash_at`` (J,) sample of the crash in the run (-1 if none) and
        ``crash_peak`` (J,) its ``ln(i/i_d)``.
    """
    e = loop._engine
    st = _Stepper(loop)
    p = loop.path
    offsets = np.asarray(runs["offsets"], dtype=np.int64)
    n_jobs = offsets.size - 1
    rows = np.asarray(runs["rows"])
    q1 = rows.shape[1]
    # nodes with no weight in V nor in the phasor need no exponential
    n_exp = q1 if (st.w_r[-1] != 0.0 or np.any(rows[:, -1] != 0.0)) else q1 - 1
    a = {
        "prm": np.array([st.a_pre, st.inv_lsb, st.ln_lsb, st.qmax, st.ki, st.c1, st.ts, st.wlim, st.vsat,
                         loop.junction.crash_log_ratio, loop.log_setpoint, e["v_set"], loop.adc.lsb_v], dtype=float),
        "mech": _mechanics_rows(loop, st),
        "w_r": np.ascontiguousarray(st.w_r, dtype=float),
        "job_f": np.stack([runs["s0"], runs["amp"], runs["c_arg"]], axis=1).astype(float),
        "job_i": np.stack([offsets[:-1], np.diff(offsets), runs["is_r"], runs["ramp"], runs["n_settle"], runs["nb"],
                           runs["woff"][:-1], runs["boff"][:-1]], axis=1).astype(np.int64),
        "f0": np.ascontiguousarray(runs["f0"], dtype=float),
        "rows_re": np.ascontiguousarray(rows.real),
        "rows_im": np.ascontiguousarray(rows.imag),
        "plain": np.ascontiguousarray(runs["plain"], dtype=float),
        "trend": np.ascontiguousarray(runs["trend"], dtype=float),
        "dist": np.ascontiguousarray(dist, dtype=float),
        "noise": np.ascontiguousarray(noise, dtype=float),
        "log_table": _log_table(st.qmax, st.ln_lsb) if st.quantise else np.zeros(1),
        # the engine's scratch: x and the two delayed commands, the delay line, out, the currents, the injection
        "scratch": np.zeros(p.order + 2 + p.kd + 2 + 2 * (-(-(p.order + q1) // MECH_COLUMN_BLOCK) * MECH_COLUMN_BLOCK)
                            + SIG_CHUNK),
        "acc": np.zeros((int(runs["woff"][-1]), N_LOCKIN_COLUMNS)),
        "crash_at": np.full(n_jobs, -1, dtype=np.int64),
        "crash_peak": np.zeros(n_jobs),
    }
    dims = {"n": p.order, "kd": p.kd, "q1": q1, "n_exp": n_exp, "n_jobs": n_jobs, "quantise": int(st.quantise)}
    a["dims"] = np.array([dims[name] for name in DIMS], dtype=np.int64)
    for name in ("dist", "noise"):
        if a[name].size != offsets[-1]:
            raise ValueError(f"{name} has {a[name].size} samples, the runs {offsets[-1]}")
    _kernel()(*[a[name].ctypes.data for name in ARGS])
    return {"lockins": a["acc"], "crash_at": a["crash_at"], "crash_peak": a["crash_peak"]}
