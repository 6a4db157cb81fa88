"""Relocatable x86-64 ELF objects loaded into executable memory, without LLVM.

The machine code :mod:`stmid.native` keeps is the object file LLVM emits for
a kernel with its large code model (``codemodel="jitdefault"``): every
reference to a function, a global or a constant is an absolute 64-bit
address (relocation ``R_X86_64_64``, *S + A* in the System V x86-64 psABI,
section 4.4). Loading it takes what a static linker would do for one file:
place the allocated sections (code and constants in one mapping, writable
data and COMMON symbols in another), resolve the undefined symbols (the
caller's table, else the process's C symbols: libm, the CPython API), write
*S + A* at every relocation, and make the code pages read-only and
executable. For the simulator that is a millisecond, against 0.03 CPU-s for
importing llvmlite (the 180 MB LLVM library) and linking the object with its
MCJIT.

Only what such an object contains is supported: ELF64, little-endian,
``ET_REL``, ``EM_X86_64``, relocations ``R_X86_64_64`` (and ``R_X86_64_NONE``)
in the loaded sections, no constructors or thread-local data. The unwind tables (``.eh_frame``) are not loaded:
no exception unwinds through these kernels. Anything else raises
:class:`UnsupportedObject`, and the caller links the object with llvmlite
instead.
"""

from __future__ import annotations

import ctypes
import mmap
import struct
import sys
from collections.abc import Callable, Mapping

__all__ = ["LoadedObject", "UnsupportedObject", "load", "process_symbol"]

_EHDR = struct.Struct("<16sHHIQQQIHHHHHH")
_SHDR = struct.Struct("<IIQQQQIIQQ")
_SYM = struct.Struct("<IBBHQQ")
_RELA = struct.Struct("<QQq")
_ET_REL, _EM_X86_64 = 1, 62
_SHT_SYMTAB, _SHT_RELA, _SHT_NOBITS, _SHT_REL, _SHT_X86_64_UNWIND = 2, 4, 8, 9, 0x70000001
_SHT_INIT_ARRAY, _SHT_FINI_ARRAY, _SHT_PREINIT_ARRAY = 14, 15, 16
_SHF_WRITE, _SHF_ALLOC, _SHF_TLS = 0x1, 0x2, 0x400
#: Sections of code a loader runs at load or exit (``.ctors.65535`` too): this one runs none.
_STARTUP_SECTIONS = frozenset({"ctors", "dtors", "init", "fini"})
_SHN_UNDEF, _SHN_ABS, _SHN_COMMON = 0, 0xFFF1, 0xFFF2
_R_X86_64_NONE, _R_X86_64_64 = 0, 1
_STB_LOCAL = 0


class UnsupportedObject(ValueError):
    """The object is not one this loader can link (the caller uses llvmlite)."""


class LoadedObject:
    """An object's code and data in this process; kept alive by whoever calls into it."""

    def __init__(self, code: mmap.mmap | None, data: mmap.mmap | None, symbols: dict[str, int]) -> None:
        self._maps = (code, data)
        self.symbols = symbols  #: its global definitions: name -> address

    def address(self, name: str) -> int:
        """Address of the global symbol ``name`` (``KeyError`` if the object does not define it)."""
        return self.symbols[name]


_PROCESS: list[ctypes.CDLL] = []


def process_symbol(name: str) -> int:
    """Address of the C symbol ``name`` in this process (the executable, the
    libraries it loaded, libm); 0 if there is none."""
    if not _PROCESS:
        _PROCESS.append(ctypes.CDLL(None))
        if sys.platform.startswith("linux"):
            _PROCESS.append(ctypes.CDLL("libm.so.6"))
    for lib in _PROCESS:
        try:
            return ctypes.addressof(ctypes.c_char.in_dll(lib, name))
        except ValueError:
            continue
    return 0


def _cstr(data: bytes, offset: int) -> str:
    return data[offset:data.index(b"\0", offset)].decode("utf-8")


