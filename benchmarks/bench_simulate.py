"""``stmid simulate`` as a command: x real time, warm and cold.

For each reference scanner's default campaign, runs ``stmid simulate
--scanner NAME --out DIR`` in a fresh interpreter twice with a new, empty
numba cache directory (``NUMBA_CACHE_DIR``, where the engine's machine code
is kept too): the first run builds the engine's machine code (cold: from the
LLVM IR shipped in ``stmid/sim/engine.ll``, or with numba when that IR is not
current for this checkout or target), the second loads it from the cache
(warm). The checkout is byte-compiled first, as an installed package is
(:func:`_cpu.byte_compiled`): otherwise, with ``PYTHONDONTWRITEBYTECODE``
set, every run compiles stmid's sources again, 0.04-0.07 CPU-s that no
installed copy pays. Prints the
experiment's physical duration (what the command reports), the CPU seconds
of each whole command (imports, compilation or cache load, simulation,
writing the four files) and their ratios, x real time. Goals: >= 100x warm,
>= 40x cold. CPU seconds, not wall time, because the machine is shared; the
command's own line reports wall time, which is printed for reference.

Run: ``python benchmarks/bench_simulate.py [--scanners lyding pyadkin omicron]
[--root OTHER_CHECKOUT]``; ``--root`` measures another checkout of stmid (e.g.
the commit before a change) the same way.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import tempfile
from pathlib import Path

from _cpu import byte_compiled, run_child

GOAL_WARM = 100.0
GOAL_COLD = 40.0
_LINE = re.compile(r"simulated ([0-9.]+) s of experiment in ([0-9.]+) s")


def run_command(scanner: str, out_dir: str, cache_dir: str, root: str) -> tuple[float, float, float]:
    """(physical s, command CPU s, simulation wall s as the command reports it) with ``root``'s stmid
    and numba's cache in ``cache_dir``."""
    env = {**os.environ, "NUMBA_CACHE_DIR": cache_dir, "PYTHONPATH": root}
    done, cpu = run_child(
        [sys.executable, "-m", "stmid", "simulate", "--scanner", scanner, "--out", out_dir],
        capture_output=True, text=True, env=env, cwd=os.path.dirname(out_dir),
    )
    m = _LINE.search(done.stdout)
    if m is None:
        raise SystemExit(f"unexpected output of stmid simulate: {done.stdout!r}")
    return float(m.group(1)), cpu, float(m.group(2))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scanners", nargs="+", default=["lyding", "pyadkin", "omicron"])
    ap.add_argument("--root", default=str(Path(__file__).resolve().parents[1]),
                    help="the stmid checkout to run (default: this one), e.g. an older commit for before/after")
    args = ap.parse_args()
    print(f"stmid from {args.root}")
    byte_compiled(args.root)
    print(f"{'scanner':<9}{'physical s':>11}{'cold CPU s':>11}{'x real':>8}{'warm CPU s':>11}{'x real':>8}"
          f"{'(wall in cmd)':>15}")
    worst_cold = worst_warm = float("inf")
    for name in args.scanners:
        with tempfile.TemporaryDirectory() as tmp:
            cache = os.path.join(tmp, "numba-cache")
            phys, cold, _ = run_command(name, os.path.join(tmp, "cold"), cache, args.root)
            _, warm, wall = run_command(name, os.path.join(tmp, "warm"), cache, args.root)
        worst_cold, worst_warm = min(worst_cold, phys / cold), min(worst_warm, phys / warm)
        print(f"{name:<9}{phys:>11.1f}{cold:>11.2f}{phys / cold:>8.0f}{warm:>11.2f}{phys / warm:>8.0f}"
              f"{phys / wall:>14.0f}x")
    print(f"slowest: warm {worst_warm:.0f}x (goal >= {GOAL_WARM:.0f}): {'met' if worst_warm >= GOAL_WARM else 'NOT met'}; "
          f"cold {worst_cold:.0f}x (goal >= {GOAL_COLD:.0f}): {'met' if worst_cold >= GOAL_COLD else 'NOT met'}")


if __name__ == "__main__":
    main()
