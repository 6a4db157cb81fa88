"""Where stmid keeps files it can rebuild: the user cache directory.

The compiled simulator kernels (numba ``cache=True``) are cached there rather
than next to the sources, which may be read-only (a system install) or shared
by several checkouts; a cold start then compiles once per user and version.
The location follows the platform's convention, as
platformdirs' ``user_cache_dir`` does: ``$XDG_CACHE_HOME/stmid`` or
``~/.cache/stmid`` on Linux, ``~/Library/Caches/stmid`` on macOS,
``%LOCALAPPDATA%\\stmid\\Cache`` on Windows.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import sys
from collections.abc import Iterable, Iterator
from pathlib import Path

__all__ = ["user_cache_dir", "use_numba_cache", "numba_cache_keyed_by", "keyed_cache_dir"]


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



def keyed_cache_dir(sources: Iterable[str | os.PathLike], base: str | None = None) -> Path:
    """``base/src-<digest>`` (``base`` default :func:`use_numba_cache`), the
    digest being that of the contents of ``sources``: where
    :func:`numba_cache_keyed_by` keeps their compiled code. Computed without
    importing numba."""
    digest = hashlib.sha1()
    for path in sources:
        digest.update(Path(path).read_bytes())
    return Path(base or use_numba_cache()) / f"src-{digest.hexdigest()[:16]}"


#: The base directory of each :func:`numba_cache_keyed_by` block in effect, outermost first.
_KEYED_BASES: list[str] = []


@contextlib.contextmanager
def numba_cache_keyed_by(sources: Iterable[str | os.PathLike]) -> Iterator[str]:
    """While the block runs, cached numba functions decorated in it keep their
    compiled code under ``use_numba_cache()/src-<digest>``, the digest being
    that of the contents of ``sources``; yields that directory.

    numba invalidates a cached function when *its own* source file changes,
    not when a compiled function it calls (and inlines) from another file
    does. Importing a group of modules that call each other in this block
    keys all their caches by all their sources, so an edit anywhere in the
    group recompiles the group instead of running stale code.
    """
    import numba.core.config as numba_config

    fallback = use_numba_cache()
    # a block inside another keys by its own sources under the same base, not
    # under the outer block's directory: a group then has one cache wherever
    # it is imported from (inside a kernel's build or on its own)
    base = _KEYED_BASES[-1] if _KEYED_BASES else (getattr(numba_config, "CACHE_DIR", "") or fallback)
    keyed = str(keyed_cache_dir(sources, base))
    previous, previous_env = numba_config.CACHE_DIR, os.environ.get("NUMBA_CACHE_DIR")
    # in the environment too: numba re-reads its configuration from there when
    # a compile changes another setting (sim.engine.compile_engine does)
    numba_config.CACHE_DIR = os.environ["NUMBA_CACHE_DIR"] = keyed
    _KEYED_BASES.append(base)
    try:
        yield keyed
    finally:
        _KEYED_BASES.pop()
        if previous_env is None:
            os.environ.pop("NUMBA_CACHE_DIR", None)
        else:
            os.environ["NUMBA_CACHE_DIR"] = previous_env
        numba_config.CACHE_DIR = previous
