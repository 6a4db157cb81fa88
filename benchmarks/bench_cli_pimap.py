"""CPU cost of ``stmid pimap MODEL --out PNG --json JSON`` by part.

Runs the command in a fresh interpreter on the Pyadkin truth model of
``data/pyadkin`` (161 corner frequencies, the command's default) and splits its
CPU seconds into the map (``pi_map``), drawing (``plot_pi_map``), saving the
figure (``Figure.savefig``) and the rest (imports, reading, JSON, summary), up to
the command's return; the whole process (the OS's count, the interpreter's exit
included, ``_cpu.run_child``) ranks the runs, as in ``bench_cli_fit.py``.

Run: ``python benchmarks/bench_cli_pimap.py [--model data/pyadkin/truth_model.json]
[--compare OTHER_CHECKOUT] [--extra ARGS...]`` from the repository root;
``--compare`` measures another checkout of stmid (e.g. the commit before a
change) the same way in the same run.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from _cpu import TIMED_SOURCE, byte_compiled, run_child

# Executed in the child: wraps the parts with CPU timers, then runs the CLI.
_CHILD = r"""
import contextlib, json, sys, time
import stmid.cli  # first, as the console script does
import matplotlib.figure
import stmid.pimap, stmid.plot.pimap
spent = {"pi_map": 0.0, "draw": 0.0, "save": 0.0}
""" + TIMED_SOURCE + r"""
timed(stmid.pimap, "pi_map", "pi_map")
timed(stmid.plot.pimap, "plot_pi_map", "draw")
timed(matplotlib.figure.Figure, "savefig", "save")
args = json.loads(sys.argv[1])
with open(sys.argv[2], "w") as log, contextlib.redirect_stdout(log):
    spent["rc"] = getattr(stmid.cli, "console_main", stmid.cli.main)(args)  # as the console script runs it
spent["total"] = time.process_time()
print(json.dumps(spent))
"""


def measure(root: Path, model: str, extra: list[str]) -> dict[str, float]:
    """Run the pimap command with ``root``'s stmid; CPU seconds by part."""
    with tempfile.TemporaryDirectory() as tmp:
        argv = ["pimap", model, "--out", os.path.join(tmp, "pimap.png"), "--json", os.path.join(tmp, "pimap.json"), *extra]
        env = {**os.environ, "PYTHONPATH": str(root), "MPLBACKEND": "Agg"}
        out, process_s = run_child(
            [sys.executable, "-c", _CHILD, json.dumps(argv), os.path.join(tmp, "stdout.txt")],
            capture_output=True, text=True, env=env, cwd=tmp,
        )
    res = json.loads(out.stdout.strip().splitlines()[-1])
    res["process"] = process_s  # the whole process as the OS counts it (bench_cli_fit's measure)
    if res["rc"] != 0:
        raise SystemExit(f"stmid pimap exited {res['rc']} with {root}")
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="data/pyadkin/truth_model.json")
    ap.add_argument("--compare", type=Path, help="another stmid checkout to measure in the same run")
    ap.add_argument("--repeat", type=int, default=3, help="runs per checkout; the run of the smallest whole process is shown")
    ap.add_argument("--extra", nargs=argparse.REMAINDER, default=[], help="more pimap arguments")
    args = ap.parse_args()
    here = Path(__file__).resolve().parents[1]
    model = str(Path(args.model).resolve())
    roots = [("this checkout", here)] + ([("compared checkout", args.compare.resolve())] if args.compare else [])
    totals = {}
    for label, root in roots:
        byte_compiled(root)
        r = min((measure(root, model, args.extra) for _ in range(args.repeat)), key=lambda x: x["process"])
        totals[label] = r["process"]
        rest = r["total"] - r["pi_map"] - r["draw"] - r["save"]
        print(f"{label} ({root}):")
        print(f"  whole process        {r['process']:6.2f} s  (the OS's count, the interpreter's exit included)")
        print(f"  until it returned    {r['total']:6.2f} s")
        print(f"  pi_map               {r['pi_map']:6.2f} s")
        print(f"  draw                 {r['draw']:6.2f} s")
        print(f"  save the figure      {r['save']:6.2f} s")
        print(f"  imports, I/O, rest   {rest:6.2f} s")
    if args.compare:
        print(f"ratio compared/this: {totals['compared checkout'] / totals['this checkout']:.2f}x")


if __name__ == "__main__":
    main()
