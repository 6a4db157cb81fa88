"""CPU seconds of a child process (user + system), the measure the benchmarks use.

The machine is shared, so wall time says little; the CPU time a command
spends is what it costs. Used by the ``bench_*.py`` scripts that run stmid
as a command.
"""

from __future__ import annotations

import compileall
import resource
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

__all__ = ["byte_compiled", "child_cpu_s", "cpu_min_s", "python_cmd", "run_child", "TIMED_SOURCE"]


def byte_compiled(root: str | Path) -> None:
    """Byte-compile ``root``'s ``stmid`` package into its ``__pycache__`` folders,
    as ``pip install`` does for an installed copy, so that a measured child
    loads the modules instead of compiling them. An editable checkout in an
    environment with ``PYTHONDONTWRITEBYTECODE`` set (as on this project's
    machine) would otherwise compile every module on every run: 0.06-0.07
    CPU-s of a ``stmid fit``, which no installed copy pays."""
    if not compileall.compile_dir(str(Path(root) / "stmid"), quiet=1):
        raise SystemExit(f"{root}/stmid does not byte-compile")


def python_cmd(*args: str) -> list[str]:
    """``[python, *args]`` with this interpreter."""
    return [sys.executable, *args]


def cpu_min_s(fun: Callable[[], object], repeat: int = 1) -> float:
    """Smallest CPU seconds (this process) of ``repeat`` calls of ``fun``."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        fun()
        best = min(best, time.process_time() - t0)
    return best


def run_child(cmd: Sequence[str], **run_kwargs) -> tuple[subprocess.CompletedProcess, float]:
    """Run ``cmd`` to its end (``subprocess.run(cmd, check=True, **run_kwargs)``);
    the completed process and its user + system CPU seconds, the whole process
    as the OS counts it (the interpreter's exit included)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(cmd, check=True, **run_kwargs)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return done, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def child_cpu_s(
    cmd: Sequence[str], *, repeat: int = 1, env: dict[str, str] | None = None, cwd: str | None = None
) -> float:
    """Smallest user + system CPU seconds of ``repeat`` runs of ``cmd`` (which must exit 0),
    in the environment ``env`` (default: this process's)."""
    return min(run_child(cmd, stdout=subprocess.DEVNULL, env=env, cwd=cwd)[1] for _ in range(repeat))


#: Source of ``timed(owner, name, key)`` for the child programs of the
#: ``bench_cli_*`` scripts: wraps ``owner.name`` so that its CPU seconds add
#: up in ``spent[key]`` and its calls in ``spent[key + "_calls"]`` (``spent``,
#: a dict, and ``time`` must exist in the child).
TIMED_SOURCE = r"""
def timed(owner, name, key):
    orig = getattr(owner, name)
    spent.setdefault(key + "_calls", 0)
    def wrapper(*a, **k):
        t0 = time.process_time()
        try:
            return orig(*a, **k)
        finally:
            spent[key] += time.process_time() - t0
            spent[key + "_calls"] += 1
    setattr(owner, name, wrapper)
"""
