"""Benchmark: the dither's amplitude tracker (band-pass + Lyapunov filter, Fig. 4.3)
over a long signal, stmid's compiled loop against the straightforward one.

In one run, on the same 10 s signal at 50 kHz (a 1 kHz dither in noise):

* ``AmplitudeTracker(method="lyapunov").process`` (stmid: the compiled loop of
  :mod:`stmid.lbh.tracker_kernel`);
* ``scipy.signal.lfilter`` for the band-pass, then the Lyapunov update (4.8) as
  a Python loop over the samples (what stmid ran before, and what one writes
  first).

Checks they agree to the last bit and prints the best-of-N CPU seconds
(``time.process_time``) and the ratio. The first call of stmid's loads its
machine code (from the user cache, or built once from the shipped IR); it is
timed apart.

Usage: ``python benchmarks/bench_lbh.py [--repeat 3] [--seconds 10]``.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from _cpu import cpu_min_s
from scipy import signal

from stmid.lbh import AmplitudeTracker
from stmid.lbh.sections import steady_state

FS_HZ, DITHER_HZ, GAMMA, WIDTH_HZ = 50_000.0, 1000.0, 100.0, 300.0


def _straightforward(x: np.ndarray, b: np.ndarray, a: np.ndarray, scale: float) -> np.ndarray:
    v, _ = signal.lfilter(b, a, x, zi=steady_state(b, a) * x[0])
    mu, dphi = GAMMA / FS_HZ, 2.0 * math.pi * DITHER_HZ / FS_HZ
    t1 = t2 = 0.0
    out = np.empty(x.size)
    for k in range(x.size):
        ph = dphi * k
        s, c = math.sin(ph), math.cos(ph)
        e = v[k] - (t1 * s + t2 * c)
        t1 += mu * e * s
        t2 += mu * e * c
        out[k] = math.sqrt(t1 * t1 + t2 * t2)
    return scale * out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=10.0)
    args = ap.parse_args()
    n = int(args.seconds * FS_HZ)
    rng = np.random.default_rng(0)
    x = 0.008 * np.sin(2 * np.pi * DITHER_HZ * np.arange(n) / FS_HZ + 0.3) + 1e-3 * rng.normal(size=n) + 0.4

    def ours() -> np.ndarray:
        return AmplitudeTracker(fs_hz=FS_HZ, dither_hz=DITHER_HZ, gamma=GAMMA, bandpass_width_hz=WIDTH_HZ).process(x)

    t0 = time.process_time()
    got = ours()
    first = time.process_time() - t0
    tracker = AmplitudeTracker(fs_hz=FS_HZ, dither_hz=DITHER_HZ, gamma=GAMMA, bandpass_width_hz=WIDTH_HZ)
    b, a = tracker._bpf.ba
    want = _straightforward(x, b, a, tracker._scale)
    if got.tobytes() != want.tobytes():
        raise SystemExit("stmid's tracker and the straightforward loop disagree")
    t_ours = cpu_min_s(ours, repeat=args.repeat)
    t_loop = cpu_min_s(lambda: _straightforward(x, b, a, tracker._scale), repeat=args.repeat)
    print(f"band-pass + Lyapunov tracker over {n} samples ({args.seconds:g} s at {FS_HZ:g} Hz); "
          f"best of {args.repeat}, CPU seconds; same bits")
    print(f"  stmid AmplitudeTracker.process      {t_ours:7.4f}   (first call, loading the machine code: {first:.4f})")
    print(f"  lfilter + Python Lyapunov loop      {t_loop:7.4f}   ratio {t_loop / t_ours:.0f}x")


if __name__ == "__main__":
    main()
