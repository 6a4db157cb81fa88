"""Benchmark: stmid.io.nanonis.read_nanonis vs nanonis-xarray's read_dat on the same files.

Reads the five real Nanonis files of tests/data/real/nanonis/ with both
libraries in the same run, checks that they agree on the sweep-1 forward and
backward current of z.dat, and prints the best-of-N CPU time per read of each
(``time.process_time``) and the ratio; a file the peer cannot read is marked
``fails``. nanonis-xarray (the repository the
files come from) is a benchmark peer only: ``pip install nanonis-xarray``.

Usage::

    python benchmarks/bench_nanonis.py [--repeat 20]
"""

from __future__ import annotations

import argparse
import time
import warnings
from pathlib import Path

import numpy as np

from stmid.io.nanonis import read_nanonis

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "real" / "nanonis"


def _best_cpu(fn, repeat: int) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=20)
    args = ap.parse_args()
    try:
        from nanonis_xarray import read_dat
    except ImportError:
        raise SystemExit("nanonis-xarray is not installed: pip install nanonis-xarray") from None

    z = DATA / "z.dat"
    ours = read_nanonis(z)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        theirs = read_dat(z)
    for backward, direction in ((False, "fw"), (True, "bw")):
        mine = ours.column(ours.find("Current", sweep=1, backward=backward))
        peer = np.asarray(theirs["current"].sel(sweep=1, direction=direction).pint.magnitude)
        assert np.array_equal(mine, peer), f"z.dat sweep 1 {direction} currents differ"
    print(f"best of {args.repeat}, CPU time per read (time.process_time)")
    print(f"{'file':14s} {'stmid ms':>10s} {'nanonis-xarray ms':>18s} {'ratio':>7s}")
    for path in sorted(DATA.glob("*.dat")):
        t_ours = _best_cpu(lambda: read_nanonis(path), args.repeat)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t_peer = _best_cpu(lambda: read_dat(path), args.repeat)
        except Exception as exc:  # the peer's own limits (e.g. units pint does not know)
            print(f"{path.name:14s} {t_ours * 1e3:10.2f} {'fails: ' + type(exc).__name__:>18s} {'-':>7s}")
            continue
        print(f"{path.name:14s} {t_ours * 1e3:10.2f} {t_peer * 1e3:18.2f} {t_ours / t_peer:7.2f}")


if __name__ == "__main__":
    main()
