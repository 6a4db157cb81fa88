"""Self-tuning PI (seed §4.5, eq. 4.16) and a varying barrier height in the simulated loop.

The loop of :mod:`.loop` is stepped by :func:`run_tuned_block`, which is
:func:`.loop.run_block` with three additions, all per sample and per lane:

* **Varying LBH.** The junction's decay constant ``k = 1.025 sqrt(phi)`` may
  change every sample: ``k_ratio = k / k_nom`` scales the log-current ratio
  ``ln(i / i_d) = k (d0 + h + d_tp)`` (eq. 3.1 about the set-point gap), so the
  plant DC gain ``C`` scales with ``sqrt(phi)`` (eq. 3.16). The caller passes
  ``disturbance_log = k (d0 + h)`` with the same ``k``. The LBH changes the
  slope of ``ln i`` about the set-point gap, not the current at that gap
  (the junction's ``sigma`` is the one that puts ``i_d`` at ``delta_set``, as
  in :class:`.junction.Junction`), so an LBH step by itself moves the tip only
  through the loop's transient.
* **The C~ estimate.** Band-pass + Lyapunov trackers (:class:`stmid.lbh.lanes.LaneTracker`)
  run on ``y`` and ``w`` every sample; ``C~ = RY / RW`` (eq. 4.14).
* **The self-tuning law (4.16).** Both PI gains are multiplied by
  ``g = sat(C~_d / C~)`` (saturation ``[factor_min, factor_max]``). The factor
  scales the integrator's *input increment*, not its accumulated state::

      w[n]   = ki (s[n] + g[n] c1 e[n]) + u[n]        c1 = Ts/2 + 1/wc
      s[n+1] = s[n] + g[n] Ts e[n]

  so the integrator state ``ki s`` (the tip position command) is continuous
  when ``g`` changes: a step of ``g`` from ``g0`` to ``g1`` at sample ``n``
  moves ``w[n]`` only by the proportional part ``(g1 - g0) ki c1 e[n]``.
  ``g[n]`` uses the estimate after sample ``n - 1`` (causal). For the first
  ``hold_s`` of a run the factor is held at 1 while the trackers converge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..lbh.lanes import LaneTracker
from .loop import LaneState, StmLoop, _Stepper

__all__ = [
    "Dither",
    "LaneTuner",
    "OnCrash",
    "SelfTuning",
    "TunedBlock",
    "TunedRecording",
    "ctilde_truth",
    "dither_amplitude",
    "rail_log_v",
    "run_tuned",
    "run_tuned_block",
]

from .junction import _positive as _finite_positive

#: Relative tolerance (of ``1 + |rail|``) within which ``y`` counts as at the rail: the
#: round-off of a clipped value, far below the pre-amplifier noise.
_RAIL_RTOL = 1e-9


@dataclass(frozen=True)
class Dither:
    """Set-point dither ``r = r0 sin(2 pi hz t)`` for the C~ estimate (Table 4.1 defaults).

    Parameters
    ----------
    hz
        Dither frequency Omega (Hz); 4 kHz in Table 4.1.
    amplitude_nepers
        ``r0`` (nepers of the log set-point); ``None`` picks the amplitude
        that gives ``snr_db`` (see :func:`dither_amplitude`).
    snr_db
        Signal-to-noise ratio of the dither in ``y`` (Table 4.1: 10 dB).
    """

    hz: float = 4000.0
    amplitude_nepers: float | None = None
    snr_db: float = 10.0

    def __post_init__(self) -> None:
        _finite_positive("dither frequency (Hz)", self.hz)
        if self.amplitude_nepers is not None:
            _finite_positive("dither amplitude (nepers)", self.amplitude_nepers)
        if not math.isfinite(self.snr_db):
            raise InputError(f"dither SNR must be finite (dB), got {self.snr_db!r}")


@dataclass(frozen=True)
class SelfTuning:
    """Settings of the C~ estimators and the self-tuning law (4.16).

    Parameters
    ----------
    enabled
        Scale the PI gains by ``sat(C~_d / C~)``; with ``False`` C~ is still
        estimated (for the LBH image) but the gains stay fixed.
    ctilde_d
        Desired ``C~_d`` (1/V); ``None``: ``|G_d(j Omega)|`` of the loop at its
        junction's LBH (:func:`ctilde_truth`), so ``g = 1`` there.
    factor_min, factor_max
        Saturation of the factor (``0 < factor_min < factor_max``).
    gamma
        Lyapunov adaptive gain (1/s). Default 300 (tracker time constant
        ``2 / gamma`` = 6.7 ms, 0.4 nm at 60 nm/s), inside the seed's range
        30-1000: with 1000 (seed §4.6.3 at 1 kHz) and Table 4.1's 10 dB SNR the
        factor's noise, fed back through the gains, biased C~ upwards by ~20 %
        on a 2.25x LBH patch in our scans.
    bandpass_width_hz
        Band-pass width (Hz); Table 4.1's LBH estimation bandwidth, 400 Hz.
    hold_s
        Time (s) at the start of a run during which the factor is held at 1.
    """

    enabled: bool = True
    ctilde_d: float | None = None
    factor_min: float = 0.25
    factor_max: float = 4.0
    gamma: float = 300.0
    bandpass_width_hz: float = 400.0
    hold_s: float = 0.02

    def __post_init__(self) -> None:
        lo = _finite_positive("self-tuning factor_min", self.factor_min)
        hi = _finite_positive("self-tuning factor_max", self.factor_max)
        if not lo < hi:
            raise InputError(
                f"self-tuning saturation limits are inverted: factor_min {lo:g} >= factor_max {hi:g}",
                expected="0 < factor_min < factor_max",
            )
        if self.ctilde_d is not None:
            _finite_positive("C~_d", self.ctilde_d)
        _finite_positive("gamma", self.gamma)
        _finite_positive("band-pass width (Hz)", self.bandpass_width_hz)
        if not (math.isfinite(self.hold_s) and self.hold_s >= 0):
            raise InputError(f"hold_s must be finite and >= 0, got {self.hold_s!r}")


def ctilde_truth(loop: StmLoop, dither_hz: float) -> float:
    """``|G_d(exp(j Omega Ts))|`` (1/V): the C~ that RY/RW of the sequences converges to."""
    return float(abs(loop.plant_discrete_response(np.array([float(dither_hz)]))[0]))


def rail_log_v(loop: StmLoop) -> float:
    """``y`` (ln V) of a saturated reading: the pre-amplifier's limit as the ADC codes it."""
    lsb = loop.adc.lsb_v
    code = min(loop.adc.max_code, round(loop.preamp.saturation_v / lsb)) if loop.adc.bits is not None \
        else loop.preamp.saturation_v / lsb
    return float(math.log(code) + math.log(lsb))


