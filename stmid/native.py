"""Compiled kernels kept as native object code in the user cache directory.

numba compiles a kernel (a ``numba.cfunc`` with a C signature) once; its
optimised LLVM IR is then turned into machine code by llvmlite (numba's own
code generator) and stored as an object file. A later process loads that
object with llvmlite's MCJIT in about 10 ms and calls it through ctypes,
without importing numba: loading a kernel from numba's own cache costs
0.4-0.5 CPU-s on top of ``import numba`` (0.14 s) because numba first
installs every lowering registry of its target and imports scipy.linalg for
its BLAS check; for a command that runs for half a second that is most of its
cost.

The object is keyed by the files that define the kernel (and this one), the
platform, Python, llvmlite and the host CPU (name and features); any change
builds a new one, and a file that does not match its recorded checksum is
rebuilt. What the object may call is checked before it is written:
C maths functions, the CPython API, and the three numba runtime entry points
of the cfunc wrapper's error path (:data:`_RUNTIME_IR` defines them here:
taking and releasing the GIL, and a destructor call that a kernel working on
raw pointers never reaches). Anything else, or any failure of llvmlite, and
the kernel runs on numba's own machine code of the same IR (``cfunc.address``)
instead, compiled again by each process.

The cache sits beside numba's (:func:`stmid.cache.use_numba_cache`), so a new
``NUMBA_CACHE_DIR`` means a cold start for both.
"""

from __future__ import annotations

import ctypes
import hashlib
import json
import os
import platform
import re
import sys
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from .cache import use_numba_cache

__all__ = ["ALLOWED_EXTERNALS", "kernel_key", "native_kernel", "undeclared_externals"]

#: numba runtime functions the cfunc wrapper declares, defined here in LLVM IR:
#: numba_gil_ensure/release as in numba/_helperlib.c (PyGILState_STATE is a C
#: int); the meminfo destructor is reached only when a reference count of an
#: allocated array drops to zero, which a kernel on raw pointers never has.
_RUNTIME_IR = r"""
declare i32 @PyGILState_Ensure()
declare void @PyGILState_Release(i32)
declare void @abort()
define void @numba_gil_ensure(ptr %state) {
  %s = call i32 @PyGILState_Ensure()
  store i32 %s, ptr %state
  ret void
}
define void @numba_gil_release(ptr %state) {
  %s = load i32, ptr %state
  call void @PyGILState_Release(i32 %s)
  ret void
}
define void @NRT_MemInfo_call_dtor(ptr %mi) {
  call void @abort()
  unreachable
}
"""
#: The same for an LLVM with typed pointers (llvmlite before 0.44 / LLVM 15).
_RUNTIME_IR_TYPED = (
    _RUNTIME_IR.replace("ptr %state", "i32* %state").replace("ptr %mi", "i8* %mi")
    .replace("store i32 %s, ptr", "store i32 %s, i32*").replace("load i32, ptr", "load i32, i32*")
)
_RUNTIME = ("numba_gil_ensure", "numba_gil_release", "NRT_MemInfo_call_dtor")
#: External symbols an object may use besides LLVM intrinsics and the CPython
#: API (``Py*``, ``_Py*``): C maths (what llvm.exp/log/sin... lower to) and
#: the runtime functions above.
ALLOWED_EXTERNALS = frozenset(
    {"exp", "log", "sin", "cos", "sincos", "pow", "sqrt", "fabs", "floor", "ceil", "rint", "fmod", "abort",
     *_RUNTIME}
)
_DECLARED = re.compile(r"^declare\b[^@]*@\"?([\w.$]+)\"?", re.MULTILINE)
_EXTERNAL_GLOBAL = re.compile(r"^@\"?([\w.$]+)\"? = external\b", re.MULTILINE)

_LOADED: dict[str, Callable[..., Any]] = {}
_ENGINES: list[Any] = []  # the MCJIT engines own the loaded code: kept alive for the process


def _llvm():
    import llvmlite.binding as llvm

    llvm.initialize_native_target()
    llvm.initialize_native_asmprinter()
    return llvm


def _target_machine(llvm):
    target = llvm.Target.from_triple(llvm.get_process_triple())
    return target.create_target_machine(
        cpu=llvm.get_host_cpu_name(), features=llvm.get_host_cpu_features().flatten(), opt=3,
        codemodel="jitdefault",
    )


def kernel_key(name: str, sources: Sequence[str | os.PathLike[str]]) -> str:
    """Cache key of kernel ``name`` defined by the files ``sources``: a hash
    of their bytes and this module's, the platform, Python, llvmlite and the
    host CPU."""
    import llvmlite

    llvm = _llvm()
    h = hashlib.sha256()
    for path in (*sources, __file__):
        h.update(Path(path).read_bytes())
    for part in (name, sys.platform, platform.machine(), sys.version, llvmlite.__version__,
                 llvm.get_process_triple(), llvm.get_host_cpu_name(), llvm.get_host_cpu_features().flatten()):
        h.update(b"\0" + str(part).encode())
    return h.hexdigest()[:24]


