"""Simulated swept-sine experiment: plan -> runs -> lock-in -> four FRFs (SPEC §6).

What the instrument does, point by point (once injecting at r, then at u):
switch the sine on (it fades in with a raised cosine over the first half of
the settling time), wait the settling time, then record ``averages`` windows
of whole periods each and demodulate ``y`` and ``w`` in every window
(lock-in over whole periods: the frequency is set so that a whole number of
periods spans a whole number of samples, within 1e-4 of the plan's
frequency, so the demodulation has no leakage). Each window gives a complex
ratio ``H_b``; the point's value is their mean, its variance the complex-value
variance of that mean, and its coherence ``|H|^2 / (|H|^2 + n var)`` from the
unbiased per-window noise power ``n var`` (the plain estimate
``|sum Y_b|^2 / (n sum |Y_b|^2)`` is biased towards 1 by ``(n-1)/n`` in
``1 - coherence`` with few averages); so Bendat-Piersol's rule
(:func:`stmid.frd.variance_from_coherence`) gives back ``var`` exactly.

Every point starts from the loop's equilibrium at its own place on the
experiment's timeline (drift included) with its own noise stream seeded by
``(seed, point)``: results do not depend on how the points are executed.
For speed the runs are stepped by the compiled engine of :mod:`.kernel`
(one thread: see there); the experiment's physical duration is the sum of the points'
durations, as on the instrument.
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError, TipCrash
from ..frd import FrequencyResponse
from ..units import TWO_PI
from .loop import StmLoop, zoh_response
from .plan import Band, SweepPlan

__all__ = ["Job", "build_jobs", "SweepResult", "run_sweep", "default_plan", "FREQ_RTOL", "experiment_time_s"]

#: Largest relative move of a plan frequency to fit whole periods in whole samples.
FREQ_RTOL = 1e-4
INJECTIONS = ("r", "u")
#: What the analyzer records: the controller's sequences, or the analog
#: D/A output and pre-amplifier output (see :meth:`StmLoop.linear_frfs`).
Record = Literal["analog", "digital"]


#: A point longer than the plan's nominal makespan (its work spread over
#: NOMINAL_LANES lanes, at least SPLIT_S seconds) is simulated as several runs,
#: each with its own settling, that together give its averages (statistically
#: the same windows; they run in parallel). See :func:`build_jobs`.
SPLIT_S = 0.25
NOMINAL_LANES = 256


@dataclass(frozen=True)
class Job:
    """One simulated run: averaging windows ``block0 .. block0 + blocks - 1``
    of one frequency point of one sweep (injection ``"r"`` or ``"u"``).

    ``t_start_s`` is the run's start on the experiment's timeline: the
    point's start plus ``block0`` windows, so that its windows sit where the
    instrument would record them.
    """

    index: int
    injection: str
    point: int
    band: int
    f_hz: float
    amplitude: float
    periods: int
    n_block: int
    n_settle: int
    block0: int
    blocks: int
    averages: int
    t_start_s: float

    @property
    def n_ramp(self) -> int:
        """Samples of the sine's raised-cosine fade-in: half the settling."""
        return self.n_settle // 2

    @property
    def n_total(self) -> int:
        return self.n_settle + self.blocks * self.n_block


@functools.lru_cache(maxsize=4096)
def _coherent(f_hz: float, fs_hz: float, periods: int) -> tuple[int, int]:
    """(P, N): ``P >= periods`` whole periods in ``N`` samples, ``P fs / N``
    within ``FREQ_RTOL`` of ``f_hz`` (best rational approximation). Cached:
    a command builds its plan's runs twice (:func:`default_plan` checks
    them), with exact fractions that cost 40 us a point."""
    x = f_hz / fs_hz
    d = max(2, int(math.ceil(periods / x)))
    while True:
        fr = Fraction(x).limit_denominator(d)
        if fr.numerator > 0 and abs(fr - Fraction(x)) <= FREQ_RTOL * x:
            break
        d *= 2
    p, n = fr.numerator, fr.denominator
    k = max(1, math.ceil(periods / p))
    return p * k, n * k


