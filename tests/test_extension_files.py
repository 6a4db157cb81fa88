"""Where a C extension module's file is (stmid.extension_files.extension_path).

Truth: the ``__file__`` of the same modules once imported.
"""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

from stmid.extension_files import extension_path


@pytest.mark.parametrize(
    "module", ["numba._helperlib", "numba.core.runtime._nrt_python", "scipy.linalg.cython_lapack", "numpy._core._multiarray_umath"]
)
def test_the_file_is_the_imported_modules(module):
    assert extension_path(module) == Path(importlib.import_module(module).__file__)


def test_a_missing_package_or_module_is_an_import_error():
    with pytest.raises(ImportError, match="no_such_package_xyz is not installed"):
        extension_path("no_such_package_xyz.mod")
    with pytest.raises(ImportError, match="no C extension numba.no_such_ext"):
        extension_path("numba.no_such_ext")
