"""Benchmark: PI maps by stmid against a numpy brute force and the python-control way.

1. Models: :func:`stmid.pimap.pi_map` on each reference
   model against a straightforward numpy brute force on the same grid (the
   automatic model grid stmid analyses, bandwidth point included): every
   ``(wc, w)`` loop value at once, every -180 deg crossing interpolated on
   the grid, the ringing and bandwidth thresholds as the per-point roots of
   the quadratic of SPEC §5, no refinement. stmid also locates the crossings
   and ringing peaks that set the curves off the grid; goal: within 2x of
   the brute force. Prints the CPU times (smallest and median of
   ``--repeat`` runs, alternating the two sides), the ratio of the smallest
   and the largest relative differences (the brute force is only
   grid-accurate).

2. Measured data, the python-control way, per corner frequency wc (what a
   user would write today):

   * stability: ``stability_margins(frd(K_unit) * G_frd, returnall=True)`` ->
     the smallest gain margin;
   * ringing: bisection on ki of ``max |C feedback(ki K_unit, G)| > 10^(5/20)``;
   * bandwidth: bisection on ki of "first -3 dB crossing of ``|C feedback(ki K_unit, G)|``
     at or above 200 Hz" (``control.bandwidth`` does not accept FRD data).

   stmid computes the same three curves with its per-frequency closed forms
   (:func:`stmid.pimap.pi_map` on the same FRD). Both use the Pyadkin model
   (C = 53.1 dB) sampled on stmid's automatic model grid as an FRD, and the
   same wc grid.

Run: ``python benchmarks/bench_pimap.py [--n-wc 40] [--repeat 5]``
"""

from __future__ import annotations

import argparse
import math
import time
import warnings

import numpy as np

import control
from _cpu import cpu_min_s

from stmid.pimap import model_grid, pi_map, plant_grid
from stmid.pimap.plant import model_phase_rad
from stmid.reference import SCANNERS, pyadkin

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
            gm = np.atleast_1d(control.stability_margins(k_unit * g_frd, returnall=True)[0])
        gm = gm[np.isfinite(gm) & (gm > 0)]
        stab.append(float(gm.min()) if gm.size else math.nan)

        def gimg(ki):
            return c * np.abs(np.squeeze(control.feedback(ki * k_unit, g_frd).frdata))

        ring.append(_bisect(lambda ki: np.max(gimg(ki)) > gamma))
        bw.append(_bisect(lambda ki: bool(np.all(gimg(ki)[sel] >= 1 / math.sqrt(2)))))
    return np.array(stab), np.array(ring), np.array(bw)


