"""Benchmark: stmid.read_frf vs scikit-rf's Network on the same Touchstone file.

Reads ``../shared/data/real/keysight_n5242a_resonator_36mm.s2p`` (401 points,
2-port RI) with both libraries in the same run, checks they agree on S21, and
prints the best-of-N time per read of each and the ratio. scikit-rf is the
``bench`` extra (``pip install scikit-rf``).

Usage::

    python benchmarks/bench_read.py [--repeat 50] [--file PATH]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from stmid import read_frf

DEFAULT = (
    Path(__file__).resolve().parents[2] / "shared" / "data" / "real"
    / "keysight_n5242a_resonator_36mm.s2p"
)


def _best(fn, repeat: int) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=50)
    ap.add_argument("--file", type=Path, default=DEFAULT)
    args = ap.parse_args()
    try:
        import skrf
    except ImportError:
        raise SystemExit("scikit-rf is not installed: pip install scikit-rf (the 'bench' extra)")

    ours = read_frf(args.file, channel="S21")
    net = skrf.Network(str(args.file))
    theirs = net.s[:, 1, 0]
    assert np.array_equal(ours.f_hz, net.f), "frequency grids differ"
    err = float(np.max(np.abs(ours.h - theirs) / np.abs(theirs)))
    t_stmid = _best(lambda: read_frf(args.file, channel="S21"), args.repeat)
    t_skrf = _best(lambda: skrf.Network(str(args.file)), args.repeat)
    print(f"file: {args.file.name} ({len(ours)} points), best of {args.repeat}")
    print(f"S21 max relative difference stmid vs scikit-rf {skrf.__version__}: {err:.1e}")
    print(f"stmid.read_frf    {t_stmid * 1e3:8.3f} ms")
    print(f"skrf.Network      {t_skrf * 1e3:8.3f} ms")
    print(f"ratio stmid/skrf  {t_stmid / t_skrf:8.2f}")


if __name__ == "__main__":
    main()
