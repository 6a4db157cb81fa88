"""The estimator's band-pass in closed form (seed §4.3, Fig. 4.1), and the two
facts about a digital filter the trackers need: its steady state for a
constant input and its gain at one frequency.

Why not :mod:`scipy.signal`: importing it costs about 0.85 CPU-s (its
package pulls in ``scipy.stats``), more than the whole self-tuned simulation
of ``stmid litho simulate`` and a quarter of ``stmid scan``. The simulator's
trackers (:mod:`stmid.lbh.lanes`) step the band-pass by hand and need only its
coefficients, its primed state and its centre gain, which are a few lines of
algebra. The tests check each against :func:`scipy.signal.butter`,
:func:`scipy.signal.lfilter_zi` and :func:`scipy.signal.freqz`. Only the
lock-in's designs (a high-pass and a higher-order low-pass) and filtering
still use :mod:`scipy.signal` (:mod:`stmid.lbh.filters` imports it there).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError

__all__ = ["butterworth_bandpass", "steady_state", "gain_at"]


def butterworth_bandpass(fs_hz: float, f_lo_hz: float, f_hi_hz: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(b, a)`` (powers of ``z^-1``, ``a[0] = 1``) of the 2nd-order Butterworth
    band-pass whose digital -3 dB edges are ``f_lo_hz`` and ``f_hi_hz``.

    The analog prototype ``B s / (s^2 + B s + w0^2)`` has its edges at the
    pre-warped ``w_i = 2 fs tan(pi f_i / fs)`` (``B = w_hi - w_lo``,
    ``w0^2 = w_lo w_hi``); the bilinear transform ``s = K (1 - z^-1) / (1 + z^-1)``,
    ``K = 2 fs``, maps them back onto ``f_lo_hz`` and ``f_hi_hz`` exactly. This
    is ``scipy.signal.butter(1, (f_lo, f_hi), btype="bandpass", fs=fs)``.
    The width is formed as ``tan x - tan y = sin(x - y) / (cos x cos y)`` with
    ``x - y = pi (f_hi - f_lo) / fs``, which keeps the numerator's digits for
    a narrow band (the difference of the two tangents would not; the poles,
    in ``a2`` near 1, round as they would anyway).

    Raises
    ------
    InputError
        Unless ``0 < f_lo_hz < f_hi_hz < fs_hz / 2``.
    """
    if not (math.isfinite(fs_hz) and fs_hz > 0 and 0 < f_lo_hz < f_hi_hz < fs_hz / 2):
        raise InputError(f"band-pass edges {f_lo_hz!r}-{f_hi_hz!r} Hz at fs = {fs_hz!r} Hz",
                         expected="0 < f_lo < f_hi < fs / 2")
    k = 2.0 * fs_hz
    x_lo, x_hi = math.pi * f_lo_hz / fs_hz, math.pi * f_hi_hz / fs_hz
    w_lo, w_hi = k * math.tan(x_lo), k * math.tan(x_hi)
    # x_hi - x_lo from the edges' difference (exact in floating point for a band narrower than f_lo)
    bk = k * k * math.sin(math.pi * (f_hi_hz - f_lo_hz) / fs_hz) / (math.cos(x_hi) * math.cos(x_lo))
    w0_sq, k_sq = w_lo * w_hi, k * k
    a0 = k_sq + bk + w0_sq
    b = np.array([bk, 0.0, -bk]) / a0
    a = np.array([a0, 2.0 * (w0_sq - k_sq), k_sq - bk + w0_sq]) / a0
    return b, a


def steady_state(b: ArrayLike, a: ArrayLike) -> NDArray[np.float64]:
    """State of a direct-form II transposed filter after a unit
    input held forever: the ``zi`` of :func:`scipy.signal.lfilter_zi`.

    With input 1 the output is ``H(1) = sum(b) / sum(a)`` and the state
    recursion ``z_i = b_{i+1} x + z_{i+1} - a_{i+1} y`` stands still, so
    ``z_i = sum_{k > i} (b_k - a_k H(1))``: a reverse cumulative sum.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float) / a[0]
    a = a / a[0]
    n = max(b.size, a.size)
    b = np.pad(b, (0, n - b.size))
    a = np.pad(a, (0, n - a.size))
    h1 = b.sum() / a.sum()
    return np.cumsum((b - a * h1)[:0:-1])[::-1]


def gain_at(b: ArrayLike, a: ArrayLike, f_hz: float, fs_hz: float) -> float:
    """``|H(e^{j 2 pi f / fs})|`` of the digital filter ``b / a`` (powers of ``z^-1``)."""
    z_inv = np.exp(-2j * math.pi * f_hz / fs_hz)
    # np.polyval wants the highest power first: b0 + b1 z^-1 + ... is polyval(b[::-1], z^-1)
    num = np.polyval(np.asarray(b, dtype=float)[::-1], z_inv)
    den = np.polyval(np.asarray(a, dtype=float)[::-1], z_inv)
    return float(abs(num / den))
