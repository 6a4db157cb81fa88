"""SciPy's LAPACK without importing SciPy (stmid.scipy_lapack).

Truths: ``scipy.linalg.cython_lapack``'s own exported functions (the capsule
addresses numba resolves), whose results the bundled library's symbols must
reproduce bit for bit on the same inputs; a fresh interpreter's
``sys.modules``.
"""

from __future__ import annotations

import ctypes
import importlib.machinery
import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from stmid import scipy_lapack
from stmid.extension_files import extension_path
from stmid.scipy_lapack import bundled_library, capsule_addresses, routine_addresses

ROUTINES = ("dgeqrt", "dgesdd", "dgeev", "dpotrf", "dtrtri", "dsyrk", "dggev")
_VOID = ctypes.c_void_p


def _call(address: int, *args) -> None:
    """Call a Fortran LAPACK routine at ``address``: numpy arrays by their data,
    ints as C ints, bytes as characters (everything by pointer)."""
    keep, ptrs = [], []
    for a in args:
        if isinstance(a, np.ndarray):
            ptrs.append(a.ctypes.data)
        else:
            box = ctypes.create_string_buffer(a) if isinstance(a, bytes) else ctypes.c_int(a)
            keep.append(box)
            ptrs.append(ctypes.addressof(box))
    ctypes.CFUNCTYPE(None, *[_VOID] * len(ptrs))(address)(*ptrs)


def _run_all(addresses: dict[str, int], seed: int) -> list[np.ndarray]:
    """dgeqrt, dgesdd, dgeev, then dsyrk, dpotrf, dtrtri and dggev (each when given), of one
    random problem through ``addresses``."""
    rng = np.random.default_rng(seed)
    m, n, nb = 57, 11, 4
    tall = np.asfortranarray(rng.normal(size=(m, n)))
    sq, sq_b = (np.asfortranarray(rng.normal(size=(n, n))) for _ in range(2))
    info = np.zeros(1, np.intc)
    out = []
    a = tall.copy(order="F")
    t, work = np.zeros((nb, n), order="F"), np.zeros(nb * n)
    _call(addresses["dgeqrt"], m, n, nb, a, m, t, nb, work, info)
    out += [a, t, info.copy()]
    a, s, u, vt = tall.copy(order="F"), np.zeros(n), np.zeros((m, n), order="F"), np.zeros((n, n), order="F")
    iwork, work = np.zeros(8 * n, np.intc), np.zeros(4 * n * n + 8 * n + m)
    _call(addresses["dgesdd"], b"S", m, n, a, m, s, u, m, vt, n, work, work.size, iwork, info)
    out += [s, u, vt, info.copy()]
    a, wr, wi, work = sq.copy(order="F"), np.zeros(n), np.zeros(n), np.zeros(8 * n)
    _call(addresses["dgeev"], b"N", b"N", n, a, n, wr, wi, np.zeros(1), 1, np.zeros(1), 1, work, work.size, info)
    out += [wr, wi, info.copy()]
    if "dsyrk" in addresses:  # BLAS: C = tall^T tall (upper triangle), no info
        c = np.zeros((n, n), order="F")
        _call(addresses["dsyrk"], b"U", b"T", n, m, np.ones(1), tall.copy(order="F"), m, np.zeros(1), c, n)
        out += [c]
    spd = np.asfortranarray(tall.T @ tall)
    if "dpotrf" in addresses:
        a = spd.copy(order="F")
        _call(addresses["dpotrf"], b"U", n, a, n, info)
        out += [a, info.copy()]
    if "dtrtri" in addresses:
        a = np.asfortranarray(np.triu(sq) + n * np.eye(n))
        _call(addresses["dtrtri"], b"U", b"N", n, a, n, info)
        out += [a, info.copy()]
    if "dggev" not in addresses:
        return out
    a, b, ab = sq.copy(order="F"), sq_b.copy(order="F"), np.zeros((3, n))
    work = np.zeros(16 * n)
    _call(addresses["dggev"], b"N", b"N", n, a, n, b, n, ab[0], ab[1], ab[2], np.zeros(1), 1, np.zeros(1), 1,
          work, work.size, info)
    out += [ab, info.copy()]
    return out


