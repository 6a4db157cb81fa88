"""Compiled sweep engine: many independent runs of the loop, one per thread at a time.

The per-sample arithmetic is that of :class:`.loop._Stepper` (the lane engine
of :func:`.loop.run_block`), in the same order of operations, written as
scalar loops and compiled with numba: a run of a swept-sine point is a few
thousand to a few hundred thousand samples of an 11-state linear map, nine
exponentials (the junction at the Gauss nodes of the interval) and the
pre-amplifier filter, which is far below numpy's per-call overhead. Runs are
independent (each starts from its own equilibrium), so they are spread over
the available threads; the results do not depend on the number of threads
or on how the runs are grouped.

Steps of sample ``n`` (see :mod:`.loop`): ``y = ln(ADC(V))``, ``e = r - y``,
``w = clip(ki (c1 e + s) + u)``, ``s += Ts e``, then one interval of the
mechanics, junction and pre-amplifier gives the node currents and
``V[n+1] = sum(nodes * w_r) + a V[n] + noise``, clipped at saturation. A run
stops at its first sample whose largest node current exceeds the crash limit
(``ln(i/i_d) > crash_log_ratio``, or not finite).
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

__all__ = ["run_jobs", "assign_workers"]


@numba.njit(cache=True, parallel=True, fastmath=False)
def _run_jobs(  # pragma: no cover - compiled; checked against the scalar reference in the tests
    m, nf, iw, w_r, a_pre, inv_lsb, ln_lsb, qmax, quantise, ki, c1, ts, wlim, vsat, crash_limit,
    f0, s0, v0, offsets, setpoint, command, dist, noise, rows_re, rows_im, workers,
    y_out, w_out, v_out, cur_re, cur_im, crash_at, crash_peak,
):
    n_cols = m.shape[1]
    q1 = n_cols - nf
    for wk in numba.prange(workers.shape[0]):
        f = np.empty(nf)
        out = np.empty(n_cols)
        for slot in range(workers.shape[1]):
            j = workers[wk, slot]
            if j < 0:
                break
            for i in range(nf):
                f[i] = f0[j, i]
            s = s0[j]
            v = v0
            for n in range(offsets[j], offsets[j + 1]):
                v_out[n] = v
                if quantise:
                    code = np.rint(v * inv_lsb)
                    code = max(code, 1.0)
                    code = min(code, qmax)
                else:
                    code = max(v * inv_lsb, 1.0)
                y = math.log(code) + ln_lsb
                err = setpoint[n] - y
                w = err * c1
                w += s
                w *= ki
                w += command[n]
                w = min(max(w, -wlim), wlim)
                s = s + ts * err
                f[iw] = w
                for c in range(n_cols):
                    out[c] = 0.0
                for i in range(nf):
                    fi = f[i]
                    if fi != 0.0:
                        for c in range(n_cols):
                            out[c] += fi * m[i, c]
                for i in range(nf):
                    f[i] = out[i]
                acc = 0.0
                cre = 0.0
                cim = 0.0
                peak = -np.inf
                bad = False
                for k in range(q1):
                    a = math.exp(out[nf + k] + dist[n])
                    if a > peak:
                        peak = a
                    elif a != a:  # nan
                        bad = True
                    acc += a * w_r[k]
                    cre += a * rows_re[j, k]
                    cim += a * rows_im[j, k]
                v_new = acc + a_pre * v + noise[n]
                v = min(max(v_new, -vsat), vsat)
                y_out[n] = y
                w_out[n] = w
                cur_re[n] = cre
                cur_im[n] = cim
                pk = math.log(peak) if peak > 0.0 else -np.inf
                if bad or not (pk <= crash_limit):
                    crash_at[j] = n - offsets[j]
                    crash_peak[j] = math.nan if bad else pk
                    break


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
    engine: dict,
    stepper_constants: tuple,
    *,
    crash_limit: float,
    f0: NDArray[np.float64],
    s0: NDArray[np.float64],
    v0: float,
    offsets: NDArray[np.int64],
    setpoint: NDArray[np.float64],
    command: NDArray[np.float64],
    dist: NDArray[np.float64],
    noise: NDArray[np.float64],
    rows: NDArray[np.complex128],
) -> dict[str, NDArray]:
    """Run ``J`` independent runs whose inputs are concatenated.

    Parameters
    ----------
    engine
        ``StmLoop._engine`` (fused matrix ``m``, ``nf``, ``iw``, ``w_r``, ``a_pre``).
    stepper_constants
        ``(inv_lsb, ln_lsb, qmax, quantise, ki, c1, ts, wlim, vsat)`` of the loop.
    crash_limit
        Largest ``ln(i/i_d)`` before a run counts as a tip crash.
    f0, s0, v0
        Initial linear state (J, nF), integrator (J,) and pre-amplifier output (V).
    offsets
        (J + 1,) start of each run in the flat arrays.
    setpoint, command, dist, noise
        Flat inputs (nepers, V, nepers, V).
    rows
        (J, q + 1) complex weights turning the node currents into each run's
        demodulation phasor per sample.

    Returns
    -------
    dict
        Flat ``y``, ``w``, ``v``, complex ``cur``; per run ``crash_at``
        (sample index of the crash in the run, -1 if none) and ``crash_peak``.
    """
    inv_lsb, ln_lsb, qmax, quantise, ki, c1, ts, wlim, vsat = stepper_constants
    total = int(offsets[-1])
    n_jobs = offsets.size - 1
    y = np.empty(total)
    w = np.empty(total)
    v = np.empty(total)
    cur_re = np.empty(total)
    cur_im = np.empty(total)
    crash_at = np.full(n_jobs, -1, dtype=np.int64)
    crash_peak = np.zeros(n_jobs)
    workers = assign_workers(np.diff(offsets), numba.get_num_threads())
    _run_jobs(
        np.ascontiguousarray(engine["m"]), int(engine["nf"]), int(engine["iw"]), np.ascontiguousarray(engine["w_r"]),
        float(engine["a_pre"]), float(inv_lsb), float(ln_lsb), float(qmax), bool(quantise), float(ki), float(c1),
        float(ts), float(wlim), float(vsat), float(crash_limit),
        np.ascontiguousarray(f0, dtype=float), np.ascontiguousarray(s0, dtype=float), float(v0),
        np.ascontiguousarray(offsets, dtype=np.int64), setpoint, command, dist, noise,
        np.ascontiguousarray(rows.real), np.ascontiguousarray(rows.imag), workers,
        y, w, v, cur_re, cur_im, crash_at, crash_peak,
    )
    return {"y": y, "w": w, "v": v, "cur": cur_re + 1j * cur_im, "crash_at": crash_at, "crash_peak": crash_peak}
