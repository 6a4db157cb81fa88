"""Is there a signal to estimate? Checks before C~ = RY/RW (4.14) is reported.

A recording without a dither, with a constant command or with one corrupt
sample gives C~ = NaN, a ratio of rounding noise (1e16 1/V) or infinity on
most rows; each is refused here, naming the cause, instead of being written.

* :func:`check_samples` -- one sample far outside the signal's spread (an
  overflow or a corrupt value, e.g. 1e308) is an :class:`~stmid.errors.InputError`.
* :func:`check_amplitudes` -- RY or RW at the rounding level of the signal
  (no dither component at all, a constant w) is an error; C~ not finite after
  settling is an error.
* :func:`dither_line_ratio` / :func:`check_dither_line` -- a dither line that
  does not stand out of the noise next to it gives a :class:`DitherWarning`:
  C~ is then a ratio of noise amplitudes.
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError, StmidWarning

__all__ = [
    "DitherWarning",
    "OUTLIER_FACTOR",
    "ROUNDING_FLOOR",
    "LINE_RATIO_MIN",
    "check_samples",
    "check_timebase",
    "check_amplitudes",
    "dither_line_ratio",
    "check_dither_line",
]

#: A sample this many robust spreads (MAD) from the median is corrupt.
OUTLIER_FACTOR = 1e6
#: An amplitude below this fraction of the signal's magnitude is rounding noise.
ROUNDING_FLOOR = 1e-12
#: A dither line below this many times the neighbouring noise floor is not a dither.
LINE_RATIO_MIN = 10.0


class DitherWarning(StmidWarning):
    """The dither does not stand out of the noise: C~ is unreliable."""


#: Largest relative difference between the recording's median time step and
#: 1 / fs_hz (timestamps printed with few digits scatter; a wrong fs_hz is off
#: by whole factors).
TIMEBASE_RTOL = 1e-3


def check_timebase(t_s: ArrayLike, fs_hz: float, **signals: ArrayLike) -> None:
    """Refuse signals that are not 1-D arrays of ``t_s``'s length (at least two
    samples), and a ``t_s`` whose median step is not ``1 / fs_hz``: the
    estimators run at ``fs_hz``, so a wrong one gave a wrong C~ without a word
    (846 for 700 at fs_hz = 10 kHz on a 50 kHz recording)."""
    t = np.asarray(t_s, float)
    if t.ndim != 1 or t.size < 2:
        raise InputError(f"t_s must be a 1-D array of at least two samples, got shape {t.shape}")
    for name, x in signals.items():
        shape = np.shape(x)
        if shape != t.shape:
            raise InputError(f"{name} has shape {shape}, expected {t.shape} (one value per sample of t_s)")
    if not (np.isfinite(fs_hz) and fs_hz > 0):
        raise InputError(f"fs_hz must be finite and > 0, got {fs_hz!r}")
    step = float(np.median(np.diff(t)))
    if not abs(step * fs_hz - 1.0) <= TIMEBASE_RTOL:
        raise InputError(
            f"t_s steps by {step:.6g} s, but fs_hz = {fs_hz:g} Hz means {1.0 / fs_hz:.6g} s",
            expected=f"fs_hz = 1 / (time step) = {1.0 / step:.6g} Hz" if step > 0 else "an increasing t_s",
        )


def check_samples(t_s: ArrayLike, **signals: ArrayLike) -> None:
    """Refuse a sample more than :data:`OUTLIER_FACTOR` robust spreads from the median.

    The spread is the median absolute deviation (plus ``1e-12 |median|``); a
    constant signal has no outliers.
    """
    t = np.asarray(t_s, float)
    for name, x in signals.items():
        v = np.asarray(x, float)
        med = float(np.median(v))
        dev = np.abs(v - med)
        spread = float(np.median(dev)) + ROUNDING_FLOOR * abs(med)
        if spread == 0.0:
            continue
        k = int(np.argmax(dev))
        if not dev[k] > OUTLIER_FACTOR * spread:
            continue
        with np.errstate(over="ignore"):
            ratio = dev[k] / spread
        raise InputError(
            f"sample {name} = {v[k]:.6g} at t = {t[k]:.6g} s lies {ratio:.3g} robust spreads from "
            f"the median {med:.6g} (a corrupt or overflowed sample); C~ would not be finite",
            expected=f"{name} within {OUTLIER_FACTOR:g} median absolute deviations of its median",
        )


def check_amplitudes(
    ry: ArrayLike, rw: ArrayLike, ctilde: ArrayLike, settled: ArrayLike, *, y: ArrayLike, w: ArrayLike,
    dither_hz: float,
) -> None:
    """Refuse RY/RW at the rounding level (no dither, constant signal) or a non-finite C~."""
    ok = np.asarray(settled, bool)
    for name, amp, x in (("w", rw, w), ("y", ry, y)):
        a = float(np.median(np.asarray(amp, float)[ok]))
        floor = ROUNDING_FLOOR * max(float(np.max(np.abs(np.asarray(x, float)))), 1e-300)
        if not a > floor:
            raise InputError(
                f"no dither at {dither_hz:g} Hz in {name}: its amplitude R{name.upper()} = {a:.3g} is at the "
                f"rounding level of the signal ({name} constant, or no dither at --dither-hz)",
                expected=f"a recording with a dither at {dither_hz:g} Hz in y and w",
            )
    c = np.asarray(ctilde, float)[ok]
    bad = ~np.isfinite(c)
    if bad.any():
        raise InputError(
            f"C~ is not finite on {int(bad.sum())} of {c.size} samples after settling",
            expected="finite RY and RW > 0 after the estimator settled",
        )


def dither_line_ratio(x: ArrayLike, *, fs_hz: float, dither_hz: float) -> float | None:
    """Height of the dither line over the median noise next to it (Hann-windowed FFT).

    The noise is the median magnitude of the bins within 10 % of Omega (at
    least 20 bins either side), leaving out 5 bins around the line; None when
    the recording is too short for 20 such bins.
    """
    v = np.asarray(x, float)
    n = v.size
    spec = np.abs(np.fft.rfft((v - v.mean()) * np.hanning(n)))
    k = int(round(dither_hz * n / fs_hz))
    half = max(20, int(0.1 * k))
    lo, hi = max(1, k - half), min(spec.size, k + half + 1)
    idx = np.arange(lo, hi)
    noise_bins = idx[np.abs(idx - k) > 5]
    if noise_bins.size < 20 or k >= spec.size:
        return None
    noise = float(np.median(spec[noise_bins]))
    line = float(spec[max(0, k - 2): k + 3].max())
    return np.inf if noise == 0 else line / noise


def check_dither_line(*, fs_hz: float, dither_hz: float, **signals: ArrayLike) -> None:
    """Warn (:class:`DitherWarning`) when a signal's dither line is below :data:`LINE_RATIO_MIN`."""
    for name, x in signals.items():
        r = dither_line_ratio(x, fs_hz=fs_hz, dither_hz=dither_hz)
        if r is not None and r < LINE_RATIO_MIN:
            warnings.warn(
                f"no clear dither line at {dither_hz:g} Hz in {name} (only {r:.3g} times the noise next to it): "
                "C~ is then a ratio of noise amplitudes",
                DitherWarning,
                stacklevel=2,
            )
