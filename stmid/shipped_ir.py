"""LLVM IR of a compiled kernel, shipped with the package beside its sources.

A cold start of a compiled kernel (:func:`stmid.native.native_kernel`, an
empty cache) otherwise imports numba and compiles: for the simulator's engine
1.3-1.5 CPU-s, of which turning the IR into machine code is 0.08 s; the rest
is numba's own work (installing its lowering registries, typing, lowering,
optimising, and a machine-code build of its own that the object cache does
not use). The IR numba produces from the kernel's Python source is written to
a file (``scripts/make_kernel_ir.py``) and shipped; a cold start turns it into
machine code directly, without numba.

The file is LLVM IR text (gzip-compressed when its name ends in ``.gz``)
whose first line is a comment holding, as JSON, the kernel's C symbol, the
SHA-256 of each source file it was made from (by file name) and the numba and
llvmlite that made it. :func:`read` returns it only when every listed source
still has that digest (an edited source means numba compiles it again, until
the file is regenerated), when its target triple and data layout are this
process's, and - for IR that calls numba's runtime (``NRT_``
functions: the arrays a kernel allocates), whose interface is that numba
version's - when the installed numba is the one that made it; else ``None``,
and the caller compiles with numba as before. The IR is numba's (optimised, with
no CPU-specific attributes: the host's code generator picks the instructions),
so the machine code built from it is the one built from numba's IR in the
same process: the results are the same to the last bit.
"""

from __future__ import annotations

import gzip
import hashlib
import importlib.metadata
import json
import os
import re
import zlib
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

__all__ = ["HEADER", "is_current", "read", "record", "source_digests", "write"]

#: What the first line of a shipped IR file starts with (then the JSON record).
HEADER = "; stmid shipped IR "
#: What reading a damaged or foreign file can raise (corrupt deflate data is a
#: zlib.error, not an OSError): such a file is not current, and the caller compiles.
_UNREADABLE = (OSError, ValueError, UnicodeDecodeError, EOFError, zlib.error)
_TARGET = re.compile(r'^target (triple|datalayout) = "([^"]*)"', re.MULTILINE)
#: A declaration of one of numba's runtime functions in the IR.
_NUMBA_RUNTIME = re.compile(r"^declare [^@\n]*@NRT_", re.MULTILINE)


def _compressed(path: str | os.PathLike[str]) -> bool:
    return str(path).endswith(".gz")


def _text(path: str | os.PathLike[str]) -> str:
    """The file's text (decompressed if it is gzip)."""
    if _compressed(path):
        with gzip.open(path, "rt", encoding="utf-8") as fh:
            return fh.read()
    return Path(path).read_text(encoding="utf-8")


def source_digests(sources: Sequence[str | os.PathLike[str]]) -> dict[str, str]:
    """SHA-256 of each file of ``sources`` with its line ends as ``\\n`` (a
    checkout with CRLF line ends is the same source), by file name (names
    must differ)."""
    digests = {Path(p).name: hashlib.sha256(Path(p).read_bytes().replace(b"\r\n", b"\n")).hexdigest()
               for p in sources}
    if len(digests) != len(sources):
        raise ValueError(f"source file names must differ: {[Path(p).name for p in sources]}")
    return digests


def write(path: str | os.PathLike[str], *, ir: str, symbol: str, sources: Sequence[str | os.PathLike[str]],
          made_by: Mapping[str, str]) -> None:
    """Write ``ir`` (its C entry point ``symbol``) as made from ``sources``,
    with the versions ``made_by`` (``{"numba": ..., "llvmlite": ...}``) in the
    record. Written whole or not at all (:func:`stmid.io.atomic.atomic_path`)."""
    record = {"symbol": symbol, "sources": source_digests(sources), "made_by": dict(made_by)}
    text = HEADER + json.dumps(record, sort_keys=True) + "\n" + ir
    path = Path(path)
    data = text.encode("utf-8")
    if _compressed(path):
        data = gzip.compress(data, compresslevel=9, mtime=0)  # the same IR gives the same bytes
    # the project's whole-or-nothing write (only scripts and tests write IR)
    from .io.atomic import atomic_path

    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


def record(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The JSON record of the shipped IR file ``path`` (``ValueError`` if it has none)."""
    opener = gzip.open if _compressed(path) else open
    with opener(path, "rt", encoding="utf-8") as fh:
        return _record_of(fh.readline(), path)


def _record_of(first: str, path: str | os.PathLike[str]) -> dict[str, Any]:
    """The JSON record in ``first``, the first line of the file ``path``."""
    if not first.startswith(HEADER):
        raise ValueError(f"{path}: line 1: expected a line starting with {HEADER.strip()!r}")
    try:
        rec = json.loads(first[len(HEADER):])
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: line 1: the record is not JSON ({exc})") from None
    if not isinstance(rec, dict):
        raise ValueError(f"{path}: line 1: the record is not a JSON object")
    return rec


def is_current(path: str | os.PathLike[str], sources: Sequence[str | os.PathLike[str]],
               triple: str | None = None) -> bool:
    """Whether the shipped IR file ``path`` was made from ``sources`` as they
    are now, by the installed numba if it calls numba's runtime, and (given
    ``triple``, e.g. llvmlite's ``get_process_triple()``) for that target:
    what :func:`read` checks short of the data layout and parsing, without
    llvmlite."""
    try:
        text = _text(path)
        return _current(_record_of(text.partition("\n")[0], path), text, _targets(text), sources, triple)
    except _UNREADABLE:
        return False


def _targets(text: str) -> dict[str, str]:
    """The IR's ``target triple`` and ``target datalayout``, by name."""
    return dict(_TARGET.findall(text))


def _current(rec: Mapping[str, Any], text: str, targets: Mapping[str, str], sources: Sequence[str | os.PathLike[str]],
             triple: str | None) -> bool:
    """:func:`is_current` of the record ``rec``, the IR ``text`` and its
    ``targets`` (:func:`_targets`) of one file."""
    if rec.get("sources") != source_digests(sources):
        return False
    if triple is not None and targets.get("triple") != triple:
        return False
    if _NUMBA_RUNTIME.search(text):
        made_by = rec.get("made_by")
        try:
            installed = importlib.metadata.version("numba")
        except importlib.metadata.PackageNotFoundError:
            return False
        return isinstance(made_by, Mapping) and made_by.get("numba") == installed
    return True


def read(path: str | os.PathLike[str], sources: Sequence[str | os.PathLike[str]], llvm: Any,
         target_data: str) -> tuple[str, str] | None:
    """``(ir, symbol)`` of the shipped IR file ``path`` if it was made from
    ``sources`` as they are now and targets this process (``llvm``:
    llvmlite.binding; ``target_data``: the data layout of the target machine
    that will build it), by the installed numba if it calls numba's runtime;
    else ``None``. Parsing and verifying the IR is left to the build that
    parses it anyway (:func:`stmid.native.native_kernel` compiles with numba
    when that fails)."""
    try:
        text = _text(path)
        rec = _record_of(text.partition("\n")[0], path)
        targets = _targets(text)
        if not _current(rec, text, targets, sources, llvm.get_process_triple()):
            return None
        if targets.get("datalayout") != target_data:
            return None
    except _UNREADABLE:
        return None
    symbol = rec.get("symbol")
    return (text, symbol) if isinstance(symbol, str) and symbol else None
