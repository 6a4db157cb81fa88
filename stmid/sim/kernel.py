"""Compiled sweep engine: the runs of a swept-sine plan, stepped and demodulated.

The per-sample arithmetic is that of :class:`.loop._Stepper` (the lane engine
of :func:`.loop.run_block`), in the same order of operations, written as
scalar loops and compiled with numba: a run of a swept-sine point is a few
thousand to a few hundred thousand samples of a small linear map, nine
exponentials (the junction at the Gauss nodes of the interval) and the
pre-amplifier filter, which is far below numpy's per-call overhead. Runs are
independent (each starts from its own equilibrium); the results do not depend
on how they are grouped (:func:`assign_workers`).

Compiled for one thread, once per user: the parallel
(``prange``) build took 2.9 CPU-s to compile against 1.2 s serial, and on a
machine shared by other jobs its threads add CPU time without making the
command cheaper; the compiled code is cached in the user cache directory
(:func:`stmid.cache.use_numba_cache`), so only the first run compiles.

Sample ``i`` of a run (see :mod:`.loop`): the injection
``a env(i) sin(c i)`` (``c = 2 pi f Ts``, raised-cosine fade-in over the
first ``ramp`` samples) on the log set-point or on the command;
``y = ln(ADC(V))``, ``e = r - y``, ``w = clip(ki (c1 e + s) + u)``,
``s += Ts e``; then one interval of the mechanics, junction and
pre-amplifier gives the node currents and
``V[i+1] = sum(nodes * w_r) + a V[i] + noise``, clipped at saturation. A run
stops at its first sample whose largest node current exceeds the crash limit
(``ln(i/i_d) > crash_log_ratio``, or not finite).

In the measuring windows (after ``n_settle`` samples, ``blocks`` windows of
``nb`` samples) the engine accumulates the window lock-ins that
:func:`.sweep._ratios` turns into FRF ratios (the same sums that
:func:`.sweep._lockins` forms from recorded signals):

====  =====================================================================
col   lock-in of
====  =====================================================================
0, 1  ``y`` (the controller's quantised sequence), plain basis
2, 3  ``w``, trend-removing basis (:func:`.sweep._sine_fit_basis`)
4, 5  ``ln(V/V_set)`` of the unquantised ``V`` (at least 1 LSB), plain
6, 7  ``V/V_set``, plain
8, 9  the pre-amplifier noise's share of ``V`` over ``V_set``, plain
10-13 real and imaginary parts of the node currents' per-sample phasor
      (``rows``) against the plain basis (re.cos, re.sin, im.cos, im.sin)
====  =====================================================================
"""

from __future__ import annotations

import math

from ..cache import use_numba_cache

use_numba_cache()  # before numba compiles or loads: the cache lives in the user cache directory

import numba  # noqa: E402
import numpy as np  # noqa: E402
from numpy.typing import NDArray  # noqa: E402

from .loop import StmLoop, _Stepper  # noqa: E402

__all__ = ["run_jobs", "assign_workers", "N_LOCKIN_COLUMNS"]

N_LOCKIN_COLUMNS = 14


