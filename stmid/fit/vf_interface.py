"""The compiled vector fit's C interface, and the numba modules it is made of.

One job: what :mod:`stmid.fit.vf_entry` (the C function, compiled) and
:mod:`stmid.fit.vf_native` (its ctypes caller) must agree on -- the
function's pointer arguments (:data:`ARGS`), the slots of its ``dims`` array
(:data:`DIMS`) and its job codes -- and :func:`numba_code`, which imports the
numba functions it wraps. This file is part of the compiled object's cache
key (:data:`stmid.fit.vf_native.SOURCES`) and the caller's module is not, so
editing the caller (its docstrings included) leaves the shipped IR and every
user's cached object current.
"""

from __future__ import annotations

import functools
from pathlib import Path

__all__ = ["ARGS", "DIMS", "JOB_FIT", "JOB_ORDER", "NUMBA_SOURCES", "numba_code"]

#: The C function's arguments, in order (all pointers).
ARGS = ("dims", "tol", "om", "w", "hd", "poles", "conditions", "ranks", "triangles", "out_poles", "out_res",
        "out_x", "out_f")
#: Slots of ``dims`` (int64): the job and sizes in, the results' counts and flags out.
DIMS = ("job", "n_freqs", "n_poles", "n_extra", "relaxed", "max_iterations", "triangle_side",
        "done", "n_out", "steps", "converged", "finite")
JOB_ORDER, JOB_FIT = 0, 1

_HERE = Path(__file__).parent
#: The numba modules of vector fitting; they call (and inline) each other, so
#: their numba cache is keyed by all of them (:func:`stmid.cache.numba_cache_keyed_by`),
#: and by vf_symbols.py, whose names for the LAPACK routines vf_lapack's code embeds.
NUMBA_SOURCES = tuple(_HERE / name for name in ("vf_lapack.py", "vf_kernel.py", "vf_linalg.py", "vf_relocation.py",
                                                "vf_symbols.py"))


@functools.cache
def numba_code():
    """:mod:`stmid.fit.vf_relocation`, numba's own compiled vector fit,
    imported on first use (it compiles or loads numba code; ``import stmid``
    stays free of numba), with the numba cache of all compiled
    vector-fitting modules keyed by all their sources
    (:func:`stmid.cache.numba_cache_keyed_by`). The native object is made
    from it; a call the object did not finish runs it."""
    from ..cache import numba_cache_keyed_by

    with numba_cache_keyed_by(NUMBA_SOURCES):
        from . import vf_relocation
    return vf_relocation
