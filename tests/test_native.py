"""The simulator's machine code kept in the cache directory (stmid.native).

Truth: numba's own compiled function of the same engine on the same inputs
(its ``cfunc.ctypes``), bit for bit; the files in a fresh cache directory;
a fresh interpreter's ``sys.modules``; the digests of the sources a shipped
IR file was made from.
"""

from __future__ import annotations

import ctypes
import hashlib
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from stmid import native, shipped_ir
from stmid.cache import KEEP_VERSIONS

# A small campaign (Omicron; analog and digital channels, a split point), its
# u2y and, with --numba, the same through numba's own machine code of the
# engine (cfunc.ctypes), and whether numba was imported, as JSON.
_RUN = r"""
import ctypes, json, sys
import numpy as np
from stmid.reference import omicron
from stmid.sim import kernel
from stmid.sim.loop import StmLoop
from stmid.sim.plan import Band, SweepPlan
from stmid.sim.sweep import run_sweep
loop = StmLoop.from_model(omicron())
plan = SweepPlan((Band(f_start_hz=200.0, f_stop_hz=5000.0, points=3, amplitude_r=0.05, amplitude_u=1e-5,
                       periods=10, settle_min_s=0.005),), averages=2)
def u2y(record):
    return [[z.real, z.imag] for z in run_sweep(loop, plan, seed=4, record=record).frfs["u2y"].h]
got = {"h": u2y("analog") + u2y("digital"), "numba": "numba" in sys.modules, "llvmlite": "llvmlite" in sys.modules}
if "--numba" in sys.argv:
    from stmid.sim.engine import compile_engine
    cfunc = compile_engine()
    numbas = ctypes.CFUNCTYPE(None, *[ctypes.c_void_p] * len(kernel.ARGS))(cfunc.address)
    kernel._kernel = lambda: numbas
    got["numbas"] = u2y("analog") + u2y("digital")
print(json.dumps(got))
"""


