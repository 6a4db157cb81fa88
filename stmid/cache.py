"""Where stmid keeps files it can rebuild: the user cache directory.

The compiled simulator kernels (numba ``cache=True``) are cached there rather
than next to the sources, which may be read-only (a system install) or shared
by several checkouts; a cold start then compiles once per user and version.
The location follows the platform's convention, as
platformdirs' ``user_cache_dir`` does: ``$XDG_CACHE_HOME/stmid`` or
``~/.cache/stmid`` on Linux, ``~/Library/Caches/stmid`` on macOS,
``%LOCALAPPDATA%\\stmid\\Cache`` on Windows. Each group of sources keeps its
compiled code for a few versions (:func:`prune_keyed_dirs`), not for all.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import re
import sys
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

__all__ = ["KEEP_VERSIONS", "user_cache_dir", "use_numba_cache", "numba_cache_keyed_by", "keyed_cache_dir",
           "keep_most_recent", "mark_used", "prune_keyed_dirs"]


def user_cache_dir() -> Path:
    """The per-user cache directory of stmid (not created here)."""
    if sys.platform == "win32":
        base = os.environ.get("LOCALAPPDATA") or str(Path.home() / "AppData" / "Local")
        return Path(base) / "stmid" / "Cache"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Caches" / "stmid"
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "stmid"


def use_numba_cache() -> str:
    """Point numba's on-disk cache at ``user_cache_dir()/numba`` unless the user
    chose one (``NUMBA_CACHE_DIR``); returns the directory in use.

    Call before the first ``@numba.njit(cache=True)`` decoration: numba reads
    ``NUMBA_CACHE_DIR`` when it is imported and the directory when a cached
    function is decorated, so an already imported numba is updated too.
    """
    chosen = os.environ.get("NUMBA_CACHE_DIR")
    if not chosen:
        chosen = str(user_cache_dir() / "numba")
        os.environ["NUMBA_CACHE_DIR"] = chosen
    numba_config = sys.modules.get("numba.core.config")
    if numba_config is not None and not getattr(numba_config, "CACHE_DIR", ""):
        numba_config.CACHE_DIR = chosen
    return chosen



#: Versions kept in the user cache per kernel and environment (:mod:`stmid.native`'s
#: objects: per Python, machine and CPU, :func:`stmid.native.environment_tag`)
#: and per group of sources (:func:`numba_cache_keyed_by`'s directories): the
#: most recently used ones. A few, so that switching between stmid versions
#: or checkouts does not rebuild; older versions are removed instead of piling
#: up (each version's sources make new keys).
KEEP_VERSIONS = 4

#: ``src-<group>-<digest>``: a directory of :func:`keyed_cache_dir`.
_KEYED = re.compile(r"src-(?P<group>[0-9a-f]{8})-(?P<digest>[0-9a-f]{16})")


def mark_used(path: str | os.PathLike) -> None:
    """Set ``path``'s modification time to now: what :func:`keep_most_recent`
    orders by (nothing is raised for a read-only cache)."""
    with contextlib.suppress(OSError):
        os.utime(path)


def keep_most_recent(
    folder: Path, pattern: re.Pattern[str], group: str, remove: Callable[[Path], object], keep: int = KEEP_VERSIONS
) -> list[Path]:
    """Of the entries of ``folder`` whose names match ``pattern`` with its
    ``group`` field equal to ``group``, remove (``remove(path)``) all but the
    ``keep`` most recently modified; returns those removed. An entry that
    cannot be read or removed (a read-only cache, gone meanwhile) is skipped."""
    dated = []
    with contextlib.suppress(OSError):
        for path in folder.iterdir():
            m = pattern.fullmatch(path.name)
            if m is not None and m["group"] == group:
                with contextlib.suppress(OSError):
                    dated.append((path.stat().st_mtime, path))
    dated.sort(reverse=True)
    removed = []
    for _, path in dated[keep:]:
        with contextlib.suppress(OSError):
            remove(path)
            removed.append(path)
    return removed


def keyed_cache_dir(sources: Iterable[str | os.PathLike], base: str | None = None) -> Path:
    """``base/src-<group>-<digest>`` (``base`` default :func:`use_numba_cache`),
    ``group`` a hash of the names of ``sources`` (the same for every version
    of them) and ``digest`` one of their contents: where
    :func:`numba_cache_keyed_by` keeps their compiled code. Computed without
    importing numba."""
    paths = [Path(path) for path in sources]
    group = hashlib.sha1("\0".join(path.name for path in paths).encode()).hexdigest()[:8]
    digest = hashlib.sha1()
    for path in paths:
        digest.update(path.read_bytes())
    return Path(base or use_numba_cache()) / f"src-{group}-{digest.hexdigest()[:16]}"


def prune_keyed_dirs(keyed: str | os.PathLike, keep: int = KEEP_VERSIONS) -> list[Path]:
    """Mark ``keyed`` (a :func:`keyed_cache_dir`) as just used and remove all
    but the ``keep`` most recently used directories of its group beside it
    (:func:`keep_most_recent`); returns those removed."""
    import shutil

    keyed = Path(keyed)
    m = _KEYED.fullmatch(keyed.name)
    if m is None:
        return []
    with contextlib.suppress(OSError):
        keyed.mkdir(parents=True, exist_ok=True)
    mark_used(keyed)
    return keep_most_recent(keyed.parent, _KEYED, m["group"], lambda path: shutil.rmtree(path, ignore_errors=True),
                            keep)


#: The base directory of each :func:`numba_cache_keyed_by` block in effect, outermost first.
_KEYED_BASES: list[str] = []


@contextlib.contextmanager
def numba_cache_keyed_by(sources: Iterable[str | os.PathLike]) -> Iterator[str]:
    """While the block runs, cached numba functions decorated in it keep their
    compiled code in :func:`keyed_cache_dir` of ``sources`` (under the
    outermost block's base, default :func:`use_numba_cache`), the most
    recently used versions of that group kept (:func:`prune_keyed_dirs`);
    yields that directory.

    numba invalidates a cached function when *its own* source file changes,
    not when a compiled function it calls (and inlines) from another file
    does. Importing a group of modules that call each other in this block
    keys all their caches by all their sources, so an edit anywhere in the
    group recompiles the group instead of running stale code.
    """
    import numba.core.config as numba_config

    use_numba_cache()  # sets NUMBA_CACHE_DIR and numba's CACHE_DIR where they are empty
    # a block inside another keys by its own sources under the same base, not
    # under the outer block's directory: a group then has one cache wherever
    # it is imported from (inside a kernel's build or on its own)
    base = _KEYED_BASES[-1] if _KEYED_BASES else numba_config.CACHE_DIR
    keyed = str(keyed_cache_dir(sources, base))
    prune_keyed_dirs(keyed)
    previous, previous_env = numba_config.CACHE_DIR, os.environ["NUMBA_CACHE_DIR"]
    # in the environment too: numba re-reads its configuration from there when
    # a compile changes another setting (sim.engine.compile_engine does)
    numba_config.CACHE_DIR = os.environ["NUMBA_CACHE_DIR"] = keyed
    _KEYED_BASES.append(base)
    try:
        yield keyed
    finally:
        _KEYED_BASES.pop()
        os.environ["NUMBA_CACHE_DIR"] = previous_env
        numba_config.CACHE_DIR = previous
