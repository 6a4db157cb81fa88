"""A compiled kernel of the fit kept as native object code (:mod:`stmid.native`).

The vector fit (:mod:`stmid.fit.vf_native`) and the structured residual
(:mod:`stmid.fit.sf_native`) are each a numba ``cfunc`` whose machine code
the user cache directory keeps; :class:`CachedKernel` is what they share:
the cache key (the kernel's source files and numba's C runtime), the build
(importing the module that defines the ``cfunc`` compiles it, with numba's
own cache keyed by the same sources), the LLVM IR numba made of it, shipped
beside the sources (:mod:`stmid.shipped_ir`: a first start builds the object
from it in about a second, where numba compiles for 7-20 CPU-s), and the check
whether a start has to compile.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["CachedKernel", "fit_kernels"]


@dataclass(frozen=True)
class CachedKernel:
    """The kernel ``name``, defined by ``sources``; ``entry_module`` (a module
    of this package) has ``compile_entry(*, cache)`` returning its ``cfunc``
    (numba's cache of what it compiles is keyed by ``sources`` too);
    ``symbols()`` gives the externals its code calls, as for
    :func:`stmid.native.native_kernel`; ``shipped_ir`` is the file of the
    IR numba makes of ``sources`` (``scripts/make_kernel_ir.py`` writes it)."""

    name: str
    sources: tuple[Path, ...]
    entry_module: str
    symbols: Callable[[], Mapping[str, int]] | None = None
    shipped_ir: Path | None = None

    def key_files(self) -> list[Path]:
        """The files of the cache key: the sources and numba's C runtime."""
        from ..native import numba_runtime_files

        return [*self.sources, *numba_runtime_files()]

    def build(self, *, cache: bool):
        """Compile the ``cfunc`` (imports numba)."""
        from ..cache import numba_cache_keyed_by

        with numba_cache_keyed_by(self.sources):
            entry = importlib.import_module(f".{self.entry_module}", __package__)
            return entry.compile_entry(cache=cache)

    def is_cached(self) -> bool:
        """Whether the object is in the cache (a warm start loads it without numba)."""
        from ..native import is_cached as object_cached

        try:
            return object_cached(self.name, self.key_files())
        except ImportError:
            return False

    def compiled_somewhere(self) -> bool:
        """Whether a process needs no compile for this kernel: its object is
        in the cache, or the shipped IR is current for the sources, numba and
        this target (the object is then built from it), or, where objects
        cannot be kept, numba's own cache holds the C function
        (``<keyed dir>/<folder tag>/<entry module>._entry-<line>.py3x.nbi``)."""
        from ..cache import keyed_cache_dir

        if self.is_cached() or self._shipped_ir_current():
            return True
        return any(keyed_cache_dir(self.sources).glob(f"*/{self.entry_module}._entry-*.nbi"))

    def _shipped_ir_current(self) -> bool:
        """Whether a cold start builds the object from the shipped IR."""
        from .. import shipped_ir
        from ..native import process_triple

        if self.shipped_ir is None:
            return False
        triple = process_triple()
        return triple is not None and shipped_ir.is_current(self.shipped_ir, self.sources, triple)

    def load(self, argtypes: Sequence[Any]) -> Callable[..., Any]:
        """The ctypes function: from the object cache, else compiled first."""
        from ..native import native_kernel

        return native_kernel(self.name, sources=self.key_files(), build=self.build, argtypes=argtypes,
                             symbols=self.symbols, shipped_ir=self.shipped_ir, ir_sources=self.sources)


def fit_kernels() -> tuple[CachedKernel, ...]:
    """The fit's compiled kernels: the vector fit and the structured
    refinement (their modules are imported here, on first use: they import
    this one)."""
    from . import sf_native, vf_native

    return vf_native.KERNEL, sf_native.KERNEL
