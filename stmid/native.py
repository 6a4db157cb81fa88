"""Compiled kernels kept as native object code in the user cache directory.

numba compiles a kernel (a ``numba.cfunc`` with a C signature) once; its
optimised LLVM IR is then turned into machine code by llvmlite (numba's own
code generator) and stored as an object file. A later process links that
object into memory and calls it through ctypes, without importing numba:
loading a kernel from numba's own cache costs 0.4-0.5 CPU-s on top of
``import numba`` (0.14 s) because numba first installs every lowering
registry of its target and imports scipy.linalg for its BLAS check; for a
command that runs for half a second that is most of its cost. On Linux x86-64
the object is linked by :mod:`stmid.elf_object` (a millisecond, no LLVM);
elsewhere, or for an object that loader does not handle, by llvmlite's MCJIT
(about 0.03 CPU-s with the import of llvmlite).

The object is keyed by the files that define the kernel (and this one), the
platform, Python and the host CPU (:func:`_host_cpu`: /proc/cpuinfo on
Linux, LLVM's host CPU name and features elsewhere); any change builds a new
one, and a file that does not match its recorded checksum is rebuilt. What
the object may call is checked before it is written: C maths functions, the
CPython API, and the three numba runtime entry points of the cfunc wrapper's
error path (:data:`_RUNTIME_IR` defines them and is linked into the object:
taking and releasing the GIL, and a destructor call that a kernel working on
raw pointers never reaches). Anything else, or any failure of llvmlite, and
the kernel runs on numba's own machine code of the same IR (``cfunc.address``)
instead, compiled again by each process.

A kernel whose compiled code allocates arrays, or calls numba's C helpers
or foreign libraries through named symbols, gives ``native_kernel`` its
``symbols``: their addresses are given to the linker when the object is
loaded and their names extend the allowed externals of that kernel. numba's
own C runtime (NRT allocation, its C helpers, as numba registers them) comes
from :func:`numba_c_runtime`, which loads numba's two C extension modules
without importing the ``numba`` package; an object that uses it is keyed by
those two files as well.

A kernel may also ship its LLVM IR, made by numba from its sources
(:mod:`stmid.shipped_ir`): a cache miss then builds the object from that IR
without importing numba, when the IR is current for those sources and this
target, and compiles with numba otherwise.

The cache sits beside numba's (:func:`stmid.cache.use_numba_cache`), so a new
``NUMBA_CACHE_DIR`` means a cold start for both. It keeps the most recently
used objects of each kernel in each environment (:func:`prune_cache`).
"""

from __future__ import annotations

import ctypes
import functools
import hashlib
import importlib.machinery
import importlib.util
import json
import os
import platform
import re
import struct
import sys
import tempfile
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from .cache import KEEP_VERSIONS, keep_most_recent, mark_used, use_numba_cache
from .extension_files import extension_path

__all__ = ["ALLOWED_EXTERNALS", "cpu_fingerprint", "is_cached", "kernel_key", "libm_cores",
           "native_kernel", "numba_c_runtime", "numba_runtime_files", "process_triple", "prune_cache",
           "undeclared_externals"]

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
    {"exp", "log", "log1p", "sin", "cos", "sincos", "atan", "atan2", "pow", "sqrt", "hypot", "fabs", "floor", "ceil",
     "rint", "fmod", "abort", *_RUNTIME}
)
_DECLARED = re.compile(r"^declare\b[^@]*@\"?([\w.$]+)\"?", re.MULTILINE)
_EXTERNAL_GLOBAL = re.compile(r"^@\"?([\w.$]+)\"? = external\b", re.MULTILINE)

_LOADED: dict[str, Callable[..., Any]] = {}
_ENGINES: list[Any] = []  # what owns loaded code (loaded objects, MCJIT engines, numba cfuncs): kept for the process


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