def _run(cache: Path, *args: str) -> dict:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "OPENBLAS_NUM_THREADS": "1"}
    out = subprocess.run([sys.executable, "-c", _RUN, *args], check=True, capture_output=True, text=True, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_cold_run_builds_the_object_from_the_shipped_ir_and_warm_run_loads_it_without_numba(tmp_path):
    cold = _run(tmp_path, "--numba")
    # built from stmid/sim/engine.ll without numba; = numba's machine code of engine.py now, to the last bit
    assert not cold["numba"] and cold["h"] == cold["numbas"]
    objects = sorted((tmp_path / "native").glob("sweep.*-*.o"))
    assert len(objects) == 1
    meta = json.loads(objects[0].with_suffix(".json").read_text())
    assert set(meta) == {"symbol", "sha256"}
    warm = _run(tmp_path)
    assert not warm["numba"]
    # on Linux x86-64 the object is linked by stmid.elf_object: no LLVM either
    assert warm["llvmlite"] == (not native._elf_loadable())
    assert warm["h"] == cold["h"]


def _tiny_build():
    import numba
    from numba import types as nt

    def twice_plus(x, y, n):  # y[i] = 2 x[i] + exp(x[i])
        for i in range(n):
            y[i] = 2.0 * x[i] + math.exp(x[i])

    sig = nt.void(nt.CPointer(nt.float64), nt.CPointer(nt.float64), nt.int64)
    return numba.cfunc(sig, error_model="numpy")(twice_plus)


def _tiny(tmp_path, monkeypatch, calls, src=None, shipped=None):
    """The tiny kernel through native_kernel (from ``src``, default a fresh
    tiny.py; with the IR file ``shipped`` if given), checked against its
    closed form; the object files in the cache."""
    if src is None:
        src = tmp_path / "tiny.py"
        src.write_text("tiny kernel\n")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(native, "_LOADED", {})

    def build(*, cache):
        calls.append(cache)
        return _tiny_build()

    ir = {} if shipped is None else {"shipped_ir": shipped, "ir_sources": [src]}
    fun = native.native_kernel("tiny", sources=[src] if shipped is None else [src, shipped], build=build,
                               argtypes=[ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int64], **ir)
    x = np.array([0.0, 0.5, -1.0, 0.25, -3.0])
    y = np.zeros(x.size)
    fun(x.ctypes.data, y.ctypes.data, x.size)
    np.testing.assert_allclose(y, 2 * x + np.exp(x), rtol=1e-15, atol=0)
    return sorted((tmp_path / "cache" / "native").glob("tiny.*-*.o"))


def test_a_damaged_object_is_built_again(tmp_path, monkeypatch):
    calls: list[bool] = []
    (obj,) = _tiny(tmp_path, monkeypatch, calls)
    assert calls == [False]
    _tiny(tmp_path, monkeypatch, calls)
    assert calls == [False]  # loaded, not built
    obj.write_bytes(obj.read_bytes()[:64])  # does not match its checksum any more
    _tiny(tmp_path, monkeypatch, calls)
    assert calls == [False, False]


def test_the_cache_keeps_the_most_recently_used_objects_of_each_kernel(tmp_path, monkeypatch):
    """A new object prunes its kernel's older ones down to KEEP_VERSIONS,
    by when they were last used; a load marks its record used; other
    kernels' files, the same kernel's files of another environment and other
    files are left alone."""
    cache = tmp_path / "cache" / "native"
    cache.mkdir(parents=True)
    old = []
    tag = native.environment_tag()
    for k in range(KEEP_VERSIONS + 1):  # used at t = 1000, 2000, ...
        meta = cache / f"tiny.{tag}-{k:024x}.json"
        for path in (meta, meta.with_suffix(".o")):
            path.write_text("old")
            os.utime(path, (1000.0 * (k + 1), 1000.0 * (k + 1)))
        old.append(meta)
    other = cache / f"tiny_other.{tag}-{0:024x}.json"
    other.write_text("other kernel")
    os.utime(other, (1.0, 1.0))
    # the same kernel built by another Python or machine sharing the cache: its own to prune
    elsewhere = [cache / f"tiny.{'0' * 8 if tag != '0' * 8 else '1' * 8}-{k:024x}.json" for k in range(KEEP_VERSIONS + 2)]
    for path in elsewhere:
        path.write_text("another environment")
        os.utime(path, (1.0, 1.0))
    stray = cache / "notes.txt"
    stray.write_text("not a record")
    calls: list[bool] = []
    (obj,) = [o for o in _tiny(tmp_path, monkeypatch, calls) if o.read_bytes() != b"old"]
    assert calls == [False]
    kept = sorted(p.name for p in cache.glob(f"tiny.{tag}-*.json"))
    # the new one and the KEEP_VERSIONS - 1 most recently used of the old ones
    assert kept == sorted([obj.with_suffix(".json").name] + [m.name for m in old[-(KEEP_VERSIONS - 1):]])
    gone = old[: len(old) - (KEEP_VERSIONS - 1)]
    assert gone and not any(m.exists() or m.with_suffix(".o").exists() for m in gone)
    assert other.exists() and stray.exists() and all(path.exists() for path in elsewhere)
    record = obj.with_suffix(".json")
    os.utime(record, (500.0, 500.0))
    _tiny(tmp_path, monkeypatch, calls)
    assert calls == [False]  # loaded, not built
    assert record.stat().st_mtime > 1e9  # marked used now


def test_externals_outside_the_allowed_set_are_named():
    ir = (
        "declare double @llvm.exp.f64(double)\n"
        "declare double @exp(double)\n"
        "declare void @numba_gil_ensure(ptr)\n"
        "declare ptr @PyErr_Occurred()\n"
        "declare ptr @NRT_MemInfo_alloc_safe_aligned(i64, i32)\n"
        "@PyExc_SystemError = external global i8\n"
        "@numba_foreign = external global i8\n"
    )
    assert native.undeclared_externals(ir) == ["NRT_MemInfo_alloc_safe_aligned", "numba_foreign"]


def test_key_follows_the_sources(tmp_path):
    src = tmp_path / "k.py"
    src.write_text("a = 1\n")
    k1 = native.kernel_key("k", [src])
    assert native.kernel_key("k", [src]) == k1
    assert native.kernel_key("other", [src]) != k1
    src.write_text("a = 2\n")
    assert native.kernel_key("k", [src]) != k1


def test_an_unwritable_cache_still_runs(tmp_path, monkeypatch):
    """The cache directory cannot be made (its parent is a file): the kernel
    is built, runs, and is built again next time (nothing stored)."""
    (tmp_path / "cache").write_text("a file, not a directory\n")
    monkeypatch.setattr(native, "cache_dir", lambda: tmp_path / "cache" / "native")
    calls: list[bool] = []
    assert _tiny(tmp_path, monkeypatch, calls) == []
    _tiny(tmp_path, monkeypatch, calls)
    assert calls == [False, False]


def test_without_llvmlite_numbas_own_cache_is_asked_for(tmp_path, monkeypatch):
    def no_llvmlite():
        raise ImportError("no llvmlite")

    monkeypatch.setattr(native, "_llvm", no_llvmlite)
    calls: list[bool] = []
    assert _tiny(tmp_path, monkeypatch, calls) == []  # runs on numba's machine code, nothing of ours stored
    assert calls == [True]


def test_the_shipped_engine_ir_is_made_from_the_sources_as_they_are():
    from stmid.sim.kernel import IR_FILE, IR_SOURCES

    rec = shipped_ir.record(IR_FILE)
    assert rec["sources"] == shipped_ir.source_digests(IR_SOURCES), "run python scripts/make_kernel_ir.py"
    assert rec["symbol"] in IR_FILE.read_text(encoding="utf-8")


def test_source_digests_do_not_see_line_ends(tmp_path):
    lf, crlf, other = tmp_path / "a" / "k.py", tmp_path / "b" / "k.py", tmp_path / "c" / "k.py"
    for path, text in ((lf, b"x = 1\ny = 2\n"), (crlf, b"x = 1\r\ny = 2\r\n"), (other, b"x = 1\ny = 3\n")):
        path.parent.mkdir()
        path.write_bytes(text)
    assert shipped_ir.source_digests([lf]) == shipped_ir.source_digests([crlf]) != shipped_ir.source_digests([other])
    assert shipped_ir.source_digests([lf])["k.py"] == hashlib.sha256(b"x = 1\ny = 2\n").hexdigest()


def _ship_tiny(tmp_path, src):
    cfunc = _tiny_build()
    path = tmp_path / "tiny.ll"
    shipped_ir.write(path, ir=cfunc.inspect_llvm(), symbol=cfunc.native_name, sources=[src],
                     made_by={"numba": "test"})
    return path


def test_a_current_shipped_ir_is_built_without_numba_and_a_stale_one_is_not_used(tmp_path, monkeypatch):
    src = tmp_path / "tiny.py"
    src.write_text("tiny kernel\n")
    path = _ship_tiny(tmp_path, src)
    calls: list[bool] = []
    assert len(_tiny(tmp_path, monkeypatch, calls, src, path)) == 1
    assert calls == []  # built from the shipped IR
    src.write_text("tiny kernel, edited\n")  # the IR no longer matches its source: numba compiles
    assert len(_tiny(tmp_path, monkeypatch, calls, src, path)) == 2
    assert calls == [False]


def test_a_shipped_ir_for_another_target_is_not_used(tmp_path, monkeypatch):
    src = tmp_path / "tiny.py"
    src.write_text("tiny kernel\n")
    path = _ship_tiny(tmp_path, src)
    text = path.read_text(encoding="utf-8")
    path.write_text(text.replace(f'target triple = "{native._llvm().get_process_triple()}"',
                                 'target triple = "aarch64-apple-darwin"'), encoding="utf-8")
    calls: list[bool] = []
    _tiny(tmp_path, monkeypatch, calls, src, path)
    assert calls == [False]


def test_a_file_without_the_record_is_named_and_not_used(tmp_path):
    path = tmp_path / "plain.ll"
    path.write_text("; ModuleID = 'x'\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"plain\.ll: line 1: expected a line starting with '; stmid shipped IR'"):
        shipped_ir.record(path)
    assert shipped_ir.read(path, [], native._llvm(), "") is None


def test_without_the_elf_loader_llvmlite_links_the_same_object(tmp_path, monkeypatch):
    calls: list[bool] = []
    _tiny(tmp_path, monkeypatch, calls)  # built and stored
    monkeypatch.setattr(native, "_elf_loadable", lambda: False)
    _tiny(tmp_path, monkeypatch, calls)  # loaded through MCJIT; values checked inside
    assert calls == [False]


def test_cpu_fingerprint_keeps_what_the_cpu_can_do_not_its_clock():
    block = ("processor\t: {n}\nvendor_id\t: GenuineIntel\ncpu family\t: 6\nmodel\t\t: 85\n"
             "model name\t: Xeon\ncpu MHz\t\t: {mhz}\nflags\t\t: fpu sse2 {extra}\n")
    one = block.format(n=0, mhz="2100.000", extra="avx2") + "\n" + block.format(n=1, mhz="2200.1", extra="avx2")
    assert native.cpu_fingerprint(one) == (
        "vendor_id:GenuineIntel\ncpu family:6\nmodel:85\nmodel name:Xeon\nflags:fpu sse2 avx2"
    )
    assert native.cpu_fingerprint(block.format(n=0, mhz="900.5", extra="avx2")) == native.cpu_fingerprint(one)
    assert native.cpu_fingerprint(block.format(n=0, mhz="2100.000", extra="avx512f")) != native.cpu_fingerprint(one)
    assert native.cpu_fingerprint("processor : 0\nBogoMIPS : 50.00\n") == ""


def test_glibcs_exp_core_returns_exps_bits():
    """The core the loader links instead of glibc's exp wrapper (libm_cores)
    against libm's exp itself on 100 000 arguments over the whole range
    (overflow and underflow included) and the special values."""
    cores = native.libm_cores()
    if not cores:
        pytest.skip("not glibc")
    unary = ctypes.CFUNCTYPE(ctypes.c_double, ctypes.c_double)
    libm = ctypes.CDLL("libm.so.6")
    exp = unary(ctypes.cast(libm.exp, ctypes.c_void_p).value)
    core = unary(cores["exp"])
    rng = np.random.default_rng(5)
    xs = [*rng.uniform(-750.0, 712.0, 100_000), *rng.normal(0.0, 3.0, 1000), 0.0, -0.0, 5e-324,
          709.782712893384, 709.7827128933841, -745.1332191019411, -745.1332191019412, math.inf, -math.inf, math.nan]
    assert [np.float64(core(x)).tobytes() for x in xs] == [np.float64(exp(x)).tobytes() for x in xs]


_NO_LLVMLITE = r"""
import json, sys
from stmid import native
def no_llvmlite():
    raise ImportError("no llvmlite")
native._llvm = no_llvmlite  # objects cannot be kept: numba's own cache keeps the engine
from stmid.sim import kernel
kernel._kernel()
print(json.dumps({"ok": True}))
"""


def test_without_llvmlite_numbas_cache_of_the_engine_is_keyed_by_both_its_sources(tmp_path):
    # the engine bakes in engine_layout's constants: its numba cache must move when
    # either file changes, so it lives under the directory keyed by both
    from stmid.cache import keyed_cache_dir
    from stmid.sim.kernel import IR_SOURCES

    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)}
    subprocess.run([sys.executable, "-c", _NO_LLVMLITE], check=True, capture_output=True, text=True, env=env)
    keyed = keyed_cache_dir(IR_SOURCES, str(tmp_path))
    found = list(tmp_path.rglob("*.nbi"))
    assert [p for p in found if p.name.startswith("engine._step_runs-")], found
    assert all(keyed in p.parents for p in found), found
