"""Benchmark: a PI map by stmid versus the python-control way, same data, one run.

The python-control way, per corner frequency wc (what a user would write today):

* stability: ``stability_margins(frd(K_unit) * G_frd)`` -> gain margin;
* ringing: bisection on ki of ``max |C feedback(ki K_unit, G)| > 10^(5/20)``;
* bandwidth: bisection on ki of "first -3 dB crossing of ``|C feedback(ki K_unit, G)|``
  at or above 200 Hz" (``control.bandwidth`` does not accept FRD data).

stmid computes the same three curves with its per-frequency closed forms
(:func:`stmid.pimap.pi_map` on the same FRD). Both use the Pyadkin model
(C = 53.1 dB) sampled on stmid's automatic model grid as an FRD, and the same
wc grid. Prints both times, the ratio and the largest relative differences.

Run: ``python benchmarks/bench_pimap.py [--n-wc 41]``
"""

from __future__ import annotations

import argparse
import math
import time
import warnings

import numpy as np

import control
from stmid.pimap import model_grid, pi_map
from stmid.reference import pyadkin

BW_HZ = 200.0
RING_DB = 5.0


def _bisect(pred, lo=1e-3, iters=45):
    """Smallest ki where pred turns True: doubling from lo, then bisection."""
    a = lo
    if pred(a):
        return math.nan
    b = 2 * a
    while not pred(b):
        a, b = b, 2 * b
        if b > 1e6:
            return math.nan
    for _ in range(iters):
        m = math.sqrt(a * b)
        a, b = (a, m) if pred(m) else (m, b)
    return math.sqrt(a * b)


def python_control_map(g_frd, c, omega, wc_list):
    gamma = 10 ** (RING_DB / 20)
    w_bw = 2 * math.pi * BW_HZ
    sel = omega <= w_bw * (1 + 1e-12)
    stab, ring, bw = [], [], []
    s = control.tf("s")
    for wc in wc_list:
        k_unit = control.frd(1 / s + 1 / wc, omega)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            gm = control.stability_margins(k_unit * g_frd)[0]
        stab.append(gm if np.isfinite(gm) else math.nan)

        def gimg(ki):
            return c * np.abs(np.squeeze(control.feedback(ki * k_unit, g_frd).frdata))

        ring.append(_bisect(lambda ki: np.max(gimg(ki)) > gamma))
        bw.append(_bisect(lambda ki: bool(np.all(gimg(ki)[sel] >= 1 / math.sqrt(2)))))
    return np.array(stab), np.array(ring), np.array(bw)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-wc", type=int, default=41)
    args = ap.parse_args()
    model = pyadkin().with_dc_gain_db(53.1)
    f = np.unique(np.append(model_grid(model, extra_hz=(BW_HZ,)), BW_HZ))
    frd = model.response(f)
    omega = 2 * math.pi * f
    g_frd = control.frd(frd.h, omega)
    wc = np.geomspace(1e3, 1e6, args.n_wc)
    print(f"plant: Pyadkin at 53.1 dB as an FRD of {f.size} points; {wc.size} corner frequencies")

    t0 = time.perf_counter()
    m = pi_map(frd, wc_rad_s=wc, frd_dc_gain=model.dc_gain, bandwidth_hz=BW_HZ, ringing_db=RING_DB).maps[0]
    t_stmid = time.perf_counter() - t0

    t0 = time.perf_counter()
    stab, ring, bw = python_control_map(g_frd, model.dc_gain, omega, wc)
    t_pc = time.perf_counter() - t0

    print(f"stmid pi_map          : {t_stmid:8.3f} s")
    print(f"python-control way    : {t_pc:8.3f} s")
    print(f"speed-up              : {t_pc / t_stmid:8.1f} x")
    for name, a, b in (
        ("ki_stability", m.ki_stability, stab),
        ("ki_ringing", m.ki_ringing, ring),
        ("ki_bandwidth", m.ki_bandwidth, bw),
    ):
        both = np.isfinite(a) & np.isfinite(b)
        rel = np.abs(a[both] - b[both]) / np.abs(b[both])
        k = int(np.argmax(rel)) if rel.size else 0
        miss = int(np.sum(np.isfinite(a) != np.isfinite(b)))
        print(
            f"largest relative difference {name:<13}: {rel.max() if rel.size else math.nan:.2e}"
            + (f" at wc = {wc[both][k]:.4g} rad/s" if rel.size else "")
            + (f"; {miss} wc where only one side has a value" if miss else "")
        )


if __name__ == "__main__":
    main()
