"""The sweep engine's time loop, compiled by numba as a C function (see :mod:`.kernel`).

Imported only to compile (a cold start): :func:`compile_engine` returns the
``numba.cfunc``; :mod:`stmid.native` keeps its machine code. The arguments
are raw pointers laid out as :data:`.engine_layout.ARGS`, :data:`.engine_layout.PRM`,
:data:`.engine_layout.DIMS`, :data:`.engine_layout.JOB_F` and :data:`.engine_layout.JOB_I` say;
:func:`.kernel.run_jobs` documents what they hold.
"""

from __future__ import annotations

import math
import os

from ..cache import use_numba_cache

use_numba_cache()  # before numba compiles: its cache lives in the user cache directory

import numba  # noqa: E402
import numpy as np  # noqa: E402
from numba import types as nt  # noqa: E402

from .engine_layout import ARGS, INT_ARGS, JOB_F, JOB_I, MECH_COLUMN_BLOCK, N_LOCKIN_COLUMNS, SIG_CHUNK  # noqa: E402

__all__ = ["NEAR_MIN_NODES", "NEAR_SPREAD", "compile_engine", "expm1_near"]

_N_JOB_F, _N_JOB_I = len(JOB_F), len(JOB_I)
_SLP = "NUMBA_SLP_VECTORIZE"

#: Largest distance (nepers) of a node's log current from the middle node's at
#: which the engine takes that node's current from the middle one's
#: (:func:`expm1_near`) instead of from an exponential of its own.
NEAR_SPREAD = 1.0 / 32.0
#: Fewest nodes at which that pays: Pyadkin's 9 nodes 82 -> 73 ns per sample;
#: with Omicron's 5 (and no delay, so each sample's currents feed the next
#: sample's command) the longer chain to the currents costs more than 4
#: exponentials: 67 -> 77 ns.
NEAR_MIN_NODES = 8
_C3, _C4, _C5, _C6, _C7 = 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0, 1.0 / 720.0, 1.0 / 5040.0


@numba.njit(inline="always", error_model="numpy")
def expm1_near(t):  # pragma: no cover - compiled into the engine
    """``exp(t) - 1`` for ``|t| <= NEAR_SPREAD``: its Taylor polynomial of
    degree 7 in Horner form (no library call, so a loop of them vectorises).

    The first omitted term is below ``(1/32)^8 / 8! = 2.3e-17`` and the
    rounding is relative to ``|q| <= 1/31``: ``q`` is within 0.125 eps of
    ``expm1(t)`` in absolute terms, and ``e + e q`` is ``e exp(t)`` within
    about one unit in the last place (``tests/test_sim_engine.py`` measures
    both against libm).
    """
    return t * (1.0 + t * (0.5 + t * (_C3 + t * (_C4 + t * (_C5 + t * (_C6 + t * _C7))))))