#: Largest dither on the log set-point (nepers): the default swept-sine plan's
#: cap on r amplitudes; beyond it the junction's exponential is far from linear.
MAX_DITHER_NEPERS = 1.0


def dither_amplitude(loop: StmLoop, dither: Dither, *, width_hz: float) -> float:
    """``r0`` (nepers) giving ``dither.snr_db`` in ``y`` (or ``dither.amplitude_nepers``).

    SNR here is the power of the dither's Omega-component in ``y``,
    ``(|T_d| r0)^2 / 2`` with ``T_d = K_d G_d / (1 + K_d G_d)``, over the power of
    the pre-amplifier noise in ``y`` at the output of the band-pass (``width_hz``
    wide around Omega; a 2nd-order Butterworth band-pass passes white noise over
    ``pi/2`` times its -3 dB width), from the linearised loop.
    """
    if dither.amplitude_nepers is not None:
        return _checked_dither(float(dither.amplitude_nepers), "")
    f = np.array([dither.hz])
    g = loop.plant_discrete_response(f)[0]
    k = loop.pi.response(f)[0]
    s = 1.0 / (1.0 + k * g)
    t = k * g * s
    e = loop._engine
    zinv = np.exp(-2j * math.pi * dither.hz / loop.fs_hz)
    pre = abs(1.0 / (1.0 - e["a_pre"] * zinv))
    sigma = e["noise_std_v"] / e["v_set"] * pre * abs(s)
    noise_power = 2.0 * (math.pi / 2.0) * width_hz / loop.fs_hz * sigma**2
    if noise_power == 0.0:
        raise InputError("the loop has no noise: give the dither amplitude instead of an SNR")
    r0 = float(math.sqrt(2.0 * 10.0 ** (dither.snr_db / 10.0) * noise_power) / abs(t))
    return _checked_dither(r0, f"an SNR of {dither.snr_db:g} dB in y needs ")


