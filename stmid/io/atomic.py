"""Outputs written whole or not at all (SPEC §7).

Every command stages all its outputs first and publishes them only when all
are complete:

* :func:`atomic_output_dir` -- an output *folder* (``stmid fit --out D``): the
  files are written into a staging folder ``.D.<pid>.<random>.part`` beside
  ``D``, which then becomes ``D`` in one rename. An earlier run's ``D`` is
  replaced as a whole (an atomic exchange where the OS has one, else two
  renames with a roll-back), never file by file, so ``D`` is always one run's
  complete output. A ``D`` holding files this command does not write is not
  replaced (an error says so): stmid never deletes what it did not write.
* :func:`atomic_outputs` -- several separate output *files* (``stmid pimap
  --out map.png --json map.json``): one staging folder per output folder,
  published together; if one cannot be put in place, those already moved are
  rolled back, so either all outputs are new or all are as before.
* :func:`atomic_path` / :func:`atomic_write_text` -- one file.

While outputs are being published, SIGINT and SIGTERM are held back (a
Ctrl-C cannot leave a mix). A staging folder left by a killed run (its
process is gone) is removed by the next run into the same place and is
never mistaken for output.
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
import signal
import time
from collections.abc import Iterator, Sequence
from pathlib import Path

from ..errors import OutputError

__all__ = ["atomic_path", "atomic_write_text", "atomic_output_dir", "atomic_outputs", "clean_stale_staging"]


#: errno values of a failed write (no file name attached).
_WRITE_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EROFS})
#: A staging name without a process id (older stmid) counts as stale after this long.
_LEGACY_STALE_S = 3600.0


@contextlib.contextmanager
def _as_output_error(target: Path, staging: Path | None = None) -> Iterator[None]:
    """Turn an OSError on ``target``'s folder (or inside ``staging``) into an
    :class:`~stmid.errors.OutputError` naming ``target``; others pass."""
    try:
        yield
    except OSError as exc:
        if isinstance(exc, OutputError):
            raise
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


def _checked_target(path: str | os.PathLike[str], *, folder: bool) -> Path:
    text = os.fspath(path)
    target = Path(text)
    if not text.strip() or target.name in ("", ".", ".."):
        # Path("") is ".": a folder that cannot be replaced by a rename, nor is it a file name
        raise OutputError(f"output name {text!r} is empty or not a name",
                          expected="--out NAME (a folder or file to create)")
    if folder and target.exists() and not target.is_dir():
        raise OutputError("output folder is an existing file", path=target, expected="a folder name")
    if not folder and target.is_dir():
        raise OutputError("output file is an existing folder", path=target, expected="a file name")
    return target


# ---------------------------------------------------------------- staging names
def _stage_prefix(target: Path) -> str:
    return f".{target.name}."


def _stage_name(target: Path) -> Path:
    """A fresh ``.NAME.<pid>.<random>.part`` beside ``target`` (the form
    :func:`_is_stale` reads back)."""
    return target.parent / f"{_stage_prefix(target)}{os.getpid()}.{os.urandom(4).hex()}.part"


def _new_stage(target: Path, *, folder: bool = True) -> Path:
    """Create :func:`_stage_name` beside ``target``."""
    stage = _stage_name(target)
    if folder:
        stage.mkdir(mode=0o777 & ~_umask())
    else:
        fd = os.open(stage, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666 & ~_umask())
        os.close(fd)
    return stage


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # someone else's live process
    return True


def _is_stale(entry: Path, prefix: str) -> bool:
    """True for a staging entry of ``prefix`` whose run is over (killed)."""
    parts = entry.name[len(prefix):-len(".part")].split(".")
    if len(parts) == 2 and parts[0].isdigit():
        return int(parts[0]) != os.getpid() and not _pid_alive(int(parts[0]))
    try:  # older stmid: random name only; stale once old
        return time.time() - entry.lstat().st_mtime > _LEGACY_STALE_S
    except OSError:
        return False


def clean_stale_staging(target: str | os.PathLike[str]) -> list[Path]:
    """Remove staging entries beside ``target`` left by killed runs; returns them.

    Live runs' staging (their process exists) is left alone, so concurrent
    runs into the same place do not disturb each other.
    """
    t = Path(target)
    prefix = _stage_prefix(t)
    removed = []
    try:
        entries = [e for e in t.parent.iterdir() if e.name.startswith(prefix) and e.name.endswith(".part")]
    except OSError:
        return removed
    for e in entries:
        if _is_stale(e, prefix):
            if e.is_dir() and not e.is_symlink():
                shutil.rmtree(e, ignore_errors=True)
            else:
                with contextlib.suppress(OSError):
                    e.unlink()
            removed.append(e)
    return removed


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT/SIGTERM wait until the block is done (publishing is never half done)."""
    sigs = {signal.SIGINT, signal.SIGTERM}
    try:
        old = signal.pthread_sigmask(signal.SIG_BLOCK, sigs)
    except (AttributeError, OSError, ValueError):  # pragma: no cover - not POSIX
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


