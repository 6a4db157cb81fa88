"""Depassivation-event analysis of a lithography recording (seed §5.3).

Each hydrogen removed during hydrogen-depassivation lithography (HDL) lowers the
local barrier height under the tip, so the log current ``y`` jumps up and the
controller pulls it back: an upward spike with recovery (Figs. 5.5, 5.12). Tall
spikes saturate the pre-amplifier (a flat top at the saturation level); the
integrator winds up meanwhile and a downward spike follows (Fig. 5.4).

Detection, step by step:

1. Baseline: the median of ``y`` in consecutive blocks of ``baseline_s``,
   interpolated linearly between block centres (this follows drift).
2. Noise scale: ``sigma = 1.4826 * median(m - r)`` over the lower half of the
   residual ``r = y - baseline`` (spikes only go up). Steps 1-2 are repeated
   three times leaving out samples above ``CLIP_SIGMA * sigma`` (the spikes
   and their tails, which can fill half the time at 5 ms spacing).
3. Spikes: peaks of the residual with height and prominence at least
   ``threshold_sigma * sigma`` (and ``min_height`` if given) and at least
   ``min_separation_s`` apart (:func:`scipy.signal.find_peaks`), timed at the
   peak (the first sample of a flat, saturated top); the width is
   the full width at half prominence, and a spike must recover (fall back
   below half its prominence) within ``max_width_s``.
4. Saturation episodes: runs of at least ``min_flat_samples`` samples at the
   saturation level (given, or the recording's maximum when that value is
   repeated as a flat top); the deepest residual within ``undershoot_s`` after
   an episode is its downward spike, if below ``-threshold_sigma * sigma``.
5. Peaks inside ``exclude`` (samples where the loop is still answering a step
   of the setpoint program, :func:`setpoint_step_mask`) are not spikes: read
   against the program, a step down is a jump up of ``y - ln factor`` that
   decays as the loop settles. Unless a spike was on its way up (above half
   the threshold) when the step came: the exact-count procedure steps down on
   the spike it has just counted, before its peak.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import signal

from ..errors import InputError
from ..physics import LATTICE_NM

__all__ = [
    "LATTICE_NM",
    "Spike",
    "Saturation",
    "EventAnalysis",
    "baseline",
    "analyze_events",
    "setpoint_step_mask",
]

#: Samples more than this many sigma above the baseline are left out of the
#: baseline and noise estimates (sigma clipping, three passes).
CLIP_SIGMA = 2.5
#: Relative tolerance (of ``1 + |level|``) within which a sample is "at" a flat top or the
#: saturation level: float round-off of a clipped value, far below any noise.
LEVEL_RTOL = 1e-9


@dataclass(frozen=True)
class Spike:
    """One upward current spike: time (s), height above baseline (ln units),
    full width at half prominence (s), and whether it reached saturation."""

    t_s: float
    height: float
    width_s: float
    saturated: bool


@dataclass(frozen=True)
class Saturation:
    """A flat top at the pre-amplifier limit: start, end (s), and the
    following downward spike's time and depth (ln units, <= 0) if one was found."""

    t_start_s: float
    t_end_s: float
    undershoot_t_s: float | None
    undershoot_depth: float | None


@dataclass(frozen=True)
class EventAnalysis:
    """Result of :func:`analyze_events`.

    ``spacing_s`` are the intervals between successive spikes; with a tip
    speed they become ``spacing_nm``. ``y_mean``/``y_sd`` are the mean and
    standard deviation of the log current (the seed's m and SD, §5.3);
    ``residual_sd`` is the standard deviation of ``y - baseline``;
    ``baseline_y`` is the baseline itself (per sample).
    """

    spikes: tuple[Spike, ...]
    saturations: tuple[Saturation, ...]
    sigma: float
    threshold: float
    spacing_s: NDArray[np.float64]
    speed_nm_s: float | None
    lattice_nm: float
    y_mean: float
    y_sd: float
    residual_sd: float
    duration_s: float
    saturation_y: float | None
    baseline_y: NDArray[np.float64]

    @property
    def count(self) -> int:
        """Number of detected depassivation spikes."""
        return len(self.spikes)

    @property
    def spacing_nm(self) -> NDArray[np.float64] | None:
        """Spike spacings along the tip path in nm (None without a speed)."""
        return None if self.speed_nm_s is None else self.spacing_s * self.speed_nm_s

    def summary(self) -> dict[str, object]:
        """JSON-ready summary: count, spacing_nm_mean, spacing_nm_std, saturations, ..."""
        nm = self.spacing_nm
        has = nm is not None and nm.size > 0
        return {
            "count": self.count,
            "spacing_nm_mean": float(np.mean(nm)) if has else None,
            "spacing_nm_std": float(np.std(nm, ddof=1)) if has and nm.size > 1 else None,
            "saturations": len(self.saturations),
            "spacing_s_mean": float(np.mean(self.spacing_s)) if self.spacing_s.size else None,
            "spacing_s_std": float(np.std(self.spacing_s, ddof=1)) if self.spacing_s.size > 1 else None,
            "speed_nm_s": self.speed_nm_s,
            "lattice_nm": self.lattice_nm,
            "spacing_over_lattice": float(np.mean(nm) / self.lattice_nm) if has else None,
            "undershoots": sum(s.undershoot_t_s is not None for s in self.saturations),
            "y_mean": self.y_mean,
            "y_sd": self.y_sd,
            "residual_sd": self.residual_sd,
            "noise_sigma": self.sigma,
            "threshold": self.threshold,
            "duration_s": self.duration_s,
            "saturation_y": self.saturation_y,
        }