def _checked_dither(r0: float, why: str) -> float:
    """``r0``, refused above :data:`MAX_DITHER_NEPERS` (a 100 dB SNR asked for
    530 Np and crashed the tip, with a message blaming the loop)."""
    if not r0 <= MAX_DITHER_NEPERS:
        raise InputError(
            f"{why}a dither of {r0:.3g} Np on the log set-point, beyond the junction's linear range",
            expected=f"at most {MAX_DITHER_NEPERS:g} Np (a smaller --snr-db or dither amplitude)",
        )
    return r0


class LaneTuner:
    """Causal C~ estimate and gain factor for ``n_lanes`` lanes (state of :func:`run_tuned_block`).

    Parameters
    ----------
    settings
        :class:`SelfTuning`.
    n_lanes
        Number of lanes.
    fs_hz, dither_hz
        Sampling and dither frequencies (Hz).
    ctilde_d
        Desired C~ (1/V), already resolved from ``settings``.
    rail_y
        ``y`` (ln V) at the pre-amplifier/ADC limit (:func:`rail_log_v`); while
        a lane's ``y`` is there the sample carries no Omega-component (the top
        is clipped flat), so that lane's trackers skip their update and C~ and
        the factor hold their last values. ``None``: never hold.
    """

    def __init__(self, settings: SelfTuning, *, n_lanes: int, fs_hz: float, dither_hz: float, ctilde_d: float,
                 rail_y: float | None = None) -> None:
        self.settings = settings
        self.rail_y = None if rail_y is None else float(rail_y)
        self.ctilde_d = _finite_positive("C~_d", ctilde_d)
        self.n_lanes = int(n_lanes)
        self.tracker = LaneTracker(
            n_lanes=2 * self.n_lanes, fs_hz=fs_hz, dither_hz=dither_hz,
            gamma=settings.gamma, bandpass_width_hz=settings.bandpass_width_hz,
        )
        self.hold_n = int(round(settings.hold_s * fs_hz))
        self.n = 0
        self.ctilde = np.full(self.n_lanes, np.nan)
        self.factor = np.ones(self.n_lanes)

    def update(self, y: NDArray[np.float64], w: NDArray[np.float64]) -> None:
        """Feed sample ``n``'s ``y`` and ``w`` (L,); sets C~ and the factor for sample ``n + 1``.

        Lanes whose ``y`` is at the rail keep their trackers' state (both RY and
        RW, so C~ = RY / RW and the factor are unchanged).
        """
        hold = None
        if self.rail_y is not None:
            at = y >= self.rail_y - _RAIL_RTOL * (1.0 + abs(self.rail_y))
            if at.any():
                hold = np.concatenate([at, at])
        amp = self.tracker.step(np.concatenate([y, w]), hold)
        ry, rw = amp[: self.n_lanes], amp[self.n_lanes:]
        with np.errstate(divide="ignore", invalid="ignore"):
            c = ry / rw
        self.ctilde = c
        self.n += 1
        st = self.settings
        if st.enabled and self.n >= self.hold_n:
            with np.errstate(divide="ignore", invalid="ignore"):
                g = self.ctilde_d / c
            g = np.where(np.isfinite(g), g, st.factor_max)
            self.factor = np.clip(g, st.factor_min, st.factor_max)


@dataclass(frozen=True)
class TunedBlock:
    """Signals of a :func:`run_tuned_block` call, each (C, L): ``y`` (ln V),
    ``w`` (V), ``ctilde`` (1/V, after each sample), ``factor`` (the gain factor
    used at each sample) and ``gap_min_a`` (smallest gap over each interval, Å)."""

    y: NDArray[np.float64]
    w: NDArray[np.float64]
    ctilde: NDArray[np.float64]
    factor: NDArray[np.float64]
    gap_min_a: NDArray[np.float64]