# --------------------------------------------------------------------- one file
@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path``.

    On any exception (also Ctrl-C) the temporary file is removed and ``path``
    is untouched.
    """
    target = _checked_target(path, folder=False)
    with _as_output_error(target):
        target.parent.mkdir(parents=True, exist_ok=True)
        clean_stale_staging(target)
        tmp_path = _new_stage(target, folder=False)
    try:
        with _as_output_error(target, tmp_path):
            yield tmp_path
            with _signals_held():
                os.replace(tmp_path, target)
    finally:
        with contextlib.suppress(OSError):
            tmp_path.unlink()


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    """Write ``text`` (UTF-8, ``\\n`` line ends) to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8", newline="\n")


# ------------------------------------------------------------------ one folder
def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths atomically (Linux ``renameat2(RENAME_EXCHANGE)``); False if unsupported."""
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    rc = renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange)
    if rc == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(err, os.strerror(err), os.fspath(b))


def _foreign_entries(target: Path, stage: Path) -> list[str]:
    """Names in ``target`` that the new output does not have (not ours to delete)."""
    ours = {p.name for p in stage.iterdir()}
    return sorted(p.name for p in target.iterdir() if p.name not in ours)


def _publish_dir(stage: Path, target: Path) -> None:
    """Make ``stage`` be ``target`` in one rename (an earlier ``target`` replaced whole)."""
    try:
        os.rename(stage, target)  # no target, or an empty one
        return
    except OSError as exc:
        if exc.errno not in (errno.ENOTEMPTY, errno.EEXIST) or not target.is_dir():
            raise
    foreign = _foreign_entries(target, stage)
    if foreign:
        shown = ", ".join(foreign[:5]) + (f" and {len(foreign) - 5} more" if len(foreign) > 5 else "")
        raise OutputError(
            f"output folder holds files this command does not write ({shown}); not replacing it",
            path=target, expected="a new or empty folder, or the folder of an earlier run of this command",
        )
    if _exchange(stage, target):
        shutil.rmtree(stage, ignore_errors=True)  # the earlier run's output, now in the staging name
        return
    old = _stage_name(target)
    os.rename(target, old)
    try:
        os.rename(stage, target)
    except OSError:
        os.rename(old, target)
        raise
    shutil.rmtree(old, ignore_errors=True)


@contextlib.contextmanager
def atomic_output_dir(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a staging folder; on success it becomes ``path`` in one rename.

    On error or interrupt the staging folder is removed and ``path`` is as
    before. See the module docstring for replacing an earlier run's folder.
    """
    target = _checked_target(path, folder=True)
    with _as_output_error(target):
        target.parent.mkdir(parents=True, exist_ok=True)
        clean_stale_staging(target)
        stage = _new_stage(target)
    try:
        with _as_output_error(target, stage):
            yield stage
            with _signals_held():
                _publish_dir(stage, target)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


# ---------------------------------------------------------- several files
def _restore(done: list[tuple[Path, Path | None]]) -> None:
    """Undo published files: put back what they replaced, remove what was new."""
    for target, backup in reversed(done):
        with contextlib.suppress(OSError):
            if backup is not None:
                os.replace(backup, target)
            else:
                target.unlink()


def _publish_files(staged: Sequence[tuple[Path, Path]], stages: dict[Path, Path]) -> None:
    done: list[tuple[Path, Path | None]] = []
    try:
        for tmp, target in staged:
            backup = None
            if target.exists():
                backup = stages[target.parent] / f".old.{target.name}"
                try:  # keep the earlier file until all are in place
                    os.link(target, backup)
                except OSError:  # no hard links here: a copy does
                    shutil.copy2(target, backup)
            os.replace(tmp, target)
            done.append((target, backup))
    except OSError:
        _restore(done)
        raise


@contextlib.contextmanager
def atomic_outputs(*paths: str | os.PathLike[str]) -> Iterator[list[Path]]:
    """Yield one temporary path per output file; on success all are published together.

    Parameters
    ----------
    paths
        The output files (distinct, in any folders).

    All temporaries of one folder live in one staging folder beside the
    outputs. If any output cannot be put in place, those already moved are
    rolled back: all outputs are new or all are as before.
    """
    targets = [_checked_target(p, folder=False) for p in paths]
    if len({t.absolute() for t in targets}) != len(targets):
        raise OutputError("the same output file is named twice", path=targets[0])
    stages: dict[Path, Path] = {}
    try:
        for t in targets:
            with _as_output_error(t):
                if t.parent not in stages:
                    t.parent.mkdir(parents=True, exist_ok=True)
                    anchor = t.parent / ".stmid-outputs"
                    clean_stale_staging(anchor)
                    stages[t.parent] = _new_stage(anchor)
        staged = [(stages[t.parent] / t.name, t) for t in targets]
        with contextlib.ExitStack() as guards:
            for t in targets:
                guards.enter_context(_as_output_error(t, stages[t.parent]))
            yield [tmp for tmp, _ in staged]
            with _signals_held():
                _publish_files(staged, stages)
    finally:
        for stage in stages.values():
            shutil.rmtree(stage, ignore_errors=True)