def _step_runs(prm, dims, mech, w_r, job_f, job_i, f0, rows_re, rows_im, plain, trend,
               dist, noise, log_table, scratch, acc, crash_at, crash_peak):  # pragma: no cover
    """The engine (compiled; checked against the per-sample reference in the tests).

    Raw pointers, indexed by hand (row-major): numba then compiles no array
    machinery (with arrays and conditionals as min/max the compile took
    1.15 CPU-s, now 0.85-0.95). The scratch layout below is what
    :func:`.kernel.run_jobs` allocates.
    """
    n, kd, q1, n_exp, n_jobs, quantise = dims[0], dims[1], dims[2], dims[3], dims[4], dims[5]  # DIMS order
    a_pre, inv_lsb, ln_lsb, qmax, ki, c1 = prm[0], prm[1], prm[2], prm[3], prm[4], prm[5]
    ts, wlim, vsat, crash_limit, log_sp, v_set, lsb = prm[6], prm[7], prm[8], prm[9], prm[10], prm[11], prm[12]
    nf = n + kd + 2
    n_pad = -(-(n + q1) // MECH_COLUMN_BLOCK) * MECH_COLUMN_BLOCK
    # scratch layout: the state x (n) and the two commands the interval sees, the delay
    # line (kd + 2; [k] = w[i - k] once w[i] is in), out (n_pad: the new x, the nodes, padding),
    # the weighted nodes' currents (n_pad), the injection's next samples (SIG_CHUNK)
    x = 0
    delay = n + 2
    out = delay + kd + 2
    cur = out + n_pad
    sig_buf = cur + n_pad  # the injection, SIG_CHUNK samples ahead
    near = n_exp >= NEAR_MIN_NODES
    mid = n_exp // 2  # the node the others' currents are taken relative to
    em = 0.0
    for j in range(n_jobs):
        s = job_f[j * _N_JOB_F]
        amp = job_f[j * _N_JOB_F + 1]
        c_arg = job_f[j * _N_JOB_F + 2]
        ji = j * _N_JOB_I
        o = job_i[ji]
        n_total = job_i[ji + 1]
        is_r = job_i[ji + 2] != 0
        ramp = job_i[ji + 3]
        n_settle = job_i[ji + 4]
        nb = job_i[ji + 5]
        woff = job_i[ji + 6]
        boff = job_i[ji + 7]
        for r in range(n):
            scratch[x + r] = f0[j * nf + r]
        for r in range(kd + 2):
            scratch[delay + r] = f0[j * nf + n + r]
        v = v_set  # equilibrium: the pre-amplifier at its set-point output
        nv = 0.0  # noise share of v
        b = 0
        kb = 0
        sig_start = 0
        sig_end = 0
        for i in range(n_total):
            if i == sig_end:  # the injection of the next SIG_CHUNK samples (libm calls in a loop of their own)
                sig_start = i
                sig_end = min(n_total, i + SIG_CHUNK)
                for t in range(i, sig_end):
                    env = 1.0
                    if ramp > 1 and t < ramp:
                        env = 0.5 * (1.0 - math.cos(math.pi * t / ramp))
                    scratch[sig_buf + t - i] = amp * env * math.sin(c_arg * t)
            sig = scratch[sig_buf + i - sig_start]
            if is_r:
                sp = log_sp + sig
                u = 0.0
            else:
                sp = log_sp
                u = sig
            if quantise:
                code = np.rint(v * inv_lsb)
                code = code if code > 1.0 else 1.0  # clip to the A/D range (conditionals: no min/max overloads)
                code = code if code < qmax else qmax
                k_code = int(code)
                y = log_table[k_code]
                if y == 0.0:  # first use of this code (an entry that is 0 is computed each time: harmless)
                    y = math.log(code) + ln_lsb
                    log_table[k_code] = y
            else:
                y = v * inv_lsb
                y = math.log(y if y > 1.0 else 1.0) + ln_lsb
            err = sp - y
            w = err * c1
            w += s
            w *= ki
            w += u
            w = w if w > -wlim else -wlim
            w = w if w < wlim else wlim
            s = s + ts * err
            scratch[delay] = w
            # without delay (kd = 0) the command just made, not read back from memory: a wide load
            # of the slot just written cannot be forwarded from the store (a stall on this path)
            w_new = scratch[delay + kd] if kd > 0 else w
            w_old = scratch[delay + kd + 1]
            # out = [x, w_new, w_old] @ mech, 8 columns at a time summed in registers
            # (SIMD), each over the rows in order from 0.0: the lane engine's sums
            scratch[x + n] = w_new
            scratch[x + n + 1] = w_old
            for c0 in range(0, n_pad, 8):
                t0 = t1 = t2 = t3 = t4 = t5 = t6 = t7 = 0.0
                for r in range(n + 2):
                    xr = scratch[x + r]
                    m = r * n_pad + c0
                    t0 += xr * mech[m]
                    t1 += xr * mech[m + 1]
                    t2 += xr * mech[m + 2]
                    t3 += xr * mech[m + 3]
                    t4 += xr * mech[m + 4]
                    t5 += xr * mech[m + 5]
                    t6 += xr * mech[m + 6]
                    t7 += xr * mech[m + 7]
                scratch[out + c0] = t0
                scratch[out + c0 + 1] = t1
                scratch[out + c0 + 2] = t2
                scratch[out + c0 + 3] = t3
                scratch[out + c0 + 4] = t4
                scratch[out + c0 + 5] = t5
                scratch[out + c0 + 6] = t6
                scratch[out + c0 + 7] = t7
            for r in range(kd + 1, 0, -1):
                scratch[delay + r] = scratch[delay + r - 1]
            for r in range(n):
                scratch[x + r] = scratch[out + r]
            # the nodes' log currents ln(i/i_d): the run crashes at the first sample where
            # the largest exceeds the limit or one is not finite (compared as logs:
            # no exponential of the end-of-interval node, which weighs nothing)
            d = dist[o + i]
            log_peak = -np.inf
            bad = False
            for k in range(q1):
                lk = scratch[out + n + k] + d
                if lk != lk:
                    bad = True
                elif lk > log_peak:
                    log_peak = lk
            if bad or not (log_peak <= crash_limit):
                crash_at[j] = i
                crash_peak[j] = math.nan if bad else log_peak
                break
            # the weighted nodes' currents, then their sums in order. Within one interval
            # the nodes' log currents lie close together (Pyadkin's default campaign:
            # at most 0.016 from the middle node), so with many nodes the engine takes
            # exp(l_k) = e_m (1 + q(l_k - l_m)): one libm exp and a polynomial that
            # vectorises (see NEAR_MIN_NODES); else, or when they are spread wider, one
            # exp per node (in a loop of its own: little is live across the calls)
            spread = NEAR_SPREAD + 1.0
            if near:
                lm = scratch[out + n + mid] + d
                em = math.exp(lm)
                spread = 0.0
                for k in range(n_exp):
                    t = scratch[out + n + k] + d - lm
                    scratch[cur + k] = t
                    t = t if t > 0.0 else -t
                    spread = spread if spread > t else t
            if spread <= NEAR_SPREAD:
                for k in range(n_exp):
                    scratch[cur + k] = em + em * expm1_near(scratch[cur + k])
            else:
                for k in range(n_exp):
                    scratch[cur + k] = math.exp(scratch[out + n + k] + d)
            acc_v = 0.0
            cre = 0.0
            cim = 0.0
            for k in range(n_exp):
                a = scratch[cur + k]
                acc_v += a * w_r[k]
                cre += a * rows_re[j * q1 + k]
                cim += a * rows_im[j * q1 + k]
            if i >= n_settle:
                # window b, sample kb of its basis: counters instead of a division per sample
                if i == n_settle:
                    b = woff
                    kb = boff
                elif kb == boff + nb - 1:
                    b += 1
                    kb = boff
                else:
                    kb += 1
                pc = plain[2 * kb]
                ps = plain[2 * kb + 1]
                ab = b * N_LOCKIN_COLUMNS
                acc[ab] += y * pc
                acc[ab + 1] += y * ps
                acc[ab + 2] += w * trend[2 * kb]
                acc[ab + 3] += w * trend[2 * kb + 1]
                vr = (v if v > lsb else lsb) / v_set
                lv = math.log(vr)
                acc[ab + 4] += lv * pc
                acc[ab + 5] += lv * ps
                acc[ab + 6] += vr * pc
                acc[ab + 7] += vr * ps
                acc[ab + 8] += nv / v_set * pc
                acc[ab + 9] += nv / v_set * ps
                acc[ab + 10] += cre * pc
                acc[ab + 11] += cre * ps
                acc[ab + 12] += cim * pc
                acc[ab + 13] += cim * ps
            nv = a_pre * nv + noise[o + i]
            v_new = acc_v + a_pre * v + noise[o + i]
            v_new = v_new if v_new > -vsat else -vsat
            v = v_new if v_new < vsat else vsat


def compile_engine(*, cache: bool = False):
    """numba ``cfunc`` of :func:`_step_runs` (compiles: about a second);
    ``cache``: in numba's own cache too (when :mod:`stmid.native` cannot keep it).

    Compiled with LLVM's SLP vectoriser, which numba leaves off unless
    ``NUMBA_SLP_VECTORIZE`` is set: it turns the 8 column sums of the
    mechanics into vector operations, lane by lane the same multiplications
    and additions in the same order (no fast-math), so the same bits; Lyding
    87 -> 70 ns per sample, Pyadkin 93 -> 80, Omicron 75 -> 70. Switched on
    through the environment for this compile only (numba re-reads its whole
    configuration from the environment whenever that changed, so setting
    ``numba.core.config.SLP_VECTORIZE`` alone may be undone mid-compile).
    """
    from numba.core import config

    f64p, i64p = nt.CPointer(nt.float64), nt.CPointer(nt.int64)
    sig = nt.void(*[i64p if a in INT_ARGS else f64p for a in ARGS])
    before = os.environ.get(_SLP)
    os.environ[_SLP] = "1"
    config.reload_config()
    try:
        return numba.cfunc(sig, error_model="numpy", boundscheck=False, cache=cache)(_step_runs)
    finally:
        if before is None:
            os.environ.pop(_SLP, None)
        else:
            os.environ[_SLP] = before
        config.reload_config()
