"""The compiled structured fit's C interface.

One job: what :mod:`stmid.fit.sf_kernel` (the C function, compiled) and
:mod:`stmid.fit.sf_native` (its ctypes caller) must agree on -- the
function's pointer arguments (:data:`ARGS`), the slots of its ``dims`` and
``consts`` arrays, its job codes and the unit of the delay parameter. This
file is part of the compiled object's cache key
(:data:`stmid.fit.sf_native.SOURCES`) and the caller's module is not, so
editing the caller (its docstrings included) leaves the shipped IR and every
user's cached object current.
"""

from __future__ import annotations

__all__ = ["ARGS", "CONSTS", "DELAY_UNIT_S", "DIMS", "JOB_EVALUATE", "JOB_SOLVE"]

#: The C function's arguments, in order (all pointers).
ARGS = ("dims", "consts", "x", "lo", "hi", "om", "ln_h", "h", "wt", "noisy", "delay", "out_r", "out_j")
#: Slots of ``dims`` (int64): the job, sizes and budget in, the evaluations and status out.
DIMS = ("job", "n_freqs", "n_params", "n_real_poles", "n_real_zeros", "n_pole_pairs", "n_zero_pairs", "fit_delay",
        "log_kind", "max_nfev", "nfev", "status")
#: Slots of ``consts`` (float64).
CONSTS = ("f_ref_hz", "sign", "tol")
#: Unit of the delay entry of the parameter vector (s): microseconds (a
#: constant of the compiled code; :mod:`stmid.fit.structured` uses it too).
DELAY_UNIT_S = 1e-6
JOB_EVALUATE, JOB_SOLVE = 0, 1
