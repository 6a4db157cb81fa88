"""Where a C extension module's file is, without importing its package.

One job: :func:`extension_path` finds ``numba._helperlib`` or
``scipy.linalg.cython_lapack`` on disk from the package's import spec, so that
stmid can load numba's runtime (:mod:`stmid.native`) or read which library
SciPy's LAPACK wrappers link (:mod:`stmid.scipy_lapack`) in a process that
never runs ``import numba`` or ``import scipy``.
"""

from __future__ import annotations

import importlib.machinery
import importlib.util
from pathlib import Path

__all__ = ["extension_path"]


def extension_path(module: str) -> Path:
    """File of the C extension ``module`` (dotted name, e.g.
    ``"numba.core.runtime._nrt_python"``): the top package located by
    ``importlib.util.find_spec`` (not run), then the sub-packages' folders and
    the first of this interpreter's extension suffixes that exists. Raises
    ``ImportError`` when the package is not installed or has no such file."""
    top, *packages, leaf = module.split(".")
    spec = importlib.util.find_spec(top)
    if spec is None or not spec.submodule_search_locations:
        raise ImportError(f"{top} is not installed")
    folder = Path(next(iter(spec.submodule_search_locations)), *packages)
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        if (folder / (leaf + suffix)).is_file():
            return folder / (leaf + suffix)
    raise ImportError(f"no C extension {module} in {folder}")
