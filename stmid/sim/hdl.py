"""Hydrogen depassivation lithography (HDL) in the simulated loop (seed chapter 5).

The tip moves at ``speed_nm_s`` along a row of H-passivated dimers spaced
``lattice_nm`` (0.384 nm, H:Si(100)-2x1). Site ``j`` occupies
``[j a, (j + 1) a)`` of the path; the tip "sees" the site it is over.

**Speed.** Default 75 nm/s. The seed quotes 7.5 nm/s (§5.2, §5.4) but also
spikes about 5 ms apart, one per 0.384 nm dimer (§5.3, Fig. 5.12), which needs
0.384 nm / 5 ms = 77 nm/s; at 7.5 nm/s the spikes would be 51 ms apart. We keep
the spacing, which the recordings show, and default to 75 nm/s (5.12 ms per
dimer).

**Operating point.** ``+4 V`` bias and ``1.5 nA`` set-point (§5.2), through
:func:`hdl_loop`; 1 V/nA pre-amplifier saturating at 10 V, i.e. 10 nA, so a
jump of ``ln(10 / 1.5) = 1.9`` in ``ln i`` clips.

**Depassivation.** While the tip is within ``reach_nm`` (0.1 nm) of a
passivated site's centre and the tunneling current exceeds that site's
threshold, the H leaves at random with rate ``rate_per_s`` (a Poisson process;
probability ``1 - exp(-rate Ts)`` per sample). Thresholds are drawn per site
from a log-normal distribution: median ``threshold_a`` = 0.8 nA, ``ln``-spread
``threshold_ln_sd`` = 0.1. Why these: the seed sees no depassivation at 10 % of
1.5 nA and writing resume during the ramp "after the current passes a certain
threshold" (Fig. 5.10), so the threshold lies between 0.15 nA and 1.5 nA; at
0.8 nA it is six spreads below the set-point and below the ~0.7 i_d dip that
follows each spike, so every site the tip reaches at the set-point is written
(with 1.0 nA, 1-2 sites of 30 were skipped per line and the spacing statistic
was off by 3-4 %), and five times the 0.15 nA pause level. The reach (an
atomically sharp tip's footprint, a quarter of the spacing on either side)
keeps a spike that comes late over one dimer from also removing the next
one's H (without it 9-14 of 100 exact-count trials wrote 4 dimers). The rate,
5000/s, makes the wait after the threshold is crossed 0.2 ms on average (4 % of
a dimer's 5.12 ms): the seed's spikes "sometimes earlier or later than 5 ms".

**Junction change.** A removed H turns the W-H junction into W-Si (§5.3): that
site's LBH drops from ``phi_h_ev`` = 4.0 eV (the loop junction's) by
``phi_drop_ev`` = 1.2 eV (normal spread ``phi_drop_sd_ev`` = 0.15 eV per site).
The LBH under the tip is linear between site centres. Unlike the slope-only
LBH of :mod:`.selftune`, here the barrier acts on the absolute gap (eq. 3.1):
``ln(i / i_d) = k_H delta_set - k delta`` with ``k = 1.025 sqrt(phi)``, so with
the tip over a bare site at the 7 Å set-point gap ``ln i`` is higher by
``1.025 * 7 * (2 - sqrt(2.8)) = 2.35``, against a head-room of 1.9 to the
pre-amplifier limit: spikes of the larger drops saturate it (Figs. 5.4, 5.12),
the rest do not. The loop pulls the tip back; as the tip moves on to the next
(passivated) site the LBH recovers, the loop approaches again, and the pattern
repeats every dimer. A spike that saturates winds the integrator up and can
make the tip miss the next site (the seed's "some H atoms are likely missed").

**Setpoint programs** (:mod:`stmid.litho.program`) multiply the set-point
current sample by sample; an :class:`~stmid.litho.online.ExactCount` procedure
computes that factor in real time from its causal spike counter instead.
Each sample is one :func:`.selftune.run_tuned_block` step, since depassivation
depends on the current just computed.

**Self-tuning** (eq. 4.16) comes from :mod:`.selftune` with its defaults (4 kHz,
400 Hz band-pass, ``gamma`` = 300) except the factor's saturation block,
``[1, 4]`` times the factor over intact W-H (:data:`HDL_TUNING`, below); the
set-point dither runs whether the law is on or off, so both see the same
signals and only the gain factor differs. The
dither amplitude is not Table 4.1's 10 dB over the pre-amplifier noise: during
HDL the "noise" at Omega is the spike train. A set-point dither reaches ``y``
only through ``|T(j Omega)|`` (0.047 for pyadkin at 4 kHz), and for content
entering at the output ``RY / RW`` reads ``1 / |K(j Omega)|`` (5.2e3 1/V)
instead of ``|G(j Omega)|`` (231 1/V). With the Table 4.1 amplitude the spikes
dominate, C~ reads 1.7e4-2.4e4 1/V and (with ``factor_min`` 0.25) the factor
sits there and only 26-28 of 40 dimers get written (seeds 1-3).
``HDL_DITHER_NEPERS`` = 0.6 (a 2.8 % current ripple in ``y``, about 12 dB over
the spike train's 4 kHz content) makes C~ read 191 1/V, the mean over the
lowered LBH along the line, and the factor ~1.1-1.2.

**Design barrier.** The fixed PI gains and ``C~_d`` hold where the scanner
model was obtained, ``design_phi_ev`` (:func:`hdl_loop`; default the writing
junction's W-H LBH). ``C~_d`` is the ``C~`` there (:func:`design_ctilde`), so
over an intact W-H site the factor is ``f_H = C~_d / C~_H = sqrt(phi_design /
phi_H)`` (1 by default).

**Why the factor is held at or above f_H.** The W-H LBH is the highest on the
line: a removed H only lowers it (§5.3), so a factor below ``f_H`` is never an
LBH change, it is a spike's own Omega-content leaking into both band-passes
(C~ rises towards 1/|K| just after each spike: at ``gamma`` 300 the factor's
10th percentile around spikes is 0.68; at ``gamma`` 2500 the mean C~ doubles,
209 -> 416 1/V, 1 ms after the H leaves, and the factor falls to 0.92 on
average, exactly when the LBH has dropped). Lower gains make saturation worse
(a fixed factor 0.7: 41 episodes against 30 at 1, 1.4 eV, seed 1), so with the
module's ``factor_min`` 0.25 the law added saturations: seeds 1-6, 1.4 eV, 247
against 217 off. The HDL block is therefore ``[1, 4] * f_H``
(:data:`HDL_TUNING`, relative to ``f_H``). While ``y`` is at the rail the
trackers hold (:class:`.selftune.LaneTuner`): a clipped reading has no
Omega-component. That hold changed no episode count here (C~ moves little in
0.2 ms); it keeps the estimator off invalid input.

**Measured** (docs/hdl.md has the tables), lines of 40 dimers, same draws,
self-tuning off / on. Spikes are shorter in every run (half-height width
1.25-1.41 -> 1.13-1.15 ms). Saturation episodes depend on where the gains were
designed:

* *PI designed at the writing junction* (default): **not fewer**. 8 lines,
  seeds 1-12: 46 / 46 (1.2 eV drop), 392 / 401 (1.4 eV). The spike peaks
  0.26 ms after the H leaves (pre-amplifier pole 1.1 kHz). Paired by site, the
  higher gain holds the current nearer the set-point while the LBH recovers
  between dimers, so the H leaves from a higher onset (``y - ln(R i_d)`` -0.474
  -> -0.414, 1.4 eV, seed 1); the rise above it is smaller (2.014 -> 1.965) but
  the peak, which is what meets the rail, is not lower (1.539 -> 1.551). A
  perfect, instantaneous estimate (factor ``sqrt(phi_H / phi)`` from the true
  LBH) would help: seeds 1-3, 1.4 eV, 88 episodes against 107 off; 94 with
  0.1 ms latency, but 109 with 0.24 ms (one dither period, the least a C~ from
  a 4 kHz dither needs) and 117 with 0.5 ms. A causal C~ sees the LBH drop only
  after the peak.
* *PI designed elsewhere at a higher LBH* (e.g. in imaging, before the switch
  to +4 V, §5.4; the LBH moves with bias, Fig. 4.7): the fixed gains are too low
  for the writing junction and the law restores them. 1.4 eV, 8 lines, seeds
  1-12, off / on: 473 / 417 episodes with 5 eV (fewer in 10 of 12 seeds),
  549 / 435 with 6 eV (12 of 12), 631 / 450 with 8 eV (12 of 12); at the 1.2 eV
  default drop with 6 eV, 50 / 46. Designed at a lower LBH (3 eV, gains too
  high), the law lowers them: 221 / 223 (seeds 1-6).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..model import ResonantModel
from ..physics import DEFAULT_FS_HZ, LATTICE_NM
from ..validate import nonnegative as _nonneg
from ..validate import positive as _pos
from .junction import Junction
from .loop import StmLoop
from .selftune import (
    Dither,
    LaneTuner,
    OnCrash,
    SelfTuning,
    ctilde_truth,
    dither_amplitude,
    rail_log_v,
    run_tuned_block,
)

if TYPE_CHECKING:  # annotations only: sim does not import the litho room at run time
    from ..litho.online import ExactCount
    from ..litho.program import SetpointProgram

__all__ = [
    "HDL_BIAS_V",
    "HDL_DITHER_NEPERS",
    "HDL_SETPOINT_A",
    "HDL_TUNING",
    "HdlRun",
    "HdlSettings",
    "design_ctilde",
    "hdl_loop",
    "simulate_hdl",
    "write_line",
]

#: Lithography bias (V) and set-point current (A), seed §5.2.
HDL_BIAS_V = 4.0
HDL_SETPOINT_A = 1.5e-9
#: Set-point dither amplitude (nepers) for the C~ estimate during HDL (module docstring).
HDL_DITHER_NEPERS = 0.6
#: Self-tuning during HDL: the module defaults with the factor saturated at
#: ``[1, 4]`` times the factor over an intact W-H site (:func:`simulate_hdl` applies
#: it so): the LBH only falls from the W-H value (module docstring).
HDL_TUNING = SelfTuning(factor_min=1.0)
#: Slack (s) allowed between a setpoint program's length and the line's (float round-off of
#: ``n / fs``; far below one 20 us sample).
_PROGRAM_SLACK_S = 1e-9


@dataclass(frozen=True)
class HdlSettings:
    """The dimer row and its depassivation physics (module docstring for the defaults).

    Parameters
    ----------
    lattice_nm
        Dimer spacing along the path (nm).
    speed_nm_s
        Tip speed (nm/s).
    phi_drop_ev, phi_drop_sd_ev
        Mean and standard deviation of a site's LBH drop on depassivation (eV).
    threshold_a, threshold_ln_sd
        Median and ``ln``-standard deviation of the per-site current threshold (A).
    rate_per_s
        Depassivation rate above the threshold (1/s).
    dither
        Set-point dither for the C~ estimate (self-tuning on or off).
    tuning
        Self-tuning settings (:class:`~.selftune.SelfTuning`); ``enabled`` switches the law.
        ``ctilde_d`` defaults to :func:`design_ctilde`. The factor limits are relative to the
        factor over an intact W-H site, ``C~_d / C~_H`` (1 with the gains designed at the
        writing junction): the LBH only falls from there, so the applied block is
        ``[factor_min, factor_max] * C~_d / C~_H``.
    """

    lattice_nm: float = LATTICE_NM
    speed_nm_s: float = 75.0
    phi_drop_ev: float = 1.2
    phi_drop_sd_ev: float = 0.15
    threshold_a: float = 0.8e-9
    threshold_ln_sd: float = 0.1
    rate_per_s: float = 5000.0
    reach_nm: float = 0.1
    dither: Dither = field(default_factory=lambda: Dither(amplitude_nepers=HDL_DITHER_NEPERS))
    tuning: SelfTuning = field(default_factory=lambda: HDL_TUNING)

    def __post_init__(self) -> None:
        _pos("lattice constant (nm)", self.lattice_nm)
        _pos("tip speed (nm/s)", self.speed_nm_s)
        _pos("LBH drop (eV)", self.phi_drop_ev)
        _nonneg("LBH drop spread (eV)", self.phi_drop_sd_ev)
        _pos("depassivation threshold (A)", self.threshold_a)
        _nonneg("threshold spread", self.threshold_ln_sd)
        _pos("depassivation rate (1/s)", self.rate_per_s)
        _pos("depassivation reach (nm)", self.reach_nm)

    @property
    def dimer_time_s(self) -> float:
        """Time the tip spends over one dimer (s)."""
        return self.lattice_nm / self.speed_nm_s


def hdl_loop(model: ResonantModel, *, phi_ev: float = 4.0, design_phi_ev: float | None = None,
             bias_v: float = HDL_BIAS_V, setpoint_a: float = HDL_SETPOINT_A, ki: float | None = None,
             fs_hz: float = DEFAULT_FS_HZ) -> StmLoop:
    """The loop of ``model`` at the lithography operating point (+4 V, 1.5 nA, W-H LBH ``phi_ev``).

    ``design_phi_ev`` is the LBH at which ``model`` (and so the fixed PI gains,
    eq. 3.17, and the self-tuning's ``C~_d``) holds; default ``phi_ev``, a PI
    tuned at the writing junction. A PI tuned elsewhere, e.g. in imaging before
    the switch to +4 V (§5.4; the LBH moves with bias, Fig. 4.7, and with the
    tip, Figs. 4.5-4.6), writes with the loop gain scaled by
    ``sqrt(phi_ev / design_phi_ev)`` (eq. 3.16).
    """
    return StmLoop.from_model(
        model, ki=ki, fs_hz=fs_hz, phi_nominal_ev=phi_ev if design_phi_ev is None else design_phi_ev,
        junction=Junction(phi_ev=phi_ev, bias_v=bias_v, current_setpoint_a=setpoint_a),
    )


def design_ctilde(loop: StmLoop, dither_hz: float, *, c_h: float | None = None) -> float:
    """``C~_d`` (1/V): the ``C~`` at the LBH the loop's fixed gains were designed for.

    ``|G_d(j Omega)|`` at ``loop.phi_nominal_ev``: the junction's value
    (:func:`~.selftune.ctilde_truth`, or ``c_h`` when already computed) scaled
    by ``sqrt(phi_nominal / phi)`` (C~ is proportional to the DC gain, eqs.
    3.16 and 4.15), so the law's factor is 1 where the loop has its design gain.
    """
    c = ctilde_truth(loop, dither_hz) if c_h is None else c_h
    return c * math.sqrt(loop.phi_nominal_ev / loop.junction.phi_ev)


@dataclass(frozen=True, eq=False)
class HdlRun:
    """Result of :func:`simulate_hdl`. Per-sample arrays are (N, L).

    Attributes
    ----------
    t_s, x_nm
        (N,) sample times (s) and tip position along the path (nm).
    y, w
        ``ln`` of the pre-amplifier output (ln V) and the command (V).
    setpoint_factor
        Factor applied to the set-point current at each sample.
    gain_factor, ctilde
        Self-tuning gain factor and the C~ estimate (1/V).
    phi_ev
        LBH under the tip (eV).
    current_a
        Largest tunneling current over each sampling interval (A).
    depassivated_at
        (L, S) sample index at which each site lost its H (-1: kept it).
    site_x_nm
        (S,) start of each site along the path (nm).
    crash_index
        (L,) first sample with a gap below the crash floor (-1: none).
    saturation_y
        ``y`` at the pre-amplifier limit (ln V).
    log_setpoint
        ``ln(R i_d)`` at factor 1.
    factor_limits
        The gain factor's saturation block as applied: the settings' limits times
        ``C~_d / C~_H`` (``HdlSettings.tuning``).
    settings
        The :class:`HdlSettings` of the run.
    junction, design_phi_ev
        The loop's junction (W-H LBH, bias, set-point current) and the LBH its
        fixed gains were designed at (eV, :func:`hdl_loop`).
    seed
        Seed of noise, site draws and depassivation.
    exact_count
        Dimers asked by the run's :class:`~stmid.litho.online.ExactCount`
        procedure (None: a setpoint program or none).
    """

    t_s: NDArray[np.float64]
    x_nm: NDArray[np.float64]
    y: NDArray[np.float64]
    w: NDArray[np.float64]
    setpoint_factor: NDArray[np.float64]
    gain_factor: NDArray[np.float64]
    ctilde: NDArray[np.float64]
    phi_ev: NDArray[np.float64]
    current_a: NDArray[np.float64]
    depassivated_at: NDArray[np.intp]
    site_x_nm: NDArray[np.float64]
    crash_index: NDArray[np.intp]
    saturation_y: float
    log_setpoint: float
    factor_limits: tuple[float, float]
    settings: HdlSettings
    junction: Junction
    design_phi_ev: float
    seed: int | None
    exact_count: int | None

    @property
    def count(self) -> NDArray[np.intp]:
        """(L,) number of depassivated sites per lane."""
        return (self.depassivated_at >= 0).sum(axis=1)

    def depassivation_times_s(self, lane: int = 0) -> NDArray[np.float64]:
        """Sorted times (s) of the depassivations in ``lane``."""
        k = np.sort(self.depassivated_at[lane][self.depassivated_at[lane] >= 0])
        return self.t_s[k]

    def depassivated_sites(self, lane: int = 0) -> NDArray[np.intp]:
        """Indices of the sites of ``lane`` that lost their H, in the order they did."""
        at = self.depassivated_at[lane]
        sites = np.flatnonzero(at >= 0)
        return sites[np.argsort(at[sites], kind="stable")]

    def truth(self, lane: int = 0) -> dict[str, object]:
        """The true depassivations of ``lane`` and the settings of the run, as plain JSON values.

        The record ``stmid litho simulate`` writes as ``truth.json`` (SPEC §7:
        ``count``, ``times_s``, ``sites`` in time order, ``n_sites``, then the
        settings), to judge an event detector against.
        """
        s = self.settings
        return {
            "count": int(self.count[lane]),
            "times_s": [float(v) for v in self.depassivation_times_s(lane)],
            "sites": [int(v) for v in self.depassivated_sites(lane)],
            "n_sites": int(self.site_x_nm.size),
            "lattice_nm": s.lattice_nm,
            "speed_nm_s": s.speed_nm_s,
            "selftune": "on" if s.tuning.enabled else "off",
            "gain_factor_limits": [float(v) for v in self.factor_limits],
            "seed": self.seed,
            "threshold_a": s.threshold_a,
            "phi_h_ev": self.junction.phi_ev,
            "design_phi_ev": self.design_phi_ev,
            "exact_count": self.exact_count,
            "phi_drop_ev": s.phi_drop_ev,
            "saturation_y": self.saturation_y,
            "bias_v": self.junction.bias_v,
            "setpoint_a": self.junction.current_setpoint_a,
        }


def _program(factor: ArrayLike | None, n: int, lanes: int) -> NDArray[np.float64] | None:
    if factor is None:
        return None
    f = np.asarray(factor, dtype=float)
    if f.ndim == 1:
        f = f[:, None]
    if f.ndim != 2 or f.shape[0] != n or f.shape[1] not in (1, lanes):
        raise InputError(f"setpoint factor must have shape ({n},) or ({n}, {lanes}), got {np.shape(factor)}")
    if not np.all(np.isfinite(f) & (f > 0)):
        raise InputError("setpoint factor must be finite and > 0 everywhere")
    return np.broadcast_to(f, (n, lanes))


def simulate_hdl(
    loop: StmLoop,
    *,
    duration_s: float,
    settings: HdlSettings | None = None,
    n_lanes: int = 1,
    setpoint_factor: ArrayLike | None = None,
    procedure: ExactCount | None = None,
    seed: int | None = 0,
    on_crash: OnCrash = "raise",
    progress: Callable[[float], None] | None = None,
) -> HdlRun:
    """Write a line of dimers with ``loop`` for ``duration_s`` (module docstring for the model).

    Parameters
    ----------
    loop
        The loop (:func:`hdl_loop`); its junction's LBH is the passivated sites'.
    duration_s
        Length of the run (s); the path is ``speed * duration`` long and holds
        ``ceil(path / a)`` sites.
    settings
        :class:`HdlSettings`.
    n_lanes
        Independent lines run in parallel (own noise, thresholds, drops and random
        depassivation; same program).
    setpoint_factor
        (N,) or (N, L) factor on the set-point current (a setpoint program
        sampled at the loop's ``fs``); default 1. Exclusive with ``procedure``.
    procedure
        Real-time exact-count procedure that sets the factor from its spike counter.
    seed
        Seed of noise, site draws and depassivation.
    on_crash
        ``"raise"`` :class:`~stmid.errors.TipCrash`, or ``"record"`` (``crash_index``;
        the lane's later samples are NaN).
    progress
        Called with the fraction of samples done: 0 before the first, then at each
        further percent, 1 at the end.

    Notes
    -----
    Each lane starts at equilibrium at its first factor (current ``i_d f[0]``)
    with the tip at the start of site 0. The dither for C~ runs in every lane.
    """
    from ..errors import TipCrash

    s = settings or HdlSettings()
    if on_crash not in ("raise", "record"):
        raise InputError(f"on_crash must be 'raise' or 'record', got {on_crash!r}")
    _pos("duration (s)", duration_s)
    if int(n_lanes) != n_lanes or n_lanes < 1:
        raise InputError(f"n_lanes must be an integer >= 1, got {n_lanes!r}")
    fs, ts, lanes = loop.fs_hz, loop.ts_s, int(n_lanes)
    n = int(round(duration_s * fs))
    if n < 2:
        raise InputError(f"duration {duration_s!r} s is shorter than two samples")
    if setpoint_factor is not None and procedure is not None:
        raise InputError("give a setpoint program or an exact-count procedure, not both")
    prog = _program(setpoint_factor, n, lanes)
    rng = np.random.default_rng(seed)
    t = np.arange(n) * ts
    j = loop.junction
    phi_h = j.phi_ev
    line = _Line.draw(s, t, lanes, phi_h, j.current_setpoint_a, rng)
    x, site_of, near, n_sites = line.x_nm, line.site_of, line.near, line.n_sites
    p_event = -math.expm1(-s.rate_per_s * ts)
    k_h = j.k_per_a
    gap_set = j.gap_setpoint_a
    floor = j.crash_gap_a
    r0 = dither_amplitude(loop, s.dither, width_hz=s.tuning.bandpass_width_hz)
    dither = r0 * np.sin(2.0 * np.pi * s.dither.hz * t)
    tuner = _writing_tuner(loop, s, lanes)
    state = procedure.start(n_lanes=lanes, fs_hz=fs) if procedure is not None else None

    f0 = prog[0] if prog is not None else (state.factor if state is not None else np.ones(lanes))
    drift = loop.drift_a_per_s * t
    # equilibrium at factor f0: displacement ln(f0)/k towards the sample less the drift
    w0 = loop.equilibrium_command_v(np.full(lanes, drift[0])) + np.log(f0) / k_h / loop.mech_gain_a_per_v
    st = loop.new_lanes(w0)
    st.v = st.v * f0
    std = loop._engine["noise_std_v"]
    noise = rng.standard_normal((n, lanes)) * std
    u_event = rng.random((n, lanes))

    depass = np.full((lanes, n_sites), -1, dtype=np.intp)
    out = {k: np.full((n, lanes), np.nan) for k in ("y", "w", "factor", "g", "c", "phi", "i")}
    crash = np.full(lanes, -1, dtype=np.intp)
    zeros = np.zeros((1, lanes))
    lane_idx = np.arange(lanes)
    alive = np.ones(lanes, dtype=bool)
    left, frac = line.left, line.frac
    lowered = np.zeros((lanes, n_sites + 2))  # LBH drop of each bare site, column j + 1 for site j
    every = max(1, n // 100)
    for i in range(n):
        if progress is not None and i % every == 0:
            progress(i / n)
        site = site_of[i]
        bare = depass[:, site] >= 0
        phi = phi_h - lowered[:, left[i] + 1] * (1.0 - frac[i]) - lowered[:, left[i] + 2] * frac[i]
        kr = np.sqrt(phi / phi_h)
        k = k_h * kr
        fac = prog[i] if prog is not None else (state.factor if state is not None else np.ones(lanes))
        sp = loop.log_setpoint + np.log(fac) + dither[i]
        blk = run_tuned_block(
            loop, st,
            setpoint=sp[None, :], command=zeros,
            disturbance_log=(k * drift[i] + (k_h - k) * gap_set)[None, :],
            k_ratio=kr[None, :], noise_v=noise[i][None, :], tuner=tuner,
        )
        gap_true = blk.gap_min_a[0] + (k_h / k - 1.0) * gap_set
        ratio = np.exp(k_h * gap_set - k * gap_true)  # peak i / i_d over the interval
        y = blk.y[0]
        out["y"][i], out["w"][i], out["factor"][i] = y, blk.w[0], fac
        out["g"][i], out["c"][i], out["phi"][i], out["i"][i] = blk.factor[0], blk.ctilde[0], phi, ratio * j.current_setpoint_a
        if state is not None:
            state.update(y - (loop.log_setpoint + np.log(fac)))
        fire = near[i] & alive & ~bare & (ratio > line.threshold_ratio[:, site]) & (u_event[i] < p_event)
        depass[lane_idx[fire], site] = i
        lowered[fire, site + 1] = line.drop_ev[fire, site]
        bad = alive & ~(gap_true >= floor)
        if bad.any():
            lane = int(np.argmax(bad))
            if on_crash == "raise":
                raise TipCrash(
                    t_s=float(t[i]), gap_a=float(gap_true[lane]), floor_a=floor,
                    where=f"lane {lane}, x = {x[i]:.3f} nm, sample {i}",
                    why="the loop drove the tip below the floor while writing (e.g. after a saturated spike wound the integrator up)",
                )
            crash[bad] = i
            alive &= ~bad
    for lane in np.flatnonzero(crash >= 0):
        for v in out.values():
            v[crash[lane]:, lane] = np.nan
    if progress is not None:
        progress(1.0)
    return HdlRun(
        t_s=t, x_nm=x, y=out["y"], w=out["w"], setpoint_factor=out["factor"], gain_factor=out["g"],
        ctilde=out["c"], phi_ev=out["phi"], current_a=out["i"], depassivated_at=depass,
        site_x_nm=np.arange(n_sites) * s.lattice_nm, crash_index=crash, saturation_y=tuner.rail_y,
        log_setpoint=loop.log_setpoint, factor_limits=(tuner.settings.factor_min, tuner.settings.factor_max), settings=s,
        junction=j, design_phi_ev=loop.phi_nominal_ev, seed=seed,
        exact_count=procedure.n_dimers if procedure is not None else None,
    )


def write_line(
    loop: StmLoop,
    *,
    n_dimers: int,
    settings: HdlSettings | None = None,
    program: SetpointProgram | None = None,
    program_path: str | os.PathLike[str] | None = None,
    procedure: ExactCount | None = None,
    seed: int | None = 0,
    progress: Callable[[float], None] | None = None,
) -> HdlRun:
    """Write one line of ``n_dimers`` dimers (:func:`simulate_hdl`, one lane, ``n_dimers *
    dimer_time_s`` long).

    ``program`` (:mod:`stmid.litho.program`), if given, is resampled onto the loop's
    samples from its own first sample on (linear interpolation; held at its last value
    after its end); ``program_path`` names it in errors. ``procedure`` is the
    exclusive alternative (:class:`~stmid.litho.online.ExactCount`).

    Raises
    ------
    InputError
        ``n_dimers`` < 1, a program longer than the line, or both a program and a procedure.
    """
    s = settings or HdlSettings()
    if int(n_dimers) != n_dimers or n_dimers < 1:
        raise InputError(f"number of dimers must be >= 1, got {n_dimers}")
    duration_s = n_dimers * s.dimer_time_s
    n = int(round(duration_s * loop.fs_hz))
    factor = None
    if program is not None:
        length_s = float(program.t_s[-1] - program.t_s[0])
        if length_s > duration_s + _PROGRAM_SLACK_S:
            raise InputError(
                f"program lasts {length_s:.4g} s, longer than the {n_dimers}-dimer line "
                f"({duration_s:.4g} s at {s.speed_nm_s:g} nm/s)", path=program_path,
                expected="more --dimers or a shorter program",
            )
        factor = np.interp(np.arange(n) / loop.fs_hz, program.t_s - program.t_s[0], program.factor)
    return simulate_hdl(loop, duration_s=n / loop.fs_hz, settings=s, setpoint_factor=factor, procedure=procedure,
                        seed=seed, progress=progress)

@dataclass(frozen=True)
class _Line:
    """The line being written: the tip's position at each sample, the site
    under it and whether it is within reach of that site's centre, the
    interpolation of the LBH between site centres, and each site's random
    LBH drop and (relative) current threshold per lane."""

    x_nm: NDArray[np.float64]
    site_of: NDArray[np.intp]
    near: NDArray[np.bool_]
    left: NDArray[np.intp]
    frac: NDArray[np.float64]
    n_sites: int
    drop_ev: NDArray[np.float64]
    threshold_ratio: NDArray[np.float64]

    @classmethod
    def draw(cls, s: HdlSettings, t_s: NDArray[np.float64], lanes: int, phi_h_ev: float, setpoint_a: float,
             rng: np.random.Generator) -> _Line:
        x = t_s * s.speed_nm_s
        n_sites = int(math.floor(x[-1] / s.lattice_nm)) + 1
        site_of = np.minimum((x / s.lattice_nm).astype(np.intp), n_sites - 1)
        near = np.abs(x - (site_of + 0.5) * s.lattice_nm) <= s.reach_nm
        drop = np.clip(s.phi_drop_ev + s.phi_drop_sd_ev * rng.standard_normal((lanes, n_sites)), 0.0, 0.95 * phi_h_ev)
        thr_ratio = s.threshold_a * np.exp(s.threshold_ln_sd * rng.standard_normal((lanes, n_sites))) / setpoint_a
        # LBH under the tip: linear between site centres (sites -1 and n_sites: passivated)
        u = x / s.lattice_nm - 0.5
        left = np.floor(u).astype(np.intp)
        return cls(x, site_of, near, left, u - left, n_sites, drop, thr_ratio)


def _writing_tuner(loop: StmLoop, s: HdlSettings, lanes: int) -> LaneTuner:
    """The lanes' self-tuner (its ``settings`` and ``rail_y`` are the run's):
    the saturation limits made relative to the factor over an intact W-H site
    (the highest LBH on the line), ``C~_d / C~_H`` -- 1 when the gains were
    designed at the writing junction -- and the rail of ``y``."""
    c_h = ctilde_truth(loop, s.dither.hz)
    cd = s.tuning.ctilde_d if s.tuning.ctilde_d is not None else design_ctilde(loop, s.dither.hz, c_h=c_h)
    f_h = cd / c_h
    tuning = replace(s.tuning, ctilde_d=cd, factor_min=s.tuning.factor_min * f_h,
                     factor_max=s.tuning.factor_max * f_h)
    return LaneTuner(tuning, n_lanes=lanes, fs_hz=loop.fs_hz, dither_hz=s.dither.hz, ctilde_d=cd,
                     rail_y=rail_log_v(loop))
