#!/usr/bin/env python3
"""The measurement behind ``stmid.fit.vf_linalg.GRAM_KAPPA_MAX``.

A relocation step of vector fitting takes its triangular factor from the
column-scaled Gram matrix (:func:`~stmid.fit.vf_linalg.gram_r_factor`) only
when ``||R_s||_F ||R_s^-1||_F`` is at most ``GRAM_KAPPA_MAX``, because the Gram
matrix squares the condition number. This script shows what that costs in
accuracy on the fits stmid really does: it records every ``vector_fit`` call
that ``fit_plant`` makes on the ten cases of ``benchmarks/bench_fit.py``, takes
one relocation step from each call's starting poles twice -- with the
Householder factor and with the Gram factor whatever its bound -- with the
compiled kernel's own functions, and prints the largest relative distance
between the two steps' poles, binned by the bound.

Run: ``python scripts/check_gram_threshold.py`` from the repository root
(about a minute). Expect the worst distance below the threshold to stay a
decade under vector fitting's default pole tolerance (1e-6).
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

EDGES = (0.0, 1e2, 1e3, 1e4, 2e4, 3e4, 5e4, 1e5, 1e6, np.inf)


def _record_calls():
    """``(f, h, keywords)`` of every vector_fit call of fit_plant on bench_fit's cases."""
    import bench_fit

    from stmid.fit import delay, seed, vectfit
    from stmid.fit.pipeline import fit_plant

    calls = []
    original = vectfit.vector_fit

    def recording(f_hz, h, **kw):
        calls.append((np.asarray(f_hz, float), np.asarray(h, complex), dict(kw)))
        return original(f_hz, h, **kw)

    modules = (vectfit, seed, delay)
    for module in modules:
        module.vector_fit = recording
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for label, g in bench_fit._cases():
                fit_plant(g)
                print(f"recorded {label}: {len(calls)} calls so far", flush=True)
    finally:
        for module in modules:
            module.vector_fit = original
    return calls


def _both_steps(vf_relocation, f, h, kw):
    """One relocation from the call's starting poles (scaled frequencies, as
    vector_fit's kernel prepares them) with the Householder factor and with the
    Gram factor whatever its bound: ``(householder poles, gram poles, bound)``,
    a side None where its step is degenerate or the Gram matrix is not positive
    definite (bound inf then). ``vf_relocation`` is the numba module
    (:func:`stmid.fit.vf_interface.numba_code`)."""
    from stmid.fit import vectfit, vf_linalg

    n_extra = {"none": 0, "constant": 1, "linear": 2}[kw.get("asymptote", "constant")]
    poles0 = kw.get("initial_poles_rad_s")
    if poles0 is None:
        poles0 = vectfit.starting_poles(kw["n_poles"], float(f.min()), float(f.max()))
    w_ref = 2 * np.pi * float(f.max())
    om = f / float(f.max())
    poles = vectfit._order_poles(np.asarray(poles0, complex) / w_ref)
    w = np.ones(f.size) if kw.get("weights") is None else np.asarray(kw["weights"], float)
    hd = h * np.exp(2j * np.pi * f * kw.get("delay_s", 0.0))
    w = w / w.max()
    hd = hd / np.max(w * np.abs(hd))  # the problem is homogeneous in w and h
    wh = w * hd
    beta = np.linalg.norm(wh) / om.size
    n = poles.size
    up, real = vf_relocation.split_poles(poles)
    work = np.empty(vf_linalg.work_size(om.size, 2 * n + n_extra + 1, vf_linalg.BLOCK_FREQS))
    rows = (om, w, wh.real.copy(), wh.imag.copy(), up, real, n_extra)
    relaxed = bool(kw.get("relaxed", True))

    def new_poles(r, re_phi):
        ct, dt, _, rank, _ = vf_relocation._scaling_function(r, n + n_extra, n, om.size, re_phi, beta, relaxed)
        wr, wi = np.empty(n), np.empty(n)
        if rank == 0 or not vf_relocation._sigma_zeros(poles, ct, dt, wr, wi):
            return None
        return vf_relocation._stable_ordered(wr, wi, 0.0)

    re_phi = np.zeros(n)
    r_gram, accepted = vf_linalg.gram_r_factor(*rows, re_phi, work, vf_linalg.BLOCK_FREQS, np.inf)
    bound = vf_linalg.condition_bound(r_gram / np.linalg.norm(r_gram, axis=0)) if accepted else np.inf
    gram = new_poles(r_gram, re_phi) if accepted else None
    re_phi = np.zeros(n)
    householder = new_poles(vf_linalg.r_factor(*rows, True, re_phi, work, vf_linalg.BLOCK_FREQS), re_phi)
    return householder, gram, bound


def main() -> None:
    from stmid.fit.vf_interface import numba_code
    from stmid.fit.vf_linalg import GRAM_KAPPA_MAX

    vf_relocation = numba_code()  # imported with numba's cache keyed by all the kernel's sources

    calls = _record_calls()
    rows = []
    for f, h, kw in calls:
        householder, gram, bound = _both_steps(vf_relocation, f, h, kw)
        if householder is None or gram is None or gram.size != householder.size:
            rows.append((bound, np.inf))
            continue
        dist = np.abs(gram[:, None] - householder[None, :]).min(axis=1) / np.abs(householder)
        rows.append((bound, float(dist.max()) if dist.size else 0.0))
    a = np.array(rows)
    print(f"\n{len(a)} relocation steps; GRAM_KAPPA_MAX = {GRAM_KAPPA_MAX:g}")
    print(f"{'bound from':>11s} {'to':>9s} {'steps':>6s} {'median':>9s} {'worst':>9s}  (relative pole distance)")
    for lo, hi in zip(EDGES[:-1], EDGES[1:]):
        inside = (a[:, 0] >= lo) & (a[:, 0] < hi)
        if inside.any():
            d = a[inside, 1]
            print(f"{lo:11.0e} {hi:9.0e} {inside.sum():6d} {np.median(d):9.1e} {d.max():9.1e}")
    below = a[a[:, 0] <= GRAM_KAPPA_MAX, 1]
    print(f"at or below the threshold: {below.size} steps ({below.size / len(a):.0%}), worst {below.max():.1e}")


if __name__ == "__main__":
    main()