@numba.njit(cache=True)  # one signature: run_jobs passes every argument with a fixed dtype
def _run_jobs(  # pragma: no cover - compiled; checked against the per-sample reference in the tests
    m, nf, iw, w_r, a_pre, inv_lsb, ln_lsb, qmax, quantise, ki, c1, ts, wlim, vsat, crash_limit,
    log_sp, v_set, lsb,
    f0, s0, offsets, is_r, amp, c_arg, ramp, n_settle, nb, woff, boff, plain, trend,
    dist, noise, rows_re, rows_im, workers,
    acc, crash_at, crash_peak,
):
    n_cols = m.shape[1]
    q1 = n_cols - nf
    peak_limit = math.exp(crash_limit)
    for wk in range(workers.shape[0]):
        f = np.empty(nf)
        out = np.empty(n_cols)
        for slot in range(workers.shape[1]):
            j = workers[wk, slot]
            if j < 0:
                break
            for i in range(nf):
                f[i] = f0[j, i]
            s = s0[j]
            v = v_set  # equilibrium: the pre-amplifier at its set-point output
            nv = 0.0  # noise share of v
            o = offsets[j]
            n_total = offsets[j + 1] - o
            b = 0
            kb = 0
            for i in range(n_total):
                env = 1.0
                if ramp[j] > 1 and i < ramp[j]:
                    env = 0.5 * (1.0 - math.cos(math.pi * i / ramp[j]))
                sig = amp[j] * env * math.sin(c_arg[j] * i)
                if is_r[j]:
                    sp = log_sp + sig
                    u = 0.0
                else:
                    sp = log_sp
                    u = sig
                if quantise:
                    code = np.rint(v * inv_lsb)
                    code = max(code, 1.0)
                    code = min(code, qmax)
                else:
                    code = max(v * inv_lsb, 1.0)
                y = math.log(code) + ln_lsb
                err = sp - y
                w = err * c1
                w += s
                w *= ki
                w += u
                w = min(max(w, -wlim), wlim)
                s = s + ts * err
                f[iw] = w
                for c in range(n_cols):
                    out[c] = 0.0
                for r in range(nf):
                    fr = f[r]
                    if fr != 0.0:
                        for c in range(n_cols):
                            out[c] += fr * m[r, c]
                for r in range(nf):
                    f[r] = out[r]
                acc_v = 0.0
                cre = 0.0
                cim = 0.0
                peak = -np.inf
                bad = False
                d = dist[o + i]
                for k in range(q1):
                    a = math.exp(out[nf + k] + d)
                    if a > peak:
                        peak = a
                    elif a != a:  # nan
                        bad = True
                    acc_v += a * w_r[k]
                    cre += a * rows_re[j, k]
                    cim += a * rows_im[j, k]
                # ln(peak) <= crash_limit, compared as peak <= exp(crash_limit) (no log per sample)
                if bad or not (peak <= peak_limit):
                    crash_at[j] = i
                    crash_peak[j] = math.nan if bad else (math.log(peak) if peak > 0.0 else -np.inf)
                    break
                if i >= n_settle[j]:
                    # window b, sample kb of its basis: counters instead of a division per sample
                    if i == n_settle[j]:
                        b = woff[j]
                        kb = boff[j]
                    elif kb == boff[j] + nb[j] - 1:
                        b += 1
                        kb = boff[j]
                    else:
                        kb += 1
                    pc = plain[kb, 0]
                    ps = plain[kb, 1]
                    acc[b, 0] += y * pc
                    acc[b, 1] += y * ps
                    acc[b, 2] += w * trend[kb, 0]
                    acc[b, 3] += w * trend[kb, 1]
                    vr = max(v, lsb) / v_set
                    lv = math.log(vr)
                    acc[b, 4] += lv * pc
                    acc[b, 5] += lv * ps
                    acc[b, 6] += vr * pc
                    acc[b, 7] += vr * ps
                    acc[b, 8] += nv / v_set * pc
                    acc[b, 9] += nv / v_set * ps
                    acc[b, 10] += cre * pc
                    acc[b, 11] += cre * ps
                    acc[b, 12] += cim * pc
                    acc[b, 13] += cim * ps
                nv = a_pre * nv + noise[o + i]
                v_new = acc_v + a_pre * v + noise[o + i]
                v = min(max(v_new, -vsat), vsat)


def assign_workers(lengths: NDArray[np.int64], n_workers: int) -> NDArray[np.int64]:
    """Runs to threads, longest first onto the least loaded thread.

    Returns ``(n_workers, k)`` run indices, padded with ``-1``.
    """
    lengths = np.asarray(lengths, dtype=np.int64)
    n_workers = max(1, min(int(n_workers), lengths.size))
    load = np.zeros(n_workers, dtype=np.int64)
    lists: list[list[int]] = [[] for _ in range(n_workers)]
    for j in np.argsort(-lengths, kind="stable"):
        wk = int(np.argmin(load))
        lists[wk].append(int(j))
        load[wk] += lengths[j]
    width = max(len(x) for x in lists)
    out = np.full((n_workers, width), -1, dtype=np.int64)
    for wk, x in enumerate(lists):
        out[wk, : len(x)] = x
    return out


