"""Outputs written whole or not at all.

Every file stmid writes goes first to a temporary sibling and is moved into
place with :func:`os.replace` only when complete, so an error never leaves a
half-written file behind and never touches existing outputs.
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

from ..errors import OutputError

__all__ = ["atomic_path", "atomic_write_text", "atomic_output_dir"]


#: errno values of a failed write (no file name attached).
_WRITE_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EROFS})


@contextlib.contextmanager
def _as_output_error(target: Path, staging: Path | None = None) -> Iterator[None]:
    """Turn an OSError on ``target``'s folder (or inside ``staging``) into an
    :class:`~stmid.errors.OutputError` naming ``target``; others pass."""
    try:
        yield
    except OSError as exc:
        name = os.fspath(exc.filename) if exc.filename is not None else ""
        failed = Path(name).absolute() if name else None

        def within(root: Path) -> bool:
            r = root.absolute()
            return failed is not None and (failed == r or r in failed.parents)

        in_stage = staging is not None and within(staging)
        # a write error carries no file name: a full or read-only disk is the output's problem
        no_room = failed is None and exc.errno in _WRITE_ERRNOS
        if staging is not None and not (in_stage or within(target) or no_room):
            raise
        temporary = in_stage or ".part" in Path(name).name
        where = os.fspath(target.parent) if temporary or not name else name
        raise OutputError(f"cannot write output: {exc.strerror or exc} ({where})", path=target) from None


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path``.

    On any exception the temporary file is removed and ``path`` is untouched.
    """
    target = Path(path)
    with _as_output_error(target):
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".part", dir=target.parent)
        os.close(fd)
        tmp_path = Path(tmp)
        os.chmod(tmp_path, 0o666 & ~_umask())
    try:
        with _as_output_error(target, tmp_path):
            yield tmp_path
            os.replace(tmp_path, target)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    """Write ``text`` (UTF-8, ``\\n`` line ends) to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8", newline="\n")


@contextlib.contextmanager
def atomic_output_dir(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a staging directory; on success its files move into ``path``.

    Files are written into a temporary directory beside ``path``. Only when the
    block finishes without error are they moved into ``path`` (created if
    needed), each with :func:`os.replace`. On error nothing in ``path`` changes.
    """
    target = Path(path)
    with _as_output_error(target):
        target.parent.mkdir(parents=True, exist_ok=True)
        stage = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".part", dir=target.parent))
        os.chmod(stage, 0o777 & ~_umask())
    try:
        with _as_output_error(target, stage):
            yield stage
            target.mkdir(parents=True, exist_ok=True)
            for item in sorted(stage.rglob("*")):
                dest = target / item.relative_to(stage)
                if item.is_dir():
                    dest.mkdir(parents=True, exist_ok=True)
                else:
                    dest.parent.mkdir(parents=True, exist_ok=True)
                    os.replace(item, dest)
    finally:
        shutil.rmtree(stage, ignore_errors=True)
