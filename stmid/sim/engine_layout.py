"""The sweep engine's argument layout, shared by the engine
(:mod:`.engine`, which reads its raw pointers in this order) and its caller
(:mod:`.kernel`, which packs them): names of the small parameter arrays'
entries and of the C function's pointer arguments, and two block sizes.
"""

from __future__ import annotations

__all__ = ["ARGS", "DIMS", "INT_ARGS", "JOB_F", "JOB_I", "MECH_COLUMN_BLOCK", "N_LOCKIN_COLUMNS", "PRM", "SIG_CHUNK"]

#: Columns of the lock-in accumulators per window.
N_LOCKIN_COLUMNS = 14

#: Layout of the engine's small parameter arrays and its pointer arguments
#: (:mod:`.engine` reads them in this order).
PRM = ("a_pre", "inv_lsb", "ln_lsb", "qmax", "ki", "c1", "ts", "wlim", "vsat", "crash_limit", "log_sp",
       "v_set", "lsb")
DIMS = ("n", "kd", "q1", "n_exp", "n_jobs", "quantise")
JOB_F = ("s0", "amp", "c_arg")
JOB_I = ("start", "length", "is_r", "ramp", "n_settle", "nb", "woff", "boff")
#: Pointer arguments of the C function, in order (all float64 except the int64 ones).
ARGS = ("prm", "dims", "mech", "w_r", "job_f", "job_i", "f0", "rows_re", "rows_im", "plain", "trend",
        "dist", "noise", "log_table", "scratch", "acc", "crash_at", "crash_peak")
INT_ARGS = frozenset({"dims", "job_i", "crash_at"})
#: The engine's matrix is padded with zero columns to a multiple of this (its SIMD block).
MECH_COLUMN_BLOCK = 8
#: Samples of the injection the engine computes ahead, in a loop of their own.
SIG_CHUNK = 64
