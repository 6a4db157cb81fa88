"""Start-up cost of ``stmid`` as a command (issue 13 goal 1).

Prints, in one run, the CPU seconds (user + system, smallest of ``--repeat``
runs) of ``python -c "import numpy"`` (the floor), ``import stmid``,
``stmid --help`` and ``stmid <cmd> --help`` for every command, and each one's
ratio to the numpy floor. Goal: every ``--help`` <= 0.5 CPU-s and <= 1.5x
the numpy import.

Run: ``python benchmarks/bench_startup.py [--repeat 5]`` from the repository
root (``python -m stmid`` imports the checkout's stmid when it is on the path).
"""

from __future__ import annotations

import argparse

from _cpu import child_cpu_s, python_cmd

from stmid.cli import COMMANDS

GOAL_CPU_S = 0.5
GOAL_RATIO = 1.5


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    floor = child_cpu_s(python_cmd("-c", "import numpy"), repeat=args.repeat)
    print(f"{'python -c import numpy':<28} {floor:6.3f} CPU-s  1.00x (floor)")
    rows = [("import stmid", python_cmd("-c", "import stmid"))]
    rows.append(("stmid --help", python_cmd("-m", "stmid", "--help")))
    rows += [(f"stmid {c} --help", python_cmd("-m", "stmid", c, "--help")) for c in COMMANDS]
    worst = 0.0
    for label, cmd in rows:
        cpu = child_cpu_s(cmd, repeat=args.repeat)
        if "--help" in label:
            worst = max(worst, cpu)
        print(f"{label:<28} {cpu:6.3f} CPU-s {cpu / floor:5.2f}x")
    ok = worst <= GOAL_CPU_S and worst <= GOAL_RATIO * floor
    print(f"slowest --help: {worst:.3f} CPU-s = {worst / floor:.2f}x numpy "
          f"(goal <= {GOAL_CPU_S} CPU-s and <= {GOAL_RATIO}x): {'met' if ok else 'NOT met'}")


if __name__ == "__main__":
    main()