def undeclared_externals(ir: str) -> list[str]:
    """External functions and globals of LLVM IR ``ir`` outside
    :data:`ALLOWED_EXTERNALS`, intrinsics and the CPython API."""
    names = set(_DECLARED.findall(ir)) | set(_EXTERNAL_GLOBAL.findall(ir))
    return sorted(n for n in names if not (n.startswith(("llvm.", "Py", "_Py")) or n in ALLOWED_EXTERNALS))


def _runtime_module(llvm):
    """The runtime functions as an LLVM module, in the pointer syntax this LLVM reads."""
    try:
        return llvm.parse_assembly(_RUNTIME_IR)
    except RuntimeError:
        return llvm.parse_assembly(_RUNTIME_IR_TYPED)


def _load_object(llvm, data: bytes, symbol: str, argtypes: Sequence[Any]) -> Callable[..., Any]:
    engine = llvm.create_mcjit_compiler(_runtime_module(llvm), _target_machine(llvm))
    engine.add_object_file(llvm.ObjectFileRef.from_data(data))
    engine.finalize_object()
    address = engine.get_function_address(symbol)
    if not address:
        raise RuntimeError(f"symbol {symbol} not found in the cached object")
    _ENGINES.append(engine)
    return ctypes.CFUNCTYPE(None, *argtypes)(address)


def _write_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def cache_dir() -> Path:
    """Directory of the object files: ``native`` inside the numba cache directory."""
    return Path(use_numba_cache()) / "native"


def native_kernel(
    name: str, *, sources: Sequence[str | os.PathLike[str]], build: Callable[[], Any], argtypes: Sequence[Any]
) -> Callable[..., Any]:
    """The C-callable kernel ``name``: from the object cache, else compiled.

    Parameters
    ----------
    name
        Kernel name (file names in the cache).
    sources
        Files that define the kernel (part of the key: editing one rebuilds).
    build
        ``build(cache=...)`` returns the ``numba.cfunc`` of the kernel (called
        only on a cache miss; it imports numba and compiles); ``cache=True``
        when this module cannot keep the object (no usable llvmlite), so that
        numba's own cache does.
    argtypes
        ctypes types of the C signature (the kernel returns void).

    Returns
    -------
    callable
        A ctypes function; the same object for the rest of the process.
    """
    if name in _LOADED:
        return _LOADED[name]
    try:
        llvm = _llvm()
        _runtime_module(llvm)
        key = kernel_key(name, sources)
    except (ImportError, OSError, RuntimeError):
        llvm = key = None
    fun = None
    if key is not None:
        obj_path, meta_path = cache_dir() / f"{name}-{key}.o", cache_dir() / f"{name}-{key}.json"
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
            data = obj_path.read_bytes()
            if hashlib.sha256(data).hexdigest() != meta["sha256"]:
                raise ValueError("object file does not match its record")
            fun = _load_object(llvm, data, meta["symbol"], argtypes)
        except (OSError, ValueError, KeyError, TypeError, RuntimeError):
            fun = None  # missing, unreadable or stale: build it
    if fun is None:
        cfunc = build(cache=key is None)
        ir = cfunc.inspect_llvm()
        if key is not None and not undeclared_externals(ir):
            fun = _build_object(llvm, ir, cfunc.native_name, argtypes, obj_path, meta_path)
        if fun is None:  # numba's own machine code of the same IR
            fun = ctypes.CFUNCTYPE(None, *argtypes)(cfunc.address)
            _ENGINES.append(cfunc)
    _LOADED[name] = fun
    return fun


def _build_object(
    llvm, ir: str, symbol: str, argtypes: Sequence[Any], obj_path: Path, meta_path: Path
) -> Callable[..., Any] | None:
    """Machine code of the IR ``ir``, loaded and (if the cache is writable)
    stored with its symbol and checksum; None if llvmlite fails."""
    try:
        data = _target_machine(llvm).emit_object(llvm.parse_assembly(ir))
        fun = _load_object(llvm, data, symbol, argtypes)
    except (RuntimeError, OSError, ValueError):
        return None
    try:
        _write_atomic(obj_path, data)  # the object first: a reader needs both
        _write_atomic(meta_path, json.dumps({"symbol": symbol, "sha256": hashlib.sha256(data).hexdigest()}).encode())
    except OSError:
        pass  # a read-only cache: compile again next time
    return fun