#: Lines of /proc/cpuinfo (Linux) that say which instructions the CPU has
#: (not its clock or its core's number, which change from read to read).
_CPU_FIELDS = frozenset({"vendor_id", "cpu family", "model", "model name", "stepping", "flags", "Features",
                         "CPU implementer", "CPU architecture", "CPU variant", "CPU part", "CPU revision"})


def cpu_fingerprint(cpuinfo: str) -> str:
    """The lines of ``cpuinfo`` (text of /proc/cpuinfo) in :data:`_CPU_FIELDS`,
    from its first processor; empty if it has none of them."""
    kept = []
    for line in cpuinfo.splitlines():
        if not line.strip():
            if kept:
                break
            continue
        field, _, value = line.partition(":")
        if field.strip() in _CPU_FIELDS:
            kept.append(f"{field.strip()}:{value.strip()}")
    return "\n".join(kept)


def _host_cpu() -> str:
    """What the machine code depends on besides the platform: on Linux the
    CPU as /proc/cpuinfo describes it (read without importing llvmlite: a
    warm start then needs no LLVM at all), else LLVM's host CPU name,
    features and triple."""
    if sys.platform.startswith("linux"):
        try:
            with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as fh:
                found = cpu_fingerprint(fh.read(1 << 16))
        except OSError:
            found = ""
        if found:
            return found
    llvm = _llvm()
    return "\n".join((llvm.get_process_triple(), llvm.get_host_cpu_name(), llvm.get_host_cpu_features().flatten()))


def kernel_key(name: str, sources: Sequence[str | os.PathLike[str]]) -> str:
    """Cache key of kernel ``name`` defined by the files ``sources``: a hash
    of their bytes and this module's, the platform, Python and the host CPU
    (:func:`_host_cpu`). Not the llvmlite that builds it: machine code for
    this CPU stays valid when llvmlite changes."""
    h = hashlib.sha256()
    for path in (*sources, __file__):
        h.update(Path(path).read_bytes())
    for part in (name, *_environment()):
        h.update(b"\0" + str(part).encode())
    return h.hexdigest()[:24]


@functools.cache
def _environment() -> tuple[str, ...]:
    """What besides the sources a kernel's machine code depends on: the
    platform, the machine, Python and the host CPU (:func:`_host_cpu`)."""
    return sys.platform, platform.machine(), sys.version, _host_cpu()


@functools.cache
def environment_tag() -> str:
    """A short hash of :func:`_environment`, in the object files' names: the
    cache keeps the most recent objects of each kernel *per environment*
    (:func:`prune_cache`), so that several Pythons or machines sharing one
    cache directory (tox, a home directory on NFS) do not evict each other's."""
    return hashlib.sha256("\0".join(_environment()).encode()).hexdigest()[:8]


def undeclared_externals(ir: str, also_allowed: Iterable[str] = ()) -> list[str]:
    """External functions and globals of LLVM IR ``ir`` outside
    :data:`ALLOWED_EXTERNALS`, ``also_allowed``, intrinsics and the CPython API."""
    allowed = ALLOWED_EXTERNALS | frozenset(also_allowed)
    names = set(_DECLARED.findall(ir)) | set(_EXTERNAL_GLOBAL.findall(ir))
    return sorted(n for n in names if not (n.startswith(("llvm.", "Py", "_Py")) or n in allowed))


#: numba's C extension modules holding its runtime: (module name, prefix
#: numba gives the C names of their ``c_helpers``; numba.core.base and
#: numba.core.runtime.nrt register them so).
_NUMBA_C_MODULES = (("numba._helperlib", "numba_"), ("numba.core.runtime._nrt_python", "NRT_"))


def numba_runtime_files() -> list[Path]:
    """The C extension files of numba's runtime (part of the key of an object
    that calls into them: a new numba builds a new object)."""
    return [extension_path(module) for module, _ in _NUMBA_C_MODULES]


_NUMBA_C_RUNTIME: dict[str, int] = {}