def run_tuned_block(
    loop: StmLoop,
    st: LaneState,
    *,
    setpoint: NDArray[np.float64],
    command: NDArray[np.float64],
    disturbance_log: NDArray[np.float64],
    k_ratio: NDArray[np.float64] | None,
    noise_v: NDArray[np.float64],
    tuner: LaneTuner | None = None,
    factor: NDArray[np.float64] | None = None,
) -> TunedBlock:
    """Advance ``L`` lanes by ``C`` samples in place, with varying LBH and self-tuning.

    Parameters
    ----------
    loop, st
        The loop and its lane state (:meth:`StmLoop.new_lanes`), updated in place.
    setpoint
        (C, L) log set-point ``ln(R i_d) + r[n]`` (nepers).
    command
        (C, L) command injection ``u[n]`` (V).
    disturbance_log
        (C, L) ``k[n] (d0 + h)`` (nepers) with the same ``k`` as ``k_ratio``.
    k_ratio
        (C, L) ``k[n] / k_nom = sqrt(phi[n] / phi_junction)``; ``None`` for 1.
    noise_v
        (C, L) pre-amplifier noise added to ``V[n+1]`` (V).
    tuner
        C~ estimator and gain factor (state carried across calls); ``None``:
        no estimate (``ctilde`` NaN) and factor 1.
    factor
        (C, L) gain factor to use instead of the tuner's (tests and replays);
        the tuner, if any, still estimates C~.

    Returns
    -------
    TunedBlock
    """
    step = _Stepper(loop)
    n_steps, n_lanes = setpoint.shape
    ts = step.ts
    y_out = np.empty((n_steps, n_lanes))
    w_out = np.empty((n_steps, n_lanes))
    c_out = np.full((n_steps, n_lanes), np.nan)
    g_out = np.empty((n_steps, n_lanes))
    peak = np.empty((n_steps, n_lanes))
    ones = np.ones(n_lanes)
    f, s, v = st.f, st.s, st.v
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        for i in range(n_steps):
            y = step.measure(v)
            err = setpoint[i] - y
            if factor is not None:
                g = factor[i]
            elif tuner is not None:
                g = tuner.factor
            else:
                g = ones
            ge = err * g
            w = step.command(ge, s, command[i])
            s = s + ts * ge
            f, arg, v = step.advance(f, w, v, disturbance_log[i], noise_v[i],
                                     None if k_ratio is None else k_ratio[i])
            peak[i] = arg.max(axis=1)
            y_out[i] = y
            w_out[i] = w
            g_out[i] = g
            if tuner is not None:
                tuner.update(y, w)
                c_out[i] = tuner.ctilde
    st.f, st.s, st.v = f, s, v
    k = loop.junction.k_per_a * (1.0 if k_ratio is None else k_ratio)
    with np.errstate(divide="ignore", invalid="ignore"):
        gap = loop.junction.gap_setpoint_a - np.log(peak) / k
    gap = np.where(np.isnan(gap), -np.inf, gap)
    return TunedBlock(y_out, w_out, c_out, g_out, gap)


@dataclass(frozen=True)
class TunedRecording:
    """Result of :func:`run_tuned`: ``t_s`` (N,) and (N, L) arrays ``y`` (ln V),
    ``w`` (V), ``ctilde`` (1/V), ``factor`` and ``gap_min_a`` (Å); ``crash_index``
    (L,) is the first sample whose gap fell below the crash floor (-1: none).
    With ``on_crash="record"`` a crashed lane's samples from its crash on are NaN."""

    t_s: NDArray[np.float64]
    y: NDArray[np.float64]
    w: NDArray[np.float64]
    ctilde: NDArray[np.float64]
    factor: NDArray[np.float64]
    gap_min_a: NDArray[np.float64]
    crash_index: NDArray[np.intp]


#: What :func:`run_tuned` does at a tip crash.
OnCrash = Literal["raise", "record"]


def _lanes(x: NDArray[np.float64] | None, n: int, lanes: int, fill: float) -> NDArray[np.float64]:
    if x is None:
        return np.full((n, lanes), fill)
    a = np.asarray(x, dtype=float)
    return np.broadcast_to(a.reshape(n, -1), (n, lanes))


