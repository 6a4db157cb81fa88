"""A compiled kernel kept as native object code (:mod:`stmid.native`).

The sweep engine (:mod:`stmid.sim.kernel`), the vector fit
(:mod:`stmid.fit.vf_native`) and the structured residual
(:mod:`stmid.fit.sf_native`) are each a numba ``cfunc`` whose machine code
the user cache directory keeps; :class:`CachedKernel` is what they share:
the cache key (the kernel's source files, and numba's C runtime when its code
calls it), the build (importing the module that defines the ``cfunc`` and
calling its builder compiles it, with numba's own cache keyed by the same
sources), the LLVM IR numba made of it, shipped beside the sources
(:mod:`stmid.shipped_ir`: a first start builds the object from it in 0.1-1
CPU-s, where numba compiles for 1-20 CPU-s), and the check whether a start
has to compile.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["CachedKernel"]


@dataclass(frozen=True)
class CachedKernel:
    """The kernel ``name``, defined by ``sources``; the module ``entry_module``
    has ``builder(*, cache)`` returning its ``cfunc``, made of its function
    ``entry_function`` (numba's cache of what it compiles is keyed by
    ``sources`` too); ``symbols()`` gives the externals its code calls, as for
    :func:`stmid.native.native_kernel`; ``shipped_ir`` is the file of the IR
    numba makes of ``sources`` (``scripts/make_kernel_ir.py`` writes it);
    ``numba_runtime``: whether its code calls numba's C runtime (whose files
    are then part of the key)."""

    name: str
    sources: tuple[Path, ...]
    entry_module: str
    symbols: Callable[[], Mapping[str, int]] | None = None
    shipped_ir: Path | None = None
    builder: str = "compile_entry"
    entry_function: str = "_entry"
    numba_runtime: bool = True

    def key_files(self) -> list[Path]:
        """The files of the cache key: the sources, and numba's C runtime if the code calls it."""
        from .native import numba_runtime_files

        return [*self.sources, *(numba_runtime_files() if self.numba_runtime else ())]

    def build(self, *, cache: bool):
        """Compile the ``cfunc`` (imports numba)."""
        from .cache import numba_cache_keyed_by

        with numba_cache_keyed_by(self.sources):
            entry = importlib.import_module(self.entry_module)
            return getattr(entry, self.builder)(cache=cache)

    def is_cached(self) -> bool:
        """Whether the object is in the cache (a warm start loads it without numba)."""
        from .native import is_cached as object_cached

        try:
            return object_cached(self.name, self.key_files())
        except ImportError:
            return False

    def compiled_somewhere(self) -> bool:
        """Whether a process needs no compile for this kernel: its object is
        in the cache, or the shipped IR is current for the sources, numba and
        this target (the object is then built from it), or, where objects
        cannot be kept, numba's own cache holds the C function
        (``<keyed dir>/<folder tag>/<module>.<entry function>-<line>.py3x.nbi``)."""
        from .cache import keyed_cache_dir

        if self.is_cached() or self._shipped_ir_current():
            return True
        module = self.entry_module.rsplit(".", 1)[-1]
        return any(keyed_cache_dir(self.sources).glob(f"*/{module}.{self.entry_function}-*.nbi"))

    def _shipped_ir_current(self) -> bool:
        """Whether a cold start builds the object from the shipped IR."""
        from . import shipped_ir
        from .native import process_triple

        if self.shipped_ir is None:
            return False
        triple = process_triple()
        return triple is not None and shipped_ir.is_current(self.shipped_ir, self.sources, triple)

    def load(self, argtypes: Sequence[Any]) -> Callable[..., Any]:
        """The ctypes function: from the object cache, else compiled first."""
        from .native import native_kernel

        return native_kernel(self.name, sources=self.key_files(), build=self.build, argtypes=argtypes,
                             symbols=self.symbols, shipped_ir=self.shipped_ir, ir_sources=self.sources)