def run_jobs(
    loop: StmLoop,
    *,
    runs: dict[str, NDArray],
    dist: NDArray[np.float64],
    noise: NDArray[np.float64],
) -> dict[str, NDArray]:
    """Step and demodulate ``J`` independent runs of ``loop``.

    Parameters
    ----------
    loop
        The :class:`~.loop.StmLoop`: its fused matrix and pre-amplifier
        filter (``_engine``), A/D, PI and limits (as :class:`.loop._Stepper`
        holds them), set-point and crash limit.
    runs
        Per-run arrays: ``offsets`` (J + 1, into ``dist``/``noise``),
        ``f0`` (J, nF), ``s0`` (J,), ``is_r``, ``amp``, ``c_arg``, ``ramp``,
        ``n_settle``, ``nb`` (J,), ``woff`` (J + 1, into the windows),
        ``boff`` (J + 1, into the bases), ``plain`` and ``trend`` (sum nb, 2)
        lock-in weights, ``rows`` (J, q + 1) complex node weights.
    dist, noise
        Flat ``k (d0 + h)`` (nepers) and pre-amplifier noise (V) per sample.

    Returns
    -------
    dict
        ``lockins`` (windows, 14) accumulated sums (module docstring),
        ``crash_at`` (J,) sample of the crash in the run (-1 if none) and
        ``crash_peak`` (J,) its ``ln(i/i_d)``.
    """
    e = loop._engine
    st = _Stepper(loop)
    offsets = np.ascontiguousarray(runs["offsets"], dtype=np.int64)
    n_jobs = offsets.size - 1
    acc = np.zeros((int(runs["woff"][-1]), N_LOCKIN_COLUMNS))
    crash_at = np.full(n_jobs, -1, dtype=np.int64)
    crash_peak = np.zeros(n_jobs)
    workers = assign_workers(np.diff(offsets), 1)
    rows = runs["rows"]
    _run_jobs(
        np.ascontiguousarray(st.m), int(st.nf), int(st.iw), np.ascontiguousarray(st.w_r),
        float(st.a_pre), float(st.inv_lsb), float(st.ln_lsb), float(st.qmax), bool(st.quantise), float(st.ki),
        float(st.c1), float(st.ts), float(st.wlim), float(st.vsat), float(loop.junction.crash_log_ratio),
        float(loop.log_setpoint), float(e["v_set"]), float(loop.adc.lsb_v),
        np.ascontiguousarray(runs["f0"], dtype=float), np.ascontiguousarray(runs["s0"], dtype=float), offsets,
        np.ascontiguousarray(runs["is_r"], dtype=np.bool_), np.ascontiguousarray(runs["amp"], dtype=float),
        np.ascontiguousarray(runs["c_arg"], dtype=float), np.ascontiguousarray(runs["ramp"], dtype=np.int64),
        np.ascontiguousarray(runs["n_settle"], dtype=np.int64), np.ascontiguousarray(runs["nb"], dtype=np.int64),
        np.ascontiguousarray(runs["woff"], dtype=np.int64), np.ascontiguousarray(runs["boff"], dtype=np.int64),
        np.ascontiguousarray(runs["plain"], dtype=float), np.ascontiguousarray(runs["trend"], dtype=float),
        np.ascontiguousarray(dist, dtype=float), np.ascontiguousarray(noise, dtype=float),
        np.ascontiguousarray(rows.real), np.ascontiguousarray(rows.imag), workers,
        acc, crash_at, crash_peak,
    )
    return {"lockins": acc, "crash_at": crash_at, "crash_peak": crash_peak}