def run_tuned(
    loop: StmLoop,
    *,
    n_steps: int,
    n_lanes: int = 1,
    r: NDArray[np.float64] | None = None,
    u: NDArray[np.float64] | None = None,
    disturbance_a: NDArray[np.float64] | None = None,
    phi_ev: NDArray[np.float64] | None = None,
    tuning: SelfTuning | None = None,
    dither_hz: float | None = None,
    factor: NDArray[np.float64] | None = None,
    seed: int | None = 0,
    chunk: int = 2048,
    on_crash: OnCrash = "raise",
) -> TunedRecording:
    """Run ``n_lanes`` lanes from equilibrium with varying LBH and (optionally) self-tuning.

    Parameters
    ----------
    loop
        The loop (its junction's ``phi_ev`` is the reference of ``k_ratio``).
    n_steps, n_lanes
        Samples and lanes.
    r, u
        Set-point (nepers) and command (V) injections, (N,) or (N, L); default 0.
    disturbance_a
        ``d0 + h`` (Å), (N,) or (N, L); default the loop's drift and
        corrugation (:meth:`StmLoop.disturbance_a`). Each lane starts at the
        equilibrium command for its first sample.
    phi_ev
        LBH (eV), (N,) or (N, L); default the junction's.
    tuning
        Estimator and self-tuning settings; ``None``: no estimate, fixed gains.
    dither_hz
        Frequency tracked by the estimators (Hz); needed with ``tuning``.
    factor
        (N,) or (N, L) gain factor imposed instead of the self-tuning law.
    seed
        Seed of the pre-amplifier noise.
    chunk
        Samples per block (memory only).
    on_crash
        ``"raise"``: :class:`TipCrash` at the first gap below the floor;
        ``"record"``: mark the lane (``crash_index``) and NaN its later samples.
    """
    from .crash import TipCrash

    if on_crash not in ("raise", "record"):
        raise InputError(f"on_crash must be 'raise' or 'record', got {on_crash!r}")
    n, lanes = int(n_steps), int(n_lanes)
    if n < 1 or lanes < 1:
        raise InputError(f"need n_steps >= 1 and n_lanes >= 1, got {n_steps}, {n_lanes}")
    t = np.arange(n) * loop.ts_s
    rr = _lanes(r, n, lanes, 0.0)
    uu = _lanes(u, n, lanes, 0.0)
    dist = _lanes(loop.disturbance_a(t) if disturbance_a is None else disturbance_a, n, lanes, 0.0)
    phi_ref = loop.junction.phi_ev
    if phi_ev is None:
        kr = None
    else:
        phi = _lanes(phi_ev, n, lanes, phi_ref)
        if not np.all(np.isfinite(phi) & (phi > 0)):
            raise InputError("the LBH phi_ev must be finite and > 0 eV everywhere")
        kr = np.sqrt(phi / phi_ref)
    gg = None if factor is None else _lanes(factor, n, lanes, 1.0)
    tuner = None
    if tuning is not None:
        if dither_hz is None:
            raise InputError("the C~ estimators need the dither frequency")
        cd = tuning.ctilde_d if tuning.ctilde_d is not None else ctilde_truth(loop, dither_hz)
        tuner = LaneTuner(tuning, n_lanes=lanes, fs_hz=loop.fs_hz, dither_hz=dither_hz, ctilde_d=cd,
                          rail_y=rail_log_v(loop))
    st = loop.new_lanes(loop.equilibrium_command_v(dist[0]))
    rng = np.random.default_rng(seed)
    std = loop._engine["noise_std_v"]
    k_nom = loop.junction.k_per_a
    floor = loop.junction.crash_gap_a
    outs = {k: np.empty((n, lanes)) for k in ("y", "w", "ctilde", "factor", "gap_min_a")}
    crash = np.full(lanes, -1, dtype=np.intp)
    for i0 in range(0, n, chunk):
        i1 = min(n, i0 + chunk)
        c = i1 - i0
        noise = rng.standard_normal((c, lanes)) * std if std > 0 else np.zeros((c, lanes))
        krc = None if kr is None else kr[i0:i1]
        klog = k_nom * (1.0 if krc is None else krc)
        blk = run_tuned_block(
            loop, st,
            setpoint=loop.log_setpoint + rr[i0:i1],
            command=uu[i0:i1],
            disturbance_log=klog * dist[i0:i1],
            k_ratio=krc,
            noise_v=noise,
            tuner=tuner,
            factor=None if gg is None else gg[i0:i1],
        )
        for k in outs:
            outs[k][i0:i1] = getattr(blk, k)
        bad = ~(blk.gap_min_a >= floor)
        if bad.any():
            fresh = bad.any(axis=0) & (crash < 0)
            if fresh.any() and on_crash == "raise":
                step, lane = np.unravel_index(int(np.argmax(bad)), bad.shape)
                raise TipCrash(
                    t_s=float(t[i0 + step]),
                    gap_a=float(blk.gap_min_a[step, lane]),
                    floor_a=floor,
                    where=f"lane {lane}, sample {i0 + step}",
                    why="the loop rang or a barrier-height change drove the tip into the sample",
                )
            for lane in np.flatnonzero(fresh):
                crash[lane] = i0 + int(np.argmax(bad[:, lane]))
    for lane in np.flatnonzero(crash >= 0):
        for k in outs:
            outs[k][crash[lane]:, lane] = np.nan
    return TunedRecording(t, outs["y"], outs["w"], outs["ctilde"], outs["factor"], outs["gap_min_a"], crash)