#: A fall of the setpoint factor between two samples larger than this is a
#: step down of the program. Programs never step up (their ramps rise by at
#: most MAX_STEP_UP a sample at the program's rate; recorded at a lower rate, a
#: ramp rises by more per sample, and is still no step).
STEP_FACTOR = 0.02


def setpoint_step_mask(factor: ArrayLike, *, fs_hz: float, settle_s: float = 5e-3) -> NDArray[np.bool_]:
    """True for the ``settle_s`` after each step down of a setpoint program (a
    fall of the factor by more than :data:`STEP_FACTOR` between two samples):
    the loop is still answering it (default: the longest spike, ``max_width_s``)."""
    f = np.asarray(factor, float)
    out = np.zeros(f.size, dtype=bool)
    n = max(1, int(round(settle_s * fs_hz)))
    for k in np.flatnonzero(np.diff(f) < -STEP_FACTOR) + 1:
        out[k : k + n] = True
    return out


def baseline(
    y: ArrayLike, *, fs_hz: float, baseline_s: float, keep: NDArray[np.bool_] | None = None
) -> NDArray[np.float64]:
    """Block-median baseline of ``y`` over the samples in ``keep`` (step 1)."""
    y = np.asarray(y, float)
    keep = np.ones(y.size, dtype=bool) if keep is None else keep
    n = max(1, int(round(baseline_s * fs_hz)))
    nblk = max(1, y.size // n)
    edges = np.linspace(0, y.size, nblk + 1).astype(int)
    med = np.empty(nblk)
    for i, (a, b) in enumerate(zip(edges[:-1], edges[1:])):
        seg = y[a:b][keep[a:b]]
        med[i] = np.median(seg if seg.size >= max(3, (b - a) // 10) else y[a:b])
    if nblk == 1:
        return np.full(y.size, med[0])
    centres = 0.5 * (edges[:-1] + edges[1:] - 1)
    return np.interp(np.arange(y.size), centres, med)


def _lower_sigma(res: NDArray[np.float64]) -> float:
    """Noise scale from the lower half of the residual (spikes only go up):
    ``1.4826 * median(m - r)`` over ``r <= m``, ``m`` the median."""
    m = float(np.median(res))
    low = m - res[res <= m]
    return 1.4826 * float(np.median(low)) if low.size else 0.0


def _runs(mask: NDArray[np.bool_]) -> list[tuple[int, int]]:
    """Start and end (exclusive) indices of the True runs of ``mask``."""
    d = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def analyze_events(
    t_s: ArrayLike,
    y: ArrayLike,
    *,
    fs_hz: float,
    speed_nm_s: float | None = None,
    lattice_nm: float = LATTICE_NM,
    saturation_y: float | None = None,
    threshold_sigma: float = 6.0,
    min_height: float = 0.0,
    min_separation_s: float = 1e-3,
    max_width_s: float = 5e-3,
    baseline_s: float = 0.025,
    min_flat_samples: int = 3,
    undershoot_s: float = 5e-3,
    exclude: NDArray[np.bool_] | None = None,
) -> EventAnalysis:
    """Detect depassivation spikes and saturation episodes in ``y`` = ln current.

    Parameters are in seconds, ln-current units and nm; see the module
    docstring for the steps. ``speed_nm_s`` (> 0) turns time spacings into
    distances along the tip path, compared with ``lattice_nm``. ``exclude``
    (a boolean per sample) masks samples from spike detection (step 5).
    """
    t = np.asarray(t_s, float)
    y = np.asarray(y, float)
    if t.shape != y.shape or t.ndim != 1:
        raise InputError("t_s and y must be 1-D arrays of equal length")
    if speed_nm_s is not None and not (math.isfinite(speed_nm_s) and speed_nm_s > 0):
        raise InputError(f"tip speed must be > 0 nm/s, got {speed_nm_s!r}")
    if not (math.isfinite(lattice_nm) and lattice_nm > 0):
        raise InputError(f"lattice constant must be > 0 nm, got {lattice_nm!r}")
    if threshold_sigma <= 0:
        raise InputError(f"threshold must be > 0 sigma, got {threshold_sigma!r}")
    need = max(baseline_s, 10 * max_width_s)
    if t.size / fs_hz < need:
        raise InputError(
            f"recording of {t.size / fs_hz:.3g} s is too short for event analysis",
            expected=f"at least {need:.3g} s (the baseline window and ten spike widths)",
        )

    # baseline and noise by sigma clipping: spike samples are left out and both re-estimated
    keep = np.ones(y.size, dtype=bool)
    for _ in range(3):
        base = baseline(y, fs_hz=fs_hz, baseline_s=baseline_s, keep=keep)
        res = y - base
        sigma = _lower_sigma(res[keep])
        if sigma == 0:  # quantised, noiseless data
            sigma = float(np.std(res)) or 1e-12
        keep = res < CLIP_SIGMA * sigma
    thr = max(threshold_sigma * sigma, min_height)

    # saturation: flat tops at the limit
    sat_level = saturation_y
    if sat_level is None:
        top = float(np.max(y))
        flat = np.abs(y - top) <= LEVEL_RTOL * (1.0 + abs(top))
        if any(b - a >= min_flat_samples for a, b in _runs(flat)):
            sat_level = top
    saturations: list[Saturation] = []
    sat_mask = np.zeros(y.size, dtype=bool)
    sat_start = np.full(y.size, -1)  # index of the first sample of the episode, per sample
    if sat_level is not None:
        at = y >= sat_level - LEVEL_RTOL * (1.0 + abs(sat_level))
        for a, b in _runs(at):
            if b - a < min_flat_samples:
                continue
            sat_mask[a:b] = True
            sat_start[a:b] = a
            k1 = min(y.size, b + int(round(undershoot_s * fs_hz)))
            u_t = u_d = None
            if k1 > b:
                j = b + int(np.argmin(res[b:k1]))
                if res[j] < -thr:
                    u_t, u_d = float(t[j]), float(res[j])
            saturations.append(Saturation(float(t[a]), float(t[b - 1]), u_t, u_d))

    dist = max(1, int(round(min_separation_s * fs_hz)))
    peaks, props = signal.find_peaks(res, height=thr, prominence=thr, distance=dist, width=0, plateau_size=1)
    widths_s = signal.peak_widths(res, peaks, rel_height=0.5, prominence_data=(props["prominences"], props["left_bases"], props["right_bases"]))[0] / fs_hz
    spikes = []
    max_w = int(round(max_width_s * fs_hz))
    masked = np.zeros(y.size, dtype=bool)
    if exclude is not None:
        if np.shape(exclude) != y.shape:
            raise InputError("exclude must hold one flag per sample of y")
        for a, b in _runs(np.asarray(exclude, dtype=bool)):
            # a spike already rising when the step came (the exact-count procedure steps
            # down on the spike it counts, before its peak) is a spike: only a step that
            # comes while the residual is below half the threshold is masked
            if a == 0 or res[a - 1] < 0.5 * thr:
                masked[a:b] = True
    for p, left, w_s, prom in zip(peaks, props["left_edges"], widths_s, props["prominences"]):
        if masked[p]:
            continue  # the loop answering a setpoint step (step 5)
        after = res[p : min(y.size, p + max_w + 1)]
        if not np.any(after < res[p] - prom / 2):
            continue  # no recovery: a step, not a spike
        # a flat (saturated) top is timed by its first sample: the onset of the event
        near = slice(max(0, p - 1), p + 2)
        saturated = bool(sat_mask[near].any())
        k = int(sat_start[near].max()) if saturated else int(left)
        spikes.append(Spike(float(t[k]), float(res[p]), float(w_s), saturated))
    times = np.array([s.t_s for s in spikes])
    return EventAnalysis(
        spikes=tuple(spikes),
        saturations=tuple(saturations),
        sigma=sigma,
        threshold=thr,
        spacing_s=np.diff(times) if times.size > 1 else np.zeros(0),
        speed_nm_s=speed_nm_s,
        lattice_nm=lattice_nm,
        y_mean=float(np.mean(y)),
        y_sd=float(np.std(y)),
        residual_sd=float(np.std(res)),
        duration_s=float(t.size / fs_hz),
        saturation_y=sat_level,
        baseline_y=base,
    )
