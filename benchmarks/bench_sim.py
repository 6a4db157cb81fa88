"""Speed of the STM loop simulator.

Prints, in one run:

1. for each reference scanner's default campaign: the physical duration of
   the experiment on the instrument, the wall time of the simulation, their
   ratio (goal >= 100) and the loop samples simulated per second;
2. on one plan small enough for the slow path: the speed-up of the compiled
   engine (:func:`stmid.sim.sweep.run_sweep`, :mod:`stmid.sim.kernel`) over the straightforward
   per-sample loop (:func:`stmid.sim.scalar.run_sweep_scalar`, goal >= 20x)
   and the largest relative difference of their FRFs (must be < 1e-9).

Usage: ``python benchmarks/bench_sim.py [--quick]`` (``--quick``: Pyadkin only).
Timings depend on the machine and its load; the ratios are what matter.
"""

from __future__ import annotations

import argparse
import time
from importlib.metadata import version

import numpy as np

from stmid.reference import scanner
from stmid.sim.loop import StmLoop
from stmid.sim.plan import SweepPlan
from stmid.sim.scalar import run_sweep_scalar
from stmid.sim.sweep import default_plan, run_sweep


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="Pyadkin only")
    args = ap.parse_args()
    names = ["pyadkin"] if args.quick else ["lyding", "pyadkin", "omicron"]
    # the engine's machine code is loaded from the user cache, else built from its shipped IR
    # (or compiled by numba where that is stale): outside the timings, saying how long it took
    t0 = time.perf_counter()
    loop = StmLoop.from_model(scanner("pyadkin"))
    tiny = SweepPlan(default_plan(loop).bands[-1:], 2)
    run_sweep(loop, tiny, seed=0)
    print(f"engine load/compile and a {len(tiny.bands[0].frequencies_hz())}-point warm-up: "
          f"{time.perf_counter() - t0:.1f} s (numba {version('numba')}, one thread)")
    print()
    print("default campaigns (r and u sweeps, 8 averages)")
    print(f"{'scanner':<9} {'points':>6} {'physical s':>11} {'wall s':>8} {'phys/wall':>10} {'Msamples/s':>11}")
    for name in names:
        loop = StmLoop.from_model(scanner(name))
        plan = default_plan(loop)
        res = run_sweep(loop, plan, seed=0)
        print(
            f"{name:<9} {len(res.frfs['u2y']):>6} {res.simulated_time_s:>11.1f} {res.wall_time_s:>8.2f} "
            f"{res.simulated_time_s / res.wall_time_s:>10.1f} {res.samples / res.wall_time_s / 1e6:>11.2f}"
        )
    # batched vs per-sample on the same plan: the Pyadkin default plan's bands above 1 kHz
    loop = StmLoop.from_model(scanner("pyadkin"))
    full = default_plan(loop)
    plan = SweepPlan(tuple(b for b in full.bands if b.f_start_hz >= 1000.0), full.averages)
    t0 = time.perf_counter()
    fast = run_sweep(loop, plan, seed=1)
    t_fast = time.perf_counter() - t0
    t0 = time.perf_counter()
    slow = run_sweep_scalar(loop, plan, seed=1)
    t_slow = time.perf_counter() - t0
    diff = max(float(np.max(np.abs(fast.frfs[k].h / slow.frfs[k].h - 1))) for k in fast.frfs)
    print()
    print(f"same plan (Pyadkin default bands >= 1 kHz: {len(fast.frfs['u2y'])} points, "
          f"{fast.simulated_time_s:.1f} s physical, {slow.samples} samples)")
    print(f"  per-sample loop: {t_slow:8.2f} s  ({slow.samples / t_slow / 1e3:.0f} ksamples/s)")
    print(f"  compiled engine: {t_fast:8.2f} s  ({fast.samples / t_fast / 1e3:.0f} ksamples/s)")
    print(f"  speed-up {t_slow / t_fast:.1f}x, largest relative FRF difference {diff:.1e} (must be < 1e-9)")


if __name__ == "__main__":
    main()