def _roots(gamma: float, cp2: np.ndarray, glp: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-point ``{ki > 0 : |C K / (1 + K G)| > gamma}`` as (lower, upper): the
    quadratic ``A ki^2 + B ki - gamma^2 > 0`` of SPEC §5 solved directly."""
    g2 = gamma * gamma
    a = cp2 - g2 * (glp.real**2 + glp.imag**2)
    b = -2.0 * g2 * glp.real
    disc = b * b + 4.0 * a * g2
    ok = (a > 0) | ((b > 0) & (disc >= 0))
    with np.errstate(all="ignore"):
        sq = np.sqrt(np.maximum(disc, 0.0))
        r1, r2 = (-b + sq) / (2.0 * a), (-b - sq) / (2.0 * a)
        lo = np.where(a > 0, r1, np.minimum(r1, r2))
        hi = np.where(a > 0, np.inf, np.maximum(r1, r2))
    return np.where(ok, lo, np.inf), np.where(ok, hi, -np.inf)


def brute_force_map(model, f_hz: np.ndarray, wc: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(ki_stab, ki_ring, ki_bw) of ``K = ki (1/s + 1/wc)`` on the grid ``f_hz``, in numpy:
    all (wc, w) at once, crossings interpolated linearly in log w, no refinement."""
    w = 2 * math.pi * f_hz
    sign = 1.0 if model.dc_gain > 0 else -1.0
    g = sign * model.evaluate_s(1j * w)
    p = 1.0 / (1j * w[None, :]) + 1.0 / wc[:, None]
    glp = p * g[None, :]
    phase = model_phase_rad(model, w)[None, :] + np.angle(p)
    n = np.floor((phase + np.pi) / (2 * math.pi))
    r, k = np.nonzero(np.diff(n, axis=1))
    target = 2 * math.pi * np.maximum(n[r, k], n[r, k + 1]) - np.pi
    t = (target - phase[r, k]) / (phase[r, k + 1] - phase[r, k])
    log_mag = (1 - t) * np.log(np.abs(glp[r, k])) + t * np.log(np.abs(glp[r, k + 1]))
    stab = np.full(wc.size, np.inf)
    np.minimum.at(stab, r, np.exp(-log_mag))
    cp2 = model.dc_gain**2 * (p.real**2 + p.imag**2)
    ring = _roots(10 ** (RING_DB / 20), cp2, glp)[0].min(axis=1)
    sel = f_hz <= BW_HZ * (1 + 1e-12)
    lo, hi = _roots(1 / math.sqrt(2), cp2[:, sel], glp[:, sel])
    lo_max, hi_min = lo.max(axis=1), hi.min(axis=1)
    bw = np.where(np.isfinite(lo_max) & (lo_max <= hi_min), lo_max, np.nan)
    return np.where(np.isfinite(stab), stab, np.nan), np.where(np.isfinite(ring), ring, np.nan), bw


def _largest_rel(a: np.ndarray, b: np.ndarray) -> str:
    both = np.isfinite(a) & np.isfinite(b)
    miss = int(np.sum(np.isfinite(a) != np.isfinite(b)))
    rel = np.abs(a[both] - b[both]) / np.abs(b[both])
    return f"{rel.max() if rel.size else math.nan:.1e}" + (f" ({miss} wc one-sided)" if miss else "")


def models_vs_brute_force(n_wc: int, repeat: int) -> None:
    """Section 1 of the module docstring."""
    wc = np.geomspace(1e2, 1e6, n_wc)
    print(f"models: pi_map against a numpy brute force on the same grid, {n_wc} wc, "
          f"CPU s (min and median of {repeat} alternating runs), ratio of the minima")
    print(f"{'model':<9}{'N grid':>8}{'stmid min/med':>17}{'brute min/med':>17}{'ratio':>7}"
          "   largest rel. diff stab / ring / bw")
    worst = 0.0
    for name, make in SCANNERS.items():
        model = make()
        f = plant_grid(model, extra_hz=(BW_HZ, wc[0] / (2 * math.pi), wc[-1] / (2 * math.pi))).with_point(BW_HZ).f_hz
        t_s, t_b = [], []
        for _ in range(repeat):  # alternate the two sides
            t_s.append(cpu_min_s(lambda: pi_map(model, wc_rad_s=wc, bandwidth_hz=BW_HZ, ringing_db=RING_DB), 1))
            t_b.append(cpu_min_s(lambda: brute_force_map(model, f, wc), 1))
        m = pi_map(model, wc_rad_s=wc, bandwidth_hz=BW_HZ, ringing_db=RING_DB).maps[0]
        stab, ring, bw = brute_force_map(model, f, wc)
        diffs = " / ".join(_largest_rel(a, b) for a, b in
                           ((m.ki_stability, stab), (m.ki_ringing, ring), (m.ki_bandwidth, bw)))
        ratio = min(t_s) / min(t_b)
        worst = max(worst, ratio)
        print(f"{name:<9}{f.size:>8}{min(t_s):>9.4f}/{np.median(t_s):.4f}{min(t_b):>9.4f}/{np.median(t_b):.4f}"
              f"{ratio:>7.2f}   {diffs}")
    print(f"largest ratio stmid / brute force: {worst:.2f} (goal <= 2): {'met' if worst <= 2 else 'NOT met'}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-wc", type=int, default=40)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    models_vs_brute_force(args.n_wc, args.repeat)
    print()
    model = pyadkin().with_dc_gain_db(53.1)
    f = np.unique(np.append(model_grid(model, extra_hz=(BW_HZ,)), BW_HZ))
    frd = model.response(f)
    omega = 2 * math.pi * f
    g_frd = control.frd(frd.h, omega)
    wc = np.geomspace(1e3, 1e6, args.n_wc)
    print(f"plant: Pyadkin at 53.1 dB as an FRD of {f.size} points; {wc.size} corner frequencies")

    t0 = time.process_time()
    m = pi_map(frd, wc_rad_s=wc, frd_dc_gain=model.dc_gain, bandwidth_hz=BW_HZ, ringing_db=RING_DB).maps[0]
    t_stmid = time.process_time() - t0

    t0 = time.process_time()
    stab, ring, bw = python_control_map(g_frd, model.dc_gain, omega, wc)
    t_pc = time.process_time() - t0

    print(f"stmid pi_map          : {t_stmid:8.3f} CPU-s")
    print(f"python-control way    : {t_pc:8.3f} CPU-s")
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
