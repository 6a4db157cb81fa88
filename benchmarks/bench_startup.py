"""Start-up cost of ``stmid`` as a command.

Prints, in one run, the CPU seconds (user + system, smallest of ``--repeat``
runs) of ``python -c "import numpy"`` (the floor), ``import stmid``,
``stmid --help`` and ``stmid <cmd> --help`` for every command, and each one's
ratio to the numpy floor. Goal: every ``--help`` <= 0.5 CPU-s and <= 1.5x
the numpy import.

Run: ``python benchmarks/bench_startup.py [--repeat 5] [--root OTHER_CHECKOUT]``;
``--root`` measures another checkout of stmid (e.g. the commit before a change).
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path

from _cpu import byte_compiled, child_cpu_s, python_cmd

#: The caller's environment, taken before stmid.cli sets its BLAS thread defaults
#: in this process (children must start as a user's shell would start them).
_ENV = dict(os.environ)

from stmid.cli import COMMANDS  # noqa: E402

GOAL_CPU_S = 0.5
GOAL_RATIO = 1.5


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--root", default=str(Path(__file__).resolve().parents[1]),
                    help="the stmid checkout to measure (default: this one), e.g. an older commit")
    args = ap.parse_args()
    print(f"stmid from {args.root}")
    byte_compiled(args.root)
    env = {**_ENV, "PYTHONPATH": args.root}
    cwd = tempfile.gettempdir()  # so that the current directory's stmid is not imported instead
    floor = child_cpu_s(python_cmd("-c", "import numpy"), repeat=args.repeat, env=env, cwd=cwd)
    print(f"{'python -c import numpy':<28} {floor:6.3f} CPU-s  1.00x (floor)")
    rows = [("import stmid", python_cmd("-c", "import stmid"))]
    rows.append(("stmid --help", python_cmd("-m", "stmid", "--help")))
    rows += [(f"stmid {c} --help", python_cmd("-m", "stmid", c, "--help")) for c in COMMANDS]
    worst = 0.0
    for label, cmd in rows:
        cpu = child_cpu_s(cmd, repeat=args.repeat, env=env, cwd=cwd)
        if "--help" in label:
            worst = max(worst, cpu)
        print(f"{label:<28} {cpu:6.3f} CPU-s {cpu / floor:5.2f}x")
    ok = worst <= GOAL_CPU_S and worst <= GOAL_RATIO * floor
    print(f"slowest --help: {worst:.3f} CPU-s = {worst / floor:.2f}x numpy "
          f"(goal <= {GOAL_CPU_S} CPU-s and <= {GOAL_RATIO}x): {'met' if ok else 'NOT met'}")


if __name__ == "__main__":
    main()