def _align(n: int, a: int) -> int:
    return -(-n // a) * a if a > 1 else n


def _mapping(size: int) -> tuple[mmap.mmap | None, int]:
    if size == 0:
        return None, 0
    m = mmap.mmap(-1, size, prot=mmap.PROT_READ | mmap.PROT_WRITE)
    return m, ctypes.addressof(ctypes.c_char.from_buffer(m))


def _make_executable(address: int, size: int) -> None:
    libc = ctypes.CDLL(None, use_errno=True)
    libc.mprotect.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
    if libc.mprotect(address, size, mmap.PROT_READ | mmap.PROT_EXEC) != 0:
        raise OSError(ctypes.get_errno(), "mprotect of the loaded code failed")


def load(data: bytes, externals: Mapping[str, int] | None = None,
         resolve: Callable[[str], int] = process_symbol) -> LoadedObject:
    """Link the ELF object ``data`` into this process.

    ``externals`` gives addresses of undefined symbols first; the others come
    from ``resolve`` (default: the process's C symbols). Raises
    :class:`UnsupportedObject` for an object outside what this loader
    handles or with a symbol nothing defines.
    """
    try:
        return _load(memoryview(data).tobytes(), dict(externals or {}), resolve)
    except (struct.error, IndexError, UnicodeDecodeError) as exc:
        raise UnsupportedObject(f"malformed ELF object ({exc})") from None


def _load(data: bytes, externals: dict[str, int], resolve: Callable[[str], int]) -> LoadedObject:
    ident, e_type, machine, _, _, _, shoff, _, _, _, _, shentsize, shnum, shstrndx = _EHDR.unpack_from(data, 0)
    if ident[:4] != b"\x7fELF" or ident[4] != 2 or ident[5] != 1:
        raise UnsupportedObject("not a 64-bit little-endian ELF file")
    if e_type != _ET_REL or machine != _EM_X86_64:
        raise UnsupportedObject(f"not a relocatable x86-64 object (type {e_type}, machine {machine})")
    sections = [_SHDR.unpack_from(data, shoff + i * shentsize) for i in range(shnum)]
    # (name, type, flags, addr, offset, size, link, info, addralign, entsize) per section
    symtab = [s for s in sections if s[1] == _SHT_SYMTAB]
    if len(symtab) != 1:
        raise UnsupportedObject(f"expected one symbol table, found {len(symtab)}")
    _, _, _, _, sym_off, sym_size, strtab_index, _, _, _ = symtab[0]
    strtab_off = sections[strtab_index][4]
    symbols = [_SYM.unpack_from(data, sym_off + k * _SYM.size) for k in range(sym_size // _SYM.size)]

    # layout: allocated sections into the code (read-only) or the data (writable) mapping
    where: dict[int, tuple[int, int]] = {}  # section index -> (0 code / 1 data, offset)
    sizes = [0, 0]
    names_off = sections[shstrndx][4]
    for i, (name_off, kind, flags, _, _, size, _, _, align, _) in enumerate(sections):
        section = _cstr(data, names_off + name_off)
        if (kind in (_SHT_INIT_ARRAY, _SHT_FINI_ARRAY, _SHT_PREINIT_ARRAY) or flags & _SHF_TLS
                or section.lstrip(".").split(".")[0] in _STARTUP_SECTIONS):
            raise UnsupportedObject("the object has constructors, destructors or thread-local data")
        if flags & _SHF_ALLOC and size and kind != _SHT_X86_64_UNWIND:
            m = 1 if flags & _SHF_WRITE else 0
            where[i] = (m, _align(sizes[m], align))
            sizes[m] = where[i][1] + size
    common: dict[int, int] = {}  # symbol index -> offset in the data mapping (align is st_value)
    for k, (_, _, _, shndx, value, size) in enumerate(symbols):
        if shndx == _SHN_COMMON:
            common[k] = _align(sizes[1], max(int(value), 1))
            sizes[1] = common[k] + size
    code, code_base = _mapping(_align(sizes[0], mmap.PAGESIZE))
    ram, ram_base = _mapping(sizes[1])
    bases = (code_base, ram_base)
    images = [bytearray(sizes[0]), bytearray(sizes[1])]
    for i, (m, off) in where.items():
        _, kind, _, _, file_off, size, _, _, _, _ = sections[i]
        if kind != _SHT_NOBITS:
            images[m][off:off + size] = data[file_off:file_off + size]

    addresses: list[int | None] = []
    defined: dict[str, int] = {}
    for k, (name_off, info, _, shndx, value, _) in enumerate(symbols):
        name = _cstr(data, strtab_off + name_off)
        if shndx == _SHN_UNDEF:
            address = (externals.get(name) or resolve(name)) if name else 0
            if name and not address:
                raise UnsupportedObject(f"undefined symbol {name!r}")
        elif shndx == _SHN_ABS:
            address = value
        elif shndx == _SHN_COMMON:
            address = ram_base + common[k]
        elif shndx in where:
            m, off = where[shndx]
            address = bases[m] + off + value
        else:
            address = None  # in a section not loaded (unwind tables)
        addresses.append(address)
        if address is not None and name and info >> 4 != _STB_LOCAL and shndx != _SHN_UNDEF:
            defined[name] = address

    for _, kind, _, _, rel_off, rel_size, _, target, _, _ in sections:
        if kind == _SHT_REL and target in where:
            raise UnsupportedObject("relocations without addends (SHT_REL)")
        if kind != _SHT_RELA or target not in where:
            continue
        m, base_off = where[target]
        for j in range(rel_size // _RELA.size):
            offset, info, addend = _RELA.unpack_from(data, rel_off + j * _RELA.size)
            r_type, sym = info & 0xFFFFFFFF, info >> 32
            if r_type == _R_X86_64_NONE:
                continue
            if r_type != _R_X86_64_64:
                raise UnsupportedObject(f"relocation type {r_type} (only R_X86_64_64 is handled)")
            s = addresses[sym]
            if s is None:
                raise UnsupportedObject(f"relocation against a section that is not loaded (symbol {sym})")
            struct.pack_into("<Q", images[m], base_off + offset, (s + addend) & 0xFFFFFFFFFFFFFFFF)

    for m, (mp, base) in enumerate(((code, code_base), (ram, ram_base))):
        if mp is not None:
            ctypes.memmove(base, bytes(images[m]), len(images[m]))
    if code is not None:
        _make_executable(code_base, len(code))
    return LoadedObject(code, ram, defined)