def test_this_scipy_bundles_its_lapack_and_it_is_found():
    # SciPy's wheels for this platform ship scipy.libs/libscipy_openblas-*.so;
    # the tests' environment installs them, so the fast path must be taken here
    # (elsewhere routine_addresses falls back, tested below).
    lib = bundled_library()
    assert lib is not None
    assert Path(lib._name).name.startswith(scipy_lapack.LIBRARY_STEM)
    got = routine_addresses(ROUTINES)
    assert set(got) == set(ROUTINES)
    # the very library cython_lapack calls: the dynamic loader, asked for the symbols
    # through the extension's own dependencies (its RPATH), finds the same addresses
    from scipy.linalg import cython_lapack

    extension = Path(cython_lapack.__file__)  # the imported module's own file
    assert extension_path("scipy.linalg.cython_lapack") == extension
    linked = ctypes.CDLL(str(extension))
    for r in ROUTINES:
        assert ctypes.cast(getattr(linked, f"scipy_{r}_"), ctypes.c_void_p).value == got[r]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_bundled_symbols_compute_what_cython_lapack_computes_bit_for_bit(seed):
    fast, wrapped = routine_addresses(ROUTINES), capsule_addresses(ROUTINES)
    assert all(fast[r] != wrapped[r] for r in ROUTINES)  # really the two paths
    for got, want in zip(_run_all(fast, seed), _run_all(wrapped, seed), strict=True):
        np.testing.assert_array_equal(got, want)
    # and the routines did their job: an SVD of the tall matrix, LAPACK info 0
    got = _run_all(fast, seed)
    rng = np.random.default_rng(seed)
    tall = rng.normal(size=(57, 11))
    np.testing.assert_allclose(got[3], np.linalg.svd(tall, compute_uv=False), rtol=1e-12, atol=0)
    gram, chol, inverse = got[10], got[11], got[13]
    np.testing.assert_allclose(np.triu(gram), np.triu(tall.T @ tall), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(np.triu(chol), np.linalg.cholesky(tall.T @ tall).T, rtol=1e-10, atol=1e-12)
    tri = np.triu(rng.normal(size=(11, 11))) + 11 * np.eye(11)  # _run_all's next draw
    np.testing.assert_allclose(np.triu(inverse) @ tri, np.eye(11), rtol=0, atol=1e-13)
    assert all(int(x[0]) == 0 for x in (got[2], got[6], got[9], got[12], got[14], got[16]))


def test_the_compiled_fits_lapack_symbols_compute_what_cython_lapack_computes():
    from stmid.fit.externals import lapack_symbols
    from stmid.fit.vf_symbols import LAPACK_ROUTINES, lapack_symbol

    symbols = lapack_symbols()
    assert set(symbols) == {lapack_symbol(r) for r in LAPACK_ROUTINES}
    by_routine = {r: symbols[lapack_symbol(r)] for r in LAPACK_ROUTINES}
    for got, want in zip(_run_all(by_routine, 3), _run_all(capsule_addresses(LAPACK_ROUTINES), 3), strict=True):
        np.testing.assert_array_equal(got, want)


def test_without_a_bundled_library_the_addresses_are_cython_lapacks(monkeypatch):
    from numba.extending import get_cython_function_address

    monkeypatch.setattr(scipy_lapack, "bundled_library", lambda: None)
    got = routine_addresses(ROUTINES)
    for r in ROUTINES:
        module = "scipy.linalg.cython_blas" if r == "dsyrk" else "scipy.linalg.cython_lapack"
        assert got[r] == get_cython_function_address(module, r)


def test_a_library_missing_a_symbol_falls_back_for_all(monkeypatch):
    real = bundled_library()

    class _Partial:
        def __getattr__(self, name):
            if name == "scipy_dgeev_":
                raise AttributeError(name)
            return getattr(real, name)

    monkeypatch.setattr(scipy_lapack, "bundled_library", lambda: _Partial())
    assert routine_addresses(ROUTINES) == capsule_addresses(ROUTINES)


def test_a_library_cython_lapack_does_not_name_is_refused(tmp_path, monkeypatch):
    # a look-alike file beside a fake scipy package: its extension names another library
    pkg = tmp_path / "scipy"
    (pkg / "linalg").mkdir(parents=True)
    (tmp_path / "scipy.libs").mkdir()
    (tmp_path / "scipy.libs" / "libscipy_openblas-aaaa.so").write_bytes(b"\x7fELF not a library")
    ext = pkg / "linalg" / f"cython_lapack{importlib.machinery.EXTENSION_SUFFIXES[0]}"
    ext.write_bytes(b"... libscipy_openblas-bbbb.so ...")

    class _Spec:
        submodule_search_locations = [str(pkg)]

    monkeypatch.setattr(importlib.util, "find_spec", lambda name: _Spec())
    scipy_lapack.bundled_library.cache_clear()
    try:
        assert scipy_lapack.bundled_library() is None
        ext.write_bytes(b"... libscipy_openblas-aaaa.so ...")  # named, but not a loadable library
        scipy_lapack.bundled_library.cache_clear()
        assert scipy_lapack.bundled_library() is None
    finally:
        monkeypatch.undo()
        scipy_lapack.bundled_library.cache_clear()
    assert scipy_lapack.bundled_library() is not None


def test_a_whole_fit_command_imports_no_scipy(tmp_path):
    # what the fit took from SciPy: LAPACK (now by address), the chi-square and F
    # survival functions (stmid.fit.survival), and numba's dznrm2 (the vector fit
    # sums its norm itself); the probe can fail: the same process with scipy.linalg
    # imported is seen
    root = Path(__file__).resolve().parents[1]
    probe = (
        "import sys, io, contextlib\nfrom stmid.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        f"    rc = main(['fit', {str(root / 'data' / 'pyadkin')!r}, '--out', sys.argv[1]])\n"
        "{extra}"
        "print(rc, sorted(m for m in sys.modules if m == 'scipy' or m.startswith('scipy.'))[:3])\n"
    )
    for k, (extra, want) in enumerate((("", "0 []"), ("import scipy.linalg\n", "0 ['scipy',"))):
        out_dir = tmp_path / f"out{k}"
        out = subprocess.run([sys.executable, "-c", probe.replace("{extra}", extra), str(out_dir)], check=True,
                             capture_output=True, text=True, cwd=tmp_path)
        assert out.stdout.strip().startswith(want), out.stdout
        assert (out_dir / "model.json").is_file()