def numba_c_runtime() -> dict[str, int]:
    """C names and addresses of numba's runtime functions (``NRT_*``, the
    allocation and reference counting of arrays, and ``numba_*``, its C
    helpers), as numba itself registers them with llvmlite.

    The two C extension modules are loaded as extension modules under their
    own names (numba's later import of them gets the same module state), not
    through the ``numba`` package, whose import costs 0.15 CPU-s and, with a
    cached function, 0.3 s more. Loading ``_nrt_python`` initialises NRT's
    memory system with the C allocator, as it does for numba.
    """
    if not _NUMBA_C_RUNTIME:
        found: dict[str, int] = {}
        for module, prefix in _NUMBA_C_MODULES:
            loaded = sys.modules.get(module)
            if loaded is None:
                path = extension_path(module)
                spec = importlib.util.spec_from_file_location(module, path)
                if spec is None:
                    raise ImportError(f"cannot load {path}")
                loaded = importlib.util.module_from_spec(spec)
            for py_name, address in loaded.c_helpers.items():
                # nrt.py: names starting with "_" are NRT's internal API, kept as they are
                found[py_name if prefix == "NRT_" and py_name.startswith("_") else prefix + py_name] = int(address)
        _NUMBA_C_RUNTIME.update(found)
    return dict(_NUMBA_C_RUNTIME)


def _runtime_module(llvm, provided: Iterable[str] = ()):
    """The runtime functions as an LLVM module, in the pointer syntax this
    LLVM reads; an empty module when ``provided`` symbols include them all."""
    if set(_RUNTIME) <= set(provided):
        return llvm.parse_assembly("")
    try:
        return llvm.parse_assembly(_RUNTIME_IR)
    except RuntimeError:
        return llvm.parse_assembly(_RUNTIME_IR_TYPED)


def _elf_loadable() -> bool:
    """Whether :mod:`stmid.elf_object` can link objects here (Linux on x86-64)."""
    return sys.platform.startswith("linux") and platform.machine() == "x86_64"


#: C maths functions whose glibc entry point only wraps a core that returns the
#: same value (and sets ``errno`` on overflow): name -> (core, its symbol version).
_LIBM_CORES = {"exp": ("__exp_finite", "GLIBC_2.15")}
#: Arguments on which a core must return exactly what the function does
#: (ordinary, overflowing, underflowing, subnormal, signed zeros, infinities, NaN).
_CORE_CHECKS = (0.5, -3.25, 1e-300, 88.7, 709.78, 709.79, 710.0, -745.1, -746.0, -708.5, 0.0, -0.0,
                float("inf"), float("-inf"), float("nan"))
_CORES: dict[str, int] = {}


def libm_cores() -> dict[str, int]:
    """Addresses of glibc's cores of :data:`_LIBM_CORES`, for the names whose
    core returns the same bits as the function on :data:`_CORE_CHECKS`
    (empty without glibc).

    glibc's ``exp`` calls its core (``__exp_finite``, kept as a compatibility
    symbol since glibc 2.31) and then sets ``errno`` on overflow, which a
    kernel never reads; calling the core directly saves that wrapper, about
    5 % of the simulator's time (8 exponentials per sample for Pyadkin).
    """
    if not _CORES and sys.platform.startswith("linux"):
        try:
            process = ctypes.CDLL(None)
            dlvsym = process.dlvsym
            libm = ctypes.CDLL("libm.so.6")
        except (OSError, AttributeError):
            return {}
        dlvsym.restype = ctypes.c_void_p
        dlvsym.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_char_p]
        unary = ctypes.CFUNCTYPE(ctypes.c_double, ctypes.c_double)
        for name, (core, version) in _LIBM_CORES.items():
            address = dlvsym(None, core.encode(), version.encode())
            if not address:
                continue
            plain, fast = getattr(libm, name), unary(address)
            plain.restype, plain.argtypes = ctypes.c_double, [ctypes.c_double]
            if all(_bits(fast(x)) == _bits(plain(x)) for x in _CORE_CHECKS):
                _CORES[name] = address
    return dict(_CORES)


def _bits(x: float) -> bytes:
    return struct.pack("<d", x)


