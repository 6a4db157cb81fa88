"""Straightforward per-sample reference implementation of a swept-sine run.

One frequency point at a time, one sample at a time, from the sampled path's
own matrices (``phi``, ``gam_old``, ``gam_new``, node maps) and an explicit
delay line, without the fused matrix of :func:`.loop.run_block` and
:mod:`.kernel`, recording the signals and demodulating them afterwards
(:func:`.sweep._lockins`, numpy) where the kernel accumulates its lock-ins
while stepping. It is slow (tens of microseconds per sample) and exists to
check the compiled engine (tests) and to measure its speed-up
(``benchmarks/bench_sim.py``).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from .loop import StmLoop
from .plan import SweepPlan
from .sweep import Record, SweepResult, _assemble, _demodulate, _JobData, build_jobs, experiment_time_s

__all__ = ["run_sweep_scalar"]


def _run_job(loop: StmLoop, d: _JobData, n: int) -> None:
    """Step one run of ``n`` samples from equilibrium, filling ``d.y``, ``d.w``, ``d.v``, ``d.cur``."""
    p = loop.path
    e = loop._engine
    k = loop.junction.k_per_a
    kd = p.kd
    w0 = d.w0
    x = e["f_unit"][: p.order] * w0
    hist = deque([w0] * (kd + 2), maxlen=kd + 2)  # hist[j] = w[n - j] after appending w[n]
    s_int = w0 / loop.pi.ki
    v = e["v_set"]
    w_r = e["w_r"]
    a_pre = e["a_pre"]
    lsb = loop.adc.lsb_v
    qmax = loop.adc.max_code
    quantise = loop.adc.bits is not None
    ki, c1, ts = loop.pi.ki, loop.pi.direct_gain, loop.ts_s
    wlim, vsat = loop.w_limit_v, loop.preamp.saturation_v
    c_nodes = np.vstack([p.c_x, p.c_end[None, :]])
    g_old = np.concatenate([p.g_old, [p.g_end_old]])
    g_new = np.concatenate([p.g_new, [p.g_end]])
    row = d.phasor_row
    for i in range(n):
        d.v[i] = v
        code = round(v / lsb) if quantise else v / lsb
        code = min(max(code, 1.0), qmax) if quantise else max(code, 1.0)
        y = math.log(code) + math.log(lsb)
        err = d.setpoint[i] - y
        w = ki * (s_int + c1 * err) + d.command[i]
        w = min(max(w, -wlim), wlim)
        s_int += ts * err
        hist.appendleft(w)
        w_new, w_old = hist[kd], hist[kd + 1]
        nodes = np.exp(k * (c_nodes @ x + g_old * w_old + g_new * w_new) + d.dist[i])
        x = p.phi @ x + p.gam_old * w_old + p.gam_new * w_new
        d.cur[i] = complex(nodes @ row)
        v = min(max(a_pre * v + float(nodes @ w_r) + d.noise[i], -vsat), vsat)
        d.y[i] = y
        d.w[i] = w


def run_sweep_scalar(loop: StmLoop, plan: SweepPlan, *, seed: int | None = 0, record: Record = "analog") -> SweepResult:
    """:func:`~.sweep.run_sweep` computed point by point, sample by sample.

    Same jobs, noise streams and lock-in as the batched version, so the FRFs
    agree with it to rounding; no crash detection (use it on safe plans).
    """
    import time

    t0 = time.perf_counter()
    jobs = build_jobs(plan, loop.fs_hz)
    results = {}
    for job in jobs:
        d = _JobData(loop, job, seed)
        _run_job(loop, d, job.n_total)
        results[job.index] = _demodulate(loop, job, d, record)
    frfs = _assemble(jobs, results)
    return SweepResult(
        frfs,
        experiment_time_s(jobs, loop.fs_hz),
        time.perf_counter() - t0,
        sum(j.n_total for j in jobs),
        plan.averages,
        record,
        tuple(jobs),
    )
