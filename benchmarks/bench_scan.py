"""Speed of the simulated raster scan: a 64 x 64 pixel scan at Table 4.1's settings.

Prints, in one run, for self-tuning on and off on the ``litho-lines`` surface
(20 nm square, 60 nm/s, 4 kHz dither at 10 dB SNR, 400 Hz band-pass, Pyadkin
scanner at fs = 50 kHz):

* the physical time the instrument would take (64 lines of hold + trace +
  retrace at 60 nm/s) and the traces alone,
* the wall time of the simulation and the ratios (goal: >= 10x faster than
  the instrument, also checked against the traces alone),
* for comparison, the wall time of the same scan stepped one line at a time
  (one lane per run, the straightforward way) on 4 lines, scaled to 64.

Usage: ``python benchmarks/bench_scan.py``. Timings depend on the machine and
its load; the ratios are what matter.
"""

from __future__ import annotations

import time

from stmid.reference import pyadkin
from stmid.sim.loop import StmLoop
from stmid.sim.scan import ScanSettings, run_scan
from stmid.sim.selftune import SelfTuning
from stmid.sim.surface import builtin_surface

GOAL = 10.0


def main() -> int:
    loop = StmLoop.from_model(pyadkin())
    surface = builtin_surface("litho-lines", size_nm=20.0)
    worst = float("inf")
    walls = {}
    for on in (True, False):
        st = ScanSettings(pixels=64, lines=64, tuning=SelfTuning(enabled=on))
        t0 = time.perf_counter()
        res = run_scan(loop, surface, settings=st, seed=0)
        wall = time.perf_counter() - t0
        walls[on] = wall
        ratio = res.instrument_time_s / wall
        ratio_trace = res.trace_time_s / wall
        worst = min(worst, ratio_trace)
        print(
            f"self-tuning {'on ' if on else 'off'}: 64 x 64 px, 20 nm at {st.speed_nm_s:g} nm/s: instrument "
            f"{res.instrument_time_s:.1f} s (traces alone {res.trace_time_s:.1f} s), simulated in {wall:.2f} s "
            f"-> {ratio:.1f}x faster than the instrument ({ratio_trace:.1f}x vs the traces alone)"
        )
    # one lane at a time (what a per-line loop would cost), self-tuning on, 4 lines scaled to 64
    st1 = ScanSettings(pixels=64, lines=1)
    t0 = time.perf_counter()
    for _ in range(4):
        run_scan(loop, surface, settings=st1, seed=0)
    per_line = (time.perf_counter() - t0) / 4
    print(f"one line per run: {per_line:.2f} s per line -> {64 * per_line:.1f} s for 64 lines "
          f"(the 64-lane self-tuned scan is {64 * per_line / walls[True]:.1f}x faster)")
    print(f"goal >= {GOAL:g}x (traces alone): {'met' if worst >= GOAL else 'NOT met'} ({worst:.1f}x)")
    return 0 if worst >= GOAL else 1


if __name__ == "__main__":
    raise SystemExit(main())
