"""CPU cost of ``stmid fit data/pyadkin --out D`` by part.

Runs the command in a fresh interpreter (so imports are paid as a user pays
them) and splits its CPU seconds into: the fit itself (``fit_plant``), drawing
the two figures (``plot_division``, ``plot_fit``), saving them
(``Figure.savefig``: layout, rendering, PNG) and the rest (imports, reading,
division, writing model.json / report.md / plant_frf.csv), as the console
script runs it (``stmid.cli.console_main``). "In all" is the whole process as
the OS counts it (the child's user + system time), the interpreter's exit
included. Goal: the command <= 1.5 CPU-s in all, a figure save <= 0.3 CPU-s;
the fit is measured apart because it is being rewritten separately.

Run: ``python benchmarks/bench_cli_fit.py [--campaign data/pyadkin]
[--compare OTHER_CHECKOUT]`` from the repository root; ``--compare`` runs the
same measurement on another checkout of stmid (e.g. the commit before a
change) in the same run and prints both.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from _cpu import TIMED_SOURCE, byte_compiled, run_child

GOAL_TOTAL_CPU_S = 1.5
GOAL_SAVE_CPU_S = 0.3

# Executed in the child: wraps the parts with CPU timers, then runs the CLI.
_CHILD = r"""
import json, sys, time
import stmid.cli  # first, as the console script does (it sets the BLAS thread defaults)
import matplotlib.figure
import stmid.fit, stmid.plot.bode, stmid.plot.fit
spent = {"fit_plant": 0.0, "draw": 0.0, "save": 0.0}
""" + TIMED_SOURCE + r"""
timed(stmid.fit, "fit_plant", "fit_plant")
timed(stmid.plot.bode, "plot_division", "draw")
timed(stmid.plot.fit, "plot_fit", "draw")
timed(matplotlib.figure.Figure, "savefig", "save")
main = getattr(stmid.cli, "console_main", stmid.cli.main)  # as the console script runs it (older checkouts: main)
with open(sys.argv[2], "w") as log, __import__("contextlib").redirect_stdout(log):
    rc = main(["fit", sys.argv[1], "--out", sys.argv[3]])
spent["total"] = time.process_time()
spent["rc"] = rc
print(json.dumps(spent))
"""


def measure(root: Path, campaign: str) -> dict[str, float]:
    """Run the fit command with ``root``'s stmid; CPU seconds by part."""
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "PYTHONPATH": str(root), "MPLBACKEND": "Agg"}
        out, process_s = run_child(
            [sys.executable, "-c", _CHILD, campaign, os.path.join(tmp, "stdout.txt"), os.path.join(tmp, "out")],
            capture_output=True, text=True, env=env, cwd=tmp,  # cwd: no stray stmid on sys.path
        )
    res = json.loads(out.stdout.strip().splitlines()[-1])
    # the whole process as the OS counts it: also the interpreter's exit after
    # the command returned (module teardown, freeing), which process_time misses
    res["process"] = process_s
    if res["rc"] != 0:
        raise SystemExit(f"stmid fit exited {res['rc']} with {root}")
    return res


def report(label: str, r: dict[str, float]) -> None:
    rest = r["total"] - r["fit_plant"] - r["draw"] - r["save"]
    print(f"{label}:")
    print(f"  whole process        {r['process']:6.2f} s  (the OS's count, the interpreter's exit included)")
    print(f"  total CPU            {r['total']:6.2f} s  (until the command returned)")
    print(f"  fit_plant            {r['fit_plant']:6.2f} s")
    print(f"  draw 2 figures       {r['draw']:6.2f} s")
    print(f"  save {r['save_calls']} figures       {r['save']:6.2f} s  ({r['save'] / max(r['save_calls'], 1):.3f} s per save)")
    print(f"  imports, I/O, rest   {rest:6.2f} s")
    print(f"  command without fit  {r['total'] - r['fit_plant']:6.2f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--campaign", default="data/pyadkin")
    ap.add_argument("--compare", type=Path, help="another stmid checkout to measure in the same run")
    ap.add_argument("--repeat", type=int, default=3, help="runs per checkout; the smallest total is shown")
    args = ap.parse_args()
    here = Path(__file__).resolve().parents[1]
    campaign = str(Path(args.campaign).resolve())
    roots = [("this checkout", here)] + ([("compared checkout", args.compare.resolve())] if args.compare else [])
    results = {}
    for label, root in roots:
        byte_compiled(root)
        results[label] = min((measure(root, campaign) for _ in range(args.repeat)), key=lambda r: r["process"])
        report(f"{label} ({root})", results[label])
    r = results["this checkout"]
    per_save = r["save"] / max(r["save_calls"], 1)
    print(f"goal: whole process <= {GOAL_TOTAL_CPU_S} CPU-s: {'met' if r['process'] <= GOAL_TOTAL_CPU_S else 'NOT met'} "
          f"({r['process']:.2f}; without fit_plant {r['process'] - r['fit_plant']:.2f}); "
          f"a save <= {GOAL_SAVE_CPU_S} CPU-s: {'met' if per_save <= GOAL_SAVE_CPU_S else 'NOT met'} ({per_save:.3f})")
    if args.compare:
        o = results["compared checkout"]
        print(f"ratio compared/this: whole process {o['process'] / r['process']:.2f}x, "
              f"without fit {(o['process'] - o['fit_plant']) / (r['process'] - r['fit_plant']):.2f}x, "
              f"per save {o['save'] / max(o['save_calls'], 1) / per_save:.2f}x")


if __name__ == "__main__":
    main()