def _load_object(data: bytes, symbol: str, argtypes: Sequence[Any], symbols: Mapping[str, int]) -> Callable[..., Any]:
    """The C function ``symbol`` of the object ``data``: linked by
    :mod:`stmid.elf_object` where it can (no LLVM; with :func:`libm_cores`),
    else by llvmlite's MCJIT."""
    if _elf_loadable():
        from .elf_object import UnsupportedObject, load

        try:
            obj = load(data, {**libm_cores(), **symbols})
        except (UnsupportedObject, OSError):  # OSError: the code pages could not be made executable
            obj = None
        if obj is not None:
            address = obj.symbols.get(symbol)
            if not address:
                raise RuntimeError(f"symbol {symbol} not found in the cached object")
            _ENGINES.append(obj)
            return ctypes.CFUNCTYPE(None, *argtypes)(address)
    llvm = _llvm()
    for name, address in symbols.items():
        llvm.add_symbol(name, address)
    engine = llvm.create_mcjit_compiler(llvm.parse_assembly(""), _target_machine(llvm))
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


def _group(name: str) -> str:
    """The files of kernel ``name`` built in this environment are ``<group>-<key>.*``."""
    return f"{name}.{environment_tag()}"


def _paths(name: str, key: str) -> tuple[Path, Path]:
    stem = f"{_group(name)}-{key}"
    return cache_dir() / f"{stem}.o", cache_dir() / f"{stem}.json"


#: ``<name>.<environment tag>-<key>.json``: a record of the object cache
#: (:func:`kernel_key`, :func:`environment_tag`).
_RECORD = re.compile(r"(?P<group>.+)-(?P<key>[0-9a-f]{24})\.json")


def _remove_object(record: Path) -> None:
    record.with_suffix(".o").unlink(missing_ok=True)  # the object first: a reader needs both
    record.unlink(missing_ok=True)


def prune_cache(name: str, keep: int = KEEP_VERSIONS) -> list[Path]:
    """Remove all but the ``keep`` most recently used objects of kernel
    ``name`` built in this environment (:func:`environment_tag`; other
    Pythons' and machines' objects are theirs to prune) from the cache (a record is marked used when its object is
    loaded; :func:`stmid.cache.keep_most_recent`); returns the records
    removed. An object in use by another process is unaffected (it is loaded
    into memory); one that disappears before another process reads it is
    built again there."""
    return keep_most_recent(cache_dir(), _RECORD, _group(name), _remove_object, keep)


def is_cached(name: str, sources: Sequence[str | os.PathLike[str]]) -> bool:
    """Whether the object of kernel ``name`` for ``sources`` is in the cache
    (its record and object file present; the checksum is checked on load).
    False when the key cannot be made (off Linux it needs llvmlite's host CPU
    description)."""
    try:
        key = kernel_key(name, sources)
    except (ImportError, OSError, RuntimeError):
        return False
    return all(path.is_file() for path in _paths(name, key))