def build_jobs(plan: SweepPlan, fs_hz: float) -> list[Job]:
    """Frequency points of both sweeps, in instrument order (r sweep, then u).

    Raises
    ------
    InputError
        A frequency at or above Nyquist, or two points on the same frequency.
    """
    nyq = fs_hz / 2.0
    pts: list[tuple[float, int, int, Band, int, int]] = []
    for bi, band in enumerate(plan.bands):
        if band.f_stop_hz >= nyq:
            raise InputError(
                f"band {band.label or bi + 1}: f_stop_hz {band.f_stop_hz:g} Hz is at or above Nyquist "
                f"({nyq:g} Hz at fs = {fs_hz:g} Hz)",
                path=plan.source,
            )
        for k, f in enumerate(band.frequencies_hz()):
            p, n = _coherent(float(f), fs_hz, band.periods)
            pts.append((p * fs_hz / n, bi, k, band, p, n))
    pts.sort(key=lambda t: t[0])
    for a, b in zip(pts, pts[1:]):
        if b[0] <= a[0] * (1 + 1e-12):
            raise InputError(
                f"band {a[3].label} point {a[2] + 1} and band {b[3].label} point {b[2] + 1} both land on "
                f"{a[0]:.6g} Hz",
                path=plan.source,
                expected="distinct frequencies (fewer points or non-overlapping bands)",
            )
    a = plan.averages
    settles = [
        int(math.ceil(max(band.settle_periods * fs_hz / f, band.settle_min_s * fs_hz)))
        for f, _, _, band, _, _ in pts
    ]
    # Longest run worth simulating: the makespan of the whole work on
    # NOMINAL_LANES lanes, or the longest single window plus its settling.
    # Longer points are split into runs of at most that length (a plan
    # property: results do not depend on the lanes actually used).
    work = sum(st + a * n for st, (_, _, _, _, _, n) in zip(settles, pts))
    longest = max(
        max(work / NOMINAL_LANES, SPLIT_S * fs_hz),
        max(st + n for st, (_, _, _, _, _, n) in zip(settles, pts)),
    )
    jobs: list[Job] = []
    t = 0.0
    for inj in INJECTIONS:
        for ip, ((f, bi, k, band, p, n), settle) in enumerate(zip(pts, settles)):
            amp = band.amplitude_r if inj == "r" else band.amplitude_u
            whole = settle + a * n
            per_run = a if whole <= longest else max(1, int((longest - settle) // n))
            if math.ceil(a / per_run) * settle + a * n > 2 * whole:
                per_run = a  # settling again would more than double the work: keep it whole
            for b0 in range(0, a, per_run):
                nb = min(per_run, a - b0)
                jobs.append(Job(len(jobs), inj, ip, bi, f, amp, p, n, settle, b0, nb, a, t + b0 * n / fs_hz))
            t += (settle + a * n) / fs_hz
    return jobs


def experiment_time_s(jobs: list[Job], fs_hz: float) -> float:
    """Physical duration of the plan on the instrument (s): per point its
    settling once plus all its averaging windows back to back."""
    return sum((j.n_settle if j.block0 == 0 else 0) + j.blocks * j.n_block for j in jobs) / fs_hz


@dataclass(frozen=True)
class SweepResult:
    """Outcome of :func:`run_sweep`.

    Attributes
    ----------
    frfs
        ``{"r2y", "r2w", "u2y", "u2w"}`` -> :class:`~stmid.FrequencyResponse`
        (with ``variance`` and ``coherence``).
    simulated_time_s
        Physical duration of the experiment on the instrument (s).
    wall_time_s
        Wall-clock time of the simulation (s).
    samples
        Loop samples simulated for the experiment.
    averages
        Averages per point.
    record
        What was recorded (``"analog"`` or ``"digital"``).
    """

    frfs: dict[str, FrequencyResponse]
    simulated_time_s: float
    wall_time_s: float
    samples: int
    averages: int
    record: Record = "analog"
    jobs: tuple[Job, ...] = field(repr=False, default=())


def _job_disturbance(loop: StmLoop, job: Job, out: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
    """``k (d0 + h)`` (nepers) at the run's samples, and so its timeline
    (written into ``out``, of the run's length, if given)."""
    out = np.multiply(np.arange(job.n_total), loop.ts_s, out=out)
    out += job.t_start_s
    loop.disturbance_a(out, out=out)
    out *= loop.junction.k_per_a
    return out


def _job_noise(loop: StmLoop, job: Job, seed: int | None, out: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
    """Pre-amplifier noise (V) of the run, its own stream seeded by ``(seed, run)``
    (written into ``out``, of the run's length, if given)."""
    std = loop._engine["noise_std_v"]
    if out is None:
        out = np.empty(job.n_total)
    if std <= 0:
        out[:] = 0.0
        return out
    rng = np.random.default_rng(None if seed is None else [int(seed), job.index])
    rng.standard_normal(out=out)
    out *= std
    return out


def _jobs_w0(loop: StmLoop, jobs: list[Job]) -> NDArray[np.float64]:
    """Equilibrium command at each run's start (holds the gap against the drift so far)."""
    return loop.equilibrium_command_v(loop.disturbance_a(np.array([job.t_start_s for job in jobs])))


def _phasor_rows(loop: StmLoop, jobs: list[Job]) -> NDArray[np.complex128]:
    """(J, q + 1) weights turning a sample's node currents into the continuous
    lock-in's phasor over that sampling interval, per run (last node: the
    interval's end, weight 0)."""
    p = loop.path
    rows = np.zeros((len(jobs), p.sigma_s.size + 1), dtype=complex)
    arg = (-1j * TWO_PI * np.array([job.f_hz for job in jobs]))[:, None] * p.sigma_s
    rows[:, :-1] = p.weights_s / loop.ts_s * np.exp(arg)
    return rows


def _injection(loop: StmLoop, job: Job) -> NDArray[np.float64]:
    """The run's sine ``a env(i) sin(2 pi f Ts i)``, fading in with a raised
    cosine over the first half of the settling time."""
    n = job.n_total
    idx = np.arange(n)
    env = np.ones(n)
    ramp = job.n_ramp
    if ramp > 1:
        env[:ramp] = 0.5 * (1.0 - np.cos(np.pi * idx[:ramp] / ramp))
    return job.amplitude * env * np.sin(TWO_PI * job.f_hz * loop.ts_s * idx)


class _JobData:
    """Inputs and recordings of one run stepped sample by sample (the
    reference path, :mod:`.scalar`)."""

    def __init__(self, loop: StmLoop, job: Job, seed: int | None) -> None:
        n = job.n_total
        sig = _injection(loop, job)
        self.setpoint = loop.log_setpoint + (sig if job.injection == "r" else 0.0) + np.zeros(n)
        self.command = sig if job.injection == "u" else np.zeros(n)
        self.dist = _job_disturbance(loop, job)
        self.w0 = float(_jobs_w0(loop, [job])[0])
        self.noise = _job_noise(loop, job, seed)
        self.y = np.empty(n)
        self.w = np.empty(n)
        self.v = np.empty(n)
        self.cur = np.empty(n, dtype=complex)
        self.phasor_row = _phasor_rows(loop, [job])[0]


def _sine_fit_basis(arg: NDArray[np.float64], cos_sin: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None) -> NDArray[np.float64]:
    """(nb, 2) weights giving (Re, Im) of a window's phasor by least squares.

    The window's samples are fitted with ``c cos(arg) + s sin(arg) + o + d k``
    (IEEE Std 1057's sine fit at known frequency, plus a linear trend ``d``),
    and the phasor is ``c - j s``. Over whole periods the sine and the offset
    are orthogonal, so without a trend this is the plain lock-in
    ``(2/N) sum x exp(-j arg)``; the trend term keeps the slow ramp of ``w``
    that tracks the tip's drift out of the low-frequency points.
    ``cos_sin``: ``cos(arg)`` and ``sin(arg)`` if already computed.
    """
    n = arg.size
    k = (np.arange(n) - 0.5 * (n - 1)) / max(0.5 * n, 1.0)  # trend, scaled to [-1, 1]
    cos, sin = (np.cos(arg), np.sin(arg)) if cos_sin is None else cos_sin
    design = np.stack([cos, sin, np.ones_like(arg), k])  # (4, nb)
    rows = np.linalg.solve(design @ design.T, design)  # least-squares rows, (4, nb)
    return np.stack([rows[0], -rows[1]], axis=1)


def _bases(loop: StmLoop, job: Job) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(nb, 2) plain lock-in weights (Re, Im of ``(2/nb) exp(-j arg)``) and
    the trend-removing ones (:func:`_sine_fit_basis`) of the run's windows."""
    nb = job.n_block
    arg = TWO_PI * job.f_hz * loop.ts_s * (job.n_settle + np.arange(nb))
    cos, sin = np.cos(arg), np.sin(arg)
    plain = np.stack([cos, -sin], axis=1) * (2.0 / nb)
    return plain, _sine_fit_basis(arg, (cos, sin))


def _lockins(loop: StmLoop, job: Job, d: _JobData) -> NDArray[np.float64]:
    """(blocks, 14) window lock-ins of a recorded run, the columns of
    :mod:`.kernel` (which accumulates the same sums while stepping)."""
    n0, nb, a = job.n_settle, job.n_block, job.blocks
    sl = slice(n0, n0 + a * nb)
    plain, trend = _bases(loop, job)
    v_set = loop._engine["v_set"]
    v_rel = np.maximum(d.v, loop.adc.lsb_v) / v_set
    import scipy.signal  # the reference path only: the engine filters the noise as it steps

    noise_v = scipy.signal.lfilter([0.0, 1.0], [1.0, -loop._engine["a_pre"]], d.noise)
    cols = [
        (d.y, plain), (d.w, trend), (np.log(v_rel), plain), (v_rel, plain), (noise_v / v_set, plain),
        (d.cur.real, plain), (d.cur.imag, plain),
    ]
    return np.hstack([x[sl].reshape(a, nb) @ b for x, b in cols])


def _ratios(loop: StmLoop, job: Job, lk: NDArray[np.float64], record: Record) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Per-window ratios (Y_b / R, W_b / R) of a finished run, shape (blocks,)
    each, from its window lock-ins ``lk`` (:func:`_lockins`).

    Digital: lock-in of the sequences ``y[n]``, ``w[n]`` (A/D-quantised).
    Analog: the held command's continuous lock-in is ``z(jw)`` times the
    sequence's; the analog ``y`` is the log of the pre-amplifier output,
    which the analyzer sees before the A/D (no quantisation). Its component
    is taken as the lock-in of ``ln V[k]`` at the sampling instants, ``Y_d``,
    times the ratio of the continuous to the sampled lock-in of ``V``:
    ``Y = Y_d V_a / V_d``, with ``V_a = P0(jw)`` times the continuous
    lock-in of ``i(t)/i_d`` (Gauss nodes of every interval) plus the lock-in
    of the pre-amplifier noise's share of ``V`` (the analog output carries
    that noise; the loop's own filter, saturation aside). In the small-signal
    limit this is exactly ``V_a / V_set`` (``u2y/u2w = G``); for large
    signals it keeps the logarithm's nonlinearity and removes only the
    sampling's aliasing.

    The ``w`` lock-in also fits and removes a linear trend per window
    (:func:`_sine_fit_basis`): ``w`` carries the slow ramp that holds the gap
    against drift.
    """
    ref = -1j * job.amplitude  # phasor of amplitude * sin
    ph = lk[:, 0::2] + 1j * lk[:, 1::2]  # (blocks, 7): y, w, ln v, v, noise, cur.re, cur.im
    wb = ph[:, 1] / ref
    if record == "digital":
        return ph[:, 0] / ref, wb
    v_a = (lk[:, 10] - lk[:, 13]) + 1j * (lk[:, 11] + lk[:, 12])  # continuous lock-in of i/i_d
    if loop.preamp.pole_hz is not None:
        v_a = v_a / (1.0 + 1j * job.f_hz / loop.preamp.pole_hz)
    v_a = v_a + ph[:, 4]
    yb = ph[:, 2] / ref
    return yb * (v_a / ph[:, 3]), wb * complex(zoh_response(np.array([job.f_hz]), loop.ts_s)[0])


def _demodulate(loop: StmLoop, job: Job, d: _JobData, record: Record) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """:func:`_ratios` of a recorded run (the reference path)."""
    return _ratios(loop, job, _lockins(loop, job, d), record)


def _stats(hb: NDArray[np.complex128]) -> tuple[complex, float, float]:
    """Mean, variance of the mean and coherence of the windows' ratios (see
    the module docstring)."""
    a = hb.size
    m = hb.mean()
    var = float(np.sum(np.abs(hb - m) ** 2) / (a * (a - 1)))
    power = abs(m) ** 2
    coh = power / (power + a * var) if power > 0 else 0.0
    return complex(m), var, coh


def run_sweep(
    loop: StmLoop,
    plan: SweepPlan,
    *,
    seed: int | None = 0,
    batch_samples: int = 500_000,
    record: Record = "analog",
    progress: Callable[[float], None] | None = None,
) -> SweepResult:
    """Run the swept-sine experiment ``plan`` on ``loop``.

    Parameters
    ----------
    loop
        Simulated loop.
    plan
        Bands, amplitudes, periods, settling, averages.
    seed
        Seed of the noise (``None``: fresh entropy each run).
    batch_samples
        Samples simulated per batch of runs (memory and progress steps only;
        results do not change).
    record
        ``"analog"`` (default): the analyzer records the D/A output and the
        pre-amplifier output, so ``u2y/u2w = G`` and the campaign's hold is
        disabled; ``"digital"``: the controller's sequences, ``u2y/u2w = G_d``
        (``~ z G`` with aliasing), hold enabled. See
        :meth:`~.loop.StmLoop.linear_frfs`.
    progress
        Called with the fraction of work done (0..1) after each batch.

    Raises
    ------
    TipCrash
        If any point drives the gap below the floor: the earliest crash on
        the experiment's timeline is reported (when, which point, why) and no
        result is returned.
    InputError
        Invalid plan for this loop (see :func:`build_jobs`).
    """
    from .kernel import run_jobs

    if record not in ("analog", "digital"):
        raise InputError(f"record must be 'analog' or 'digital', got {record!r}")
    t_wall = time.perf_counter()
    jobs = build_jobs(plan, loop.fs_hz)
    f_unit = loop._engine["f_unit"]
    total_work = sum(j.n_total for j in jobs)
    crash: tuple[float, Job, float] | None = None
    results: dict[int, tuple[NDArray[np.complex128], NDArray[np.complex128]]] = {}
    done_work = 0
    if progress is not None:
        progress(0.0)  # before the first batch (which, on a new machine, also compiles the engine)
    basis_cache: dict[tuple[float, int, int], tuple[NDArray[np.float64], NDArray[np.float64]]] = {}
    # batches of similar length (longest first)
    order = sorted(jobs, key=lambda j: -j.n_total)
    # the batches' disturbance and noise, written in place (one allocation, no concatenation)
    buf_size = max(batch_samples, order[0].n_total) if order else 0
    dist_buf, noise_buf = np.empty(buf_size), np.empty(buf_size)
    k = 0
    while k < len(order):
        batch = [order[k]]
        size = order[k].n_total
        k += 1
        while k < len(order) and size + order[k].n_total <= batch_samples:
            batch.append(order[k])
            size += order[k].n_total
            k += 1
        bases = []
        for job in batch:  # the r and u sweeps and the runs of a split point share their windows
            key = (job.f_hz, job.n_settle, job.n_block)
            if key not in basis_cache:
                basis_cache[key] = _bases(loop, job)
            bases.append(basis_cache[key])
        w0 = _jobs_w0(loop, batch)
        runs = {
            "offsets": np.concatenate([[0], np.cumsum([job.n_total for job in batch])]),
            "f0": np.outer(w0, f_unit),
            "s0": w0 / loop.pi.ki,
            "is_r": np.array([job.injection == "r" for job in batch]),
            "amp": np.array([job.amplitude for job in batch]),
            "c_arg": np.array([TWO_PI * job.f_hz * loop.ts_s for job in batch]),
            "ramp": np.array([job.n_ramp for job in batch]),
            "n_settle": np.array([job.n_settle for job in batch]),
            "nb": np.array([job.n_block for job in batch]),
            "woff": np.concatenate([[0], np.cumsum([job.blocks for job in batch])]),
            "boff": np.concatenate([[0], np.cumsum([job.n_block for job in batch])]),
            "plain": np.concatenate([b[0] for b in bases]),
            "trend": np.concatenate([b[1] for b in bases]),
            "rows": _phasor_rows(loop, batch),
        }
        dist, noise = dist_buf[:size], noise_buf[:size]
        for job, o0, o1 in zip(batch, runs["offsets"], runs["offsets"][1:]):
            _job_disturbance(loop, job, out=dist[o0:o1])
            _job_noise(loop, job, seed, out=noise[o0:o1])
        out = run_jobs(loop, runs=runs, dist=dist, noise=noise)
        for b, job in enumerate(batch):
            at = int(out["crash_at"][b])
            if at >= 0:
                t_crash = job.t_start_s + at * loop.ts_s
                if crash is None or t_crash < crash[0]:
                    crash = (t_crash, job, float(out["crash_peak"][b]))
                continue
            lk = out["lockins"][runs["woff"][b]:runs["woff"][b + 1]]
            results[job.index] = _ratios(loop, job, lk, record)
        done_work += size
        if progress is not None and crash is None:  # a crashed campaign is not drawn as finished
            progress(min(1.0, done_work / total_work))
    if crash is not None:
        raise _crash_error(loop, plan, *crash)
    frfs = _assemble(jobs, results)
    sim_time = experiment_time_s(jobs, loop.fs_hz)
    return SweepResult(frfs, sim_time, time.perf_counter() - t_wall, total_work, plan.averages, record, tuple(jobs))


def _crash_error(loop: StmLoop, plan: SweepPlan, t_s: float, job: Job, peak: float) -> TipCrash:
    band = plan.bands[job.band]
    label = band.label or f"#{job.band + 1}"  # an unlabelled band read "band , ..."
    unit = "Np" if job.injection == "r" else "V"
    gap = float(loop.gap_a(peak)) if math.isfinite(peak) else float("-inf")
    return TipCrash(
        t_s=t_s,
        gap_a=gap,
        floor_a=loop.junction.crash_gap_a,
        where=f"{job.injection} sweep, {job.f_hz:.6g} Hz, band {label}, "
        f"{job.amplitude:g} {unit} injection, {t_s - job.t_start_s:.4g} s into the point",
        why=f"the injection is too large for this band: lower amplitude_{job.injection} of band {label}",
    )


def _assemble(jobs: list[Job], results: dict[int, tuple[NDArray[np.complex128], NDArray[np.complex128]]]) -> dict[str, FrequencyResponse]:
    frfs = {}
    for inj in INJECTIONS:
        points: dict[int, list[Job]] = {}
        for j in jobs:
            if j.injection == inj:
                points.setdefault(j.point, []).append(j)
        sel = [sorted(points[p], key=lambda j: j.block0) for p in sorted(points)]
        f = np.array([runs[0].f_hz for runs in sel])
        for k, out in ((0, "y"), (1, "w")):
            stats = [_stats(np.concatenate([results[j.index][k] for j in runs])) for runs in sel]
            name = f"{inj}2{out}"
            frfs[name] = FrequencyResponse(
                f,
                np.array([s[0] for s in stats]),
                variance=np.array([s[1] for s in stats]),
                coherence=np.array([s[2] for s in stats]),
                name=name,
                meta={"source": "stmid simulate", "averages": sel[0][0].averages},
            )
    return frfs


# ---------------------------------------------------------------- default plan
def _round_down_125(x: float) -> float:
    e = math.floor(math.log10(x))
    for m in (5, 2, 1):
        if m * 10.0**e <= x * (1 + 1e-12):
            return float(f"{m}e{e}")
    return float(f"5e{e - 1}")


def default_plan(
    loop: StmLoop,
    *,
    f_min_hz: float = 10.0,
    f_max_hz: float | None = None,
    gap_excursion_np: float = 0.1,
    averages: int = 8,
    density: float = 1.0,
) -> SweepPlan:
    """A sensible swept-sine plan for ``loop`` designed from its model.

    * log-spaced broad bands from ``f_min_hz`` to ``f_max_hz`` (default
      0.4 fs = 20 kHz), half a decade wide up to 10 kHz, so that the
      amplitudes follow the loop's rejection and the plant's roll-off;
    * a narrow linear band of 9 points across every lightly damped pole or
      zero pair (``|zeta| < 0.05``), width +-4 zeta, so that the peaks are
      sampled;
    * injection amplitudes per band such that the predicted excursion of
      ``ln i`` (the gap in nepers) stays below ``gap_excursion_np`` (0.1 Np =
      0.05 Å at 4 eV: linear within about 0.2 %), counting the command at the
      injected frequency and its hold images at ``f + k fs`` (|k| <= 4), which
      a mechanical model with direct feed-through (Lyding) passes to the
      gap; rounded down to 1-2-5 steps; r amplitudes at most 1 Np;
    * settling of at least 8 decay times of the slowest closed-loop mode in
      or near (+-10 %) each band (at least 20 ms); the sine fades in over
      the first half of it.

    ``density`` scales the broad bands' points per decade (12 below 100 Hz,
    20 up to 1 kHz, 40 above, at ``density = 1``).
    """
    model = loop.model
    fs = loop.fs_hz
    feats = [p.hz for p in model.pole_pairs] + [p.hz for p in model.zero_pairs]
    feats += [abs(f) for f in model.real_poles_hz + model.real_zeros_hz]
    if f_max_hz is None:
        f_max_hz = 0.4 * fs
    if not (0 < f_min_hz < f_max_hz < fs / 2):
        raise InputError(f"default plan needs 0 < f_min_hz < f_max_hz < Nyquist, got {f_min_hz:g}, {f_max_hz:g}")
    edges = [f_min_hz]
    for e in (10.0**1.5, 100.0, 10.0**2.5, 1000.0, 10.0**3.5, 10.0**4):
        if f_min_hz < e < f_max_hz:
            edges.append(e)
    edges.append(f_max_hz)
    # decay times of the closed loop's modes (linearised, sampled-data)
    lam = loop.closed_loop_poles()
    lam = lam[(np.abs(lam) > 0) & (np.abs(lam) < 1)]
    mode_f = np.abs(np.angle(lam)) * fs / TWO_PI
    mode_tau = -loop.ts_s / np.log(np.abs(lam))

    def settle_for(lo: float, hi: float) -> float:
        near = (mode_f >= 0.9 * lo) & (mode_f <= 1.1 * hi)
        return float(max(0.02, 8.0 * mode_tau[near].max())) if near.any() else 0.02

    specs = []
    for i, (lo, hi) in enumerate(zip(edges, edges[1:])):
        # (periods per average, settling periods, points per decade) by decade
        periods, settle, per_decade = (4, 3.0, 12) if lo < 99 else (10, 5.0, 20) if lo < 999 else (20, 10.0, 40)
        n = max(4, int(round(density * per_decade * math.log10(hi / lo))))
        # bands after the first start one log step above the shared edge
        start = lo if i == 0 else lo * (hi / lo) ** (1.0 / n)
        specs.append(dict(f_start_hz=start, f_stop_hz=hi, points=n, spacing="log", periods=periods,
                          settle_periods=settle, settle_min_s=settle_for(start, hi), label=f"broad{i + 1}"))
    pairs = [(p, "pole") for p in model.pole_pairs] + [(p, "zero") for p in model.zero_pairs]
    for p, kind in sorted(pairs, key=lambda t: t[0].hz):
        z = abs(p.damping)
        if not (0 < z < 0.05) or p.hz * (1 + 4 * z) >= f_max_hz or p.hz * (1 - 4 * z) <= f_min_hz:
            continue
        lo, hi = p.hz * (1 - 4 * z), p.hz * (1 + 4 * z)
        specs.append(dict(f_start_hz=lo, f_stop_hz=hi, points=9, spacing="lin", periods=20, settle_periods=10.0,
                          settle_min_s=settle_for(lo, hi), label=f"{kind}{p.hz:.0f}Hz"))
    bands = []
    k_j = loop.junction.k_per_a
    for spec in specs:
        f = Band(amplitude_r=1.0, amplitude_u=1.0, **spec).frequencies_hz()
        fr = loop.linear_frfs(f, record="digital")
        # gap excursion (nepers) per unit command: the held command's images at
        # f + k fs reach the junction through the mechanics too
        images = sum(
            np.abs(loop.mechanics.ss.frequency_response(np.abs(f + kk * fs)) * zoh_response(np.abs(f + kk * fs), loop.ts_s))
            for kk in range(-4, 5)
        ) * k_j
        x_r = np.max(np.abs(fr["r2w"]) * images)
        x_u = np.max(np.abs(fr["u2w"]) * images)
        a_r = min(1.0, _round_down_125(gap_excursion_np / x_r))
        a_u = _round_down_125(gap_excursion_np / x_u)
        bands.append(Band(amplitude_r=a_r, amplitude_u=a_u, **spec))
    name = f"default for {model.name or 'model'}"
    last: InputError | None = None
    # a narrow band's point can land on a broad one's (shift the broad grids by
    # one point) or on another narrow band's where two pairs' bands overlap
    # (a pole and a zero 6 % apart: merge those narrow bands, then shift again)
    for candidate in (bands, _merge_overlapping_narrow(bands)):
        for _ in range(20):
            plan = SweepPlan(tuple(candidate), averages, name=name)
            try:
                build_jobs(plan, fs)
                return plan
            except InputError as exc:
                last = exc
                candidate = [Band(**{**b.__dict__, "points": b.points + 1}) if b.label.startswith("broad") else b
                             for b in candidate]
    raise InputError(
        f"could not build a default plan without coinciding points ({last.message if last else ''})",
        expected="a plan file (--plan; stmid simulate --print-plan prints the default to start from)",
    )


def _merge_overlapping_narrow(bands: list[Band]) -> list[Band]:
    """``bands`` with every run of overlapping narrow (``lin``) bands merged
    into one over their union: as many points as they had together, the
    smaller amplitudes, the longer windows and settling; broad bands unchanged."""
    broad = [b for b in bands if b.spacing != "lin"]
    merged: list[Band] = []
    for b in sorted((b for b in bands if b.spacing == "lin"), key=lambda b: b.f_start_hz):
        a = merged[-1] if merged else None
        if a is None or b.f_start_hz > a.f_stop_hz:
            merged.append(b)
            continue
        merged[-1] = Band(
            f_start_hz=a.f_start_hz, f_stop_hz=max(a.f_stop_hz, b.f_stop_hz), points=a.points + b.points,
            amplitude_r=min(a.amplitude_r, b.amplitude_r), amplitude_u=min(a.amplitude_u, b.amplitude_u),
            spacing="lin", periods=max(a.periods, b.periods), settle_periods=max(a.settle_periods, b.settle_periods),
            settle_min_s=max(a.settle_min_s, b.settle_min_s), label=f"{a.label}+{b.label}",
        )
    return broad + merged
