"""SciPy's LAPACK by address, without importing SciPy.

One job: the addresses of LAPACK routines as ``scipy.linalg.cython_lapack``
calls them (Fortran conventions, every argument a pointer, SciPy's LP64
``int``), so that compiled code (:mod:`stmid.fit.vf_symbols`) and ctypes
calls (:mod:`stmid.fit.vectfit`) run SciPy's own LAPACK, the same library and
the same arithmetic, in a process that never imports SciPy.

Why: importing any of SciPy's subpackages costs a ``stmid fit`` about 0.25
CPU-s, a fifth of the whole command, most of it SciPy's array-API layer
star-importing ``numpy.f2py``, ``numpy.testing`` and their dependencies; the
fit needs a few routines of the library underneath (and two survival
functions, :mod:`stmid.fit.survival`).

Where the library is: SciPy's wheels bundle OpenBLAS (with LAPACK) as
``scipy.libs/libscipy_openblas-<hash>.so`` (Linux, auditwheel; ``.dll`` on
Windows, delvewheel) or ``scipy/.dylibs/libscipy_openblas.dylib`` (macOS,
delocate), with its symbols prefixed ``scipy_``, and ``cython_lapack`` is
linked against it. :func:`bundled_library` finds that file beside the
installed package (``importlib.util.find_spec`` locates SciPy without running
it), accepts it only when ``cython_lapack``'s extension names it (so it is
the library that module calls) and loads it with ctypes; the routine
``dgeqrt`` is then the symbol ``scipy_dgeqrt_``, the very function the
Cython wrapper ``cython_lapack.dgeqrt`` calls. Anything else (SciPy built
against MKL, Accelerate or a system LAPACK, a layout this module does not
know, a missing symbol) and :func:`routine_addresses` takes the addresses of
the Cython wrappers from ``cython_lapack.__pyx_capi__``, importing SciPy:
slower to start, the same routines.
"""

from __future__ import annotations

import ctypes
import functools
from pathlib import Path

from .extension_files import extension_path

__all__ = ["bundled_library", "capsule_addresses", "routine_addresses"]

#: The symbol of routine ``r`` in SciPy's bundled OpenBLAS: ``scipy_<r>_``.
SYMBOL_PREFIX, SYMBOL_SUFFIX = "scipy_", "_"
#: File-name stem of SciPy's bundled OpenBLAS (scipy-openblas32, LP64).
LIBRARY_STEM = "libscipy_openblas"

_capsule_name = ctypes.pythonapi.PyCapsule_GetName
_capsule_name.restype = ctypes.c_char_p
_capsule_name.argtypes = [ctypes.py_object]
_capsule_pointer = ctypes.pythonapi.PyCapsule_GetPointer
_capsule_pointer.restype = ctypes.c_void_p
_capsule_pointer.argtypes = [ctypes.py_object, ctypes.c_char_p]


def _library_candidates(package: Path) -> list[Path]:
    """Files beside the SciPy package ``package`` that may be its bundled OpenBLAS."""
    folders = (package.parent / "scipy.libs", package / ".dylibs")
    return sorted(p for folder in folders if folder.is_dir() for p in folder.glob(f"{LIBRARY_STEM}*"))


@functools.cache
def bundled_library() -> ctypes.CDLL | None:
    """SciPy's bundled OpenBLAS, loaded (see the module docstring), or None
    when this SciPy has none that its ``cython_lapack`` names."""
    try:
        extension = extension_path("scipy.linalg.cython_lapack")
    except ImportError:
        return None
    package = extension.parents[1]  # scipy/linalg/cython_lapack*.so
    linked = extension.read_bytes()
    named = [p for p in _library_candidates(package) if p.name.encode() in linked]
    if len(named) != 1:
        return None
    try:
        return ctypes.CDLL(str(named[0]))
    except OSError:
        return None


def capsule_addresses(routines: tuple[str, ...]) -> dict[str, int]:
    """``{routine: address}`` of the Cython wrappers ``scipy.linalg.cython_lapack``
    (or, for a BLAS routine such as ``dsyrk``, ``scipy.linalg.cython_blas``)
    exports (``__pyx_capi__``, the way Cython exports functions to other
    compiled code); imports SciPy."""
    from scipy.linalg import cython_blas, cython_lapack

    out = {}
    for routine in routines:
        module = cython_lapack if routine in cython_lapack.__pyx_capi__ else cython_blas
        capsule = module.__pyx_capi__[routine]
        address = _capsule_pointer(capsule, _capsule_name(capsule))
        if not address:
            raise ImportError(f"{module.__name__}.{routine} has no address")
        out[routine] = int(address)
    return out


def routine_addresses(routines: tuple[str, ...]) -> dict[str, int]:
    """``{routine: address}`` of SciPy's LAPACK ``routines`` (e.g. ``"dgeqrt"``):
    the bundled library's symbols when :func:`bundled_library` finds it and
    it has them all, else :func:`capsule_addresses`. Either way one source for
    all of them, and callable with ``cython_lapack``'s signatures."""
    lib = bundled_library()
    if lib is not None:
        try:
            return {r: int(ctypes.cast(getattr(lib, f"{SYMBOL_PREFIX}{r}{SYMBOL_SUFFIX}"), ctypes.c_void_p).value)
                    for r in routines}
        except AttributeError:
            pass
    return capsule_addresses(routines)