def native_kernel(
    name: str,
    *,
    sources: Sequence[str | os.PathLike[str]],
    build: Callable[..., Any],
    argtypes: Sequence[Any],
    symbols: Callable[[], Mapping[str, int]] | None = None,
    shipped_ir: str | os.PathLike[str] | None = None,
    ir_sources: Sequence[str | os.PathLike[str]] = (),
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
    symbols
        ``symbols()`` gives the external functions the kernel's code calls
        besides :data:`ALLOWED_EXTERNALS`, as ``{C name: address}``: registered
        before the object is loaded, and the only other names the object may
        use. When they include the runtime functions of :data:`_RUNTIME_IR`
        (numba's own, :func:`numba_c_runtime`), those are used instead.
    shipped_ir, ir_sources
        A file of the kernel's LLVM IR shipped with the package
        (:mod:`stmid.shipped_ir`) and the files it was made from: on a cache
        miss the object is built from it, without ``build``, when it is current
        for ``ir_sources`` and this target (``ir_sources`` should be among
        ``sources``: the object is the machine code of those sources,
        whichever way it was built).

    Returns
    -------
    callable
        A ctypes function; the same object for the rest of the process.
    """
    if name in _LOADED:
        return _LOADED[name]
    try:
        key = kernel_key(name, sources)
        extern = dict(symbols()) if symbols is not None else {}
    except (ImportError, OSError, RuntimeError, AttributeError):
        key = None
        extern = {}
    fun = None
    if key is not None:
        obj_path, meta_path = _paths(name, key)
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
            data = obj_path.read_bytes()
            if hashlib.sha256(data).hexdigest() != meta["sha256"]:
                raise ValueError("object file does not match its record")
            fun = _load_object(data, meta["symbol"], argtypes, extern)
        except (OSError, ValueError, KeyError, TypeError, RuntimeError, ImportError):
            fun = None  # missing, unreadable or stale: build it
    if fun is not None:
        mark_used(meta_path)
        _LOADED[name] = fun
        return fun
    llvm = _usable_llvm()
    if llvm is None:
        key = None  # nothing of ours can be built: numba's own cache keeps the kernel
    if key is not None and shipped_ir is not None:
        fun = _build_shipped(llvm, shipped_ir, ir_sources, argtypes, extern, obj_path, meta_path)
    if fun is None:
        cfunc = build(cache=key is None)
        ir = cfunc.inspect_llvm()
        if key is not None and not undeclared_externals(ir, extern):
            fun = _build_object(llvm, ir, cfunc.native_name, argtypes, extern, obj_path, meta_path)
        if fun is None:  # numba's own machine code of the same IR
            fun = ctypes.CFUNCTYPE(None, *argtypes)(cfunc.address)
            _ENGINES.append(cfunc)
    if key is not None:
        prune_cache(name)  # a new object was built (and kept, where the cache is writable)
    _LOADED[name] = fun
    return fun


def process_triple() -> str | None:
    """LLVM's target triple of this process, or None if llvmlite cannot build
    objects here (a shipped IR is then of no use)."""
    llvm = _usable_llvm()
    return None if llvm is None else str(llvm.get_process_triple())


def _usable_llvm():
    """llvmlite.binding, initialised, if it can build objects here; else None."""
    try:
        llvm = _llvm()
        _runtime_module(llvm)
    except (ImportError, OSError, RuntimeError, AttributeError):
        return None
    return llvm


def _build_shipped(
    llvm, path: str | os.PathLike[str], ir_sources: Sequence[str | os.PathLike[str]], argtypes: Sequence[Any],
    symbols: Mapping[str, int], obj_path: Path, meta_path: Path
) -> Callable[..., Any] | None:
    """The kernel built from the shipped IR file ``path`` (as
    :func:`_build_object`); None if that file is not current or uses
    externals the object may not."""
    from .shipped_ir import read

    found = read(path, ir_sources, llvm, str(_target_machine(llvm).target_data))
    if found is None or undeclared_externals(found[0], symbols):
        return None
    return _build_object(llvm, *found, argtypes, symbols, obj_path, meta_path)


def _build_object(
    llvm, ir: str, symbol: str, argtypes: Sequence[Any], symbols: Mapping[str, int], obj_path: Path, meta_path: Path
) -> Callable[..., Any] | None:
    """Machine code of the IR ``ir``, loaded and (if the cache is writable)
    stored with its symbol and checksum; None if llvmlite fails."""
    try:
        module = llvm.parse_assembly(ir)
        module.verify()
        module.link_in(_runtime_module(llvm, symbols))  # the object defines what it needs of the runtime
        data = _target_machine(llvm).emit_object(module)
        fun = _load_object(data, symbol, argtypes, symbols)
    except (RuntimeError, OSError, ValueError):
        return None
    try:
        _write_atomic(obj_path, data)  # the object first: a reader needs both
        _write_atomic(meta_path, json.dumps({"symbol": symbol, "sha256": hashlib.sha256(data).hexdigest()}).encode())
    except OSError:
        pass  # a read-only cache: compile again next time
    return fun
