"""Rigorous bounds of the loop magnitude over a frequency interval (models).

Used to skip work that cannot change a PI map: a -180 deg
crossing of ``G_lp = P G`` inside ``[w_lo, w_hi]`` has
``|G_lp| <= max |P| max |G|`` there, so when that bound is below what another
crossing of the same ``wc`` is guaranteed to reach (``min |P| min |G|`` over
its own bracket), it cannot set ``ki_stab = min 1/|G_lp|`` and need not be
located exactly.

The bounds follow from the factored model of SPEC §3, one factor at a time
(the delay has modulus 1):

* real zero or pole at ``f``: ``|1 + j w / (2 pi f)|`` increases with ``w``;
* complex pair ``(f, zeta)``: ``|Q(j w)|^2 = (1 - u)^2 + 4 zeta^2 u`` with
  ``u = (w / 2 pi f)^2`` falls until ``u* = 1 - 2 zeta^2`` and rises after,
  so its maximum over an interval is at an end and its minimum is at an end
  or, when ``u*`` lies inside, ``4 zeta^2 (1 - zeta^2)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..model import Pair, ResonantModel
from ..units import TWO_PI

__all__ = ["model_magnitude_bounds", "BOUND_SLACK"]

#: Relative slack with which a bound is compared against a value that would
#: rule a bracket out (far above rounding, far below any tolerance of a map).
BOUND_SLACK = 1e-9


def _real_factor(w: NDArray[np.float64], f_hz: float) -> NDArray[np.float64]:
    """``|1 + j w / (2 pi f)|`` (the same for a left- or right-half-plane root)."""
    return np.hypot(1.0, w / (TWO_PI * f_hz))


def _pair_range(pair: Pair, w_lo: NDArray[np.float64], w_hi: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Smallest and largest ``|Q(j w)|`` of ``pair`` over ``[w_lo, w_hi]``."""
    z2 = pair.damping * pair.damping
    u_lo = (w_lo / (TWO_PI * pair.hz)) ** 2
    u_hi = (w_hi / (TWO_PI * pair.hz)) ** 2
    q2_lo = (1.0 - u_lo) ** 2 + 4.0 * z2 * u_lo
    q2_hi = (1.0 - u_hi) ** 2 + 4.0 * z2 * u_hi
    u_star = 1.0 - 2.0 * z2
    inside = (u_lo < u_star) & (u_star < u_hi)
    q2_min = np.where(inside, 4.0 * z2 * (1.0 - z2), np.minimum(q2_lo, q2_hi))
    return np.sqrt(q2_min), np.sqrt(np.maximum(q2_lo, q2_hi))


def model_magnitude_bounds(
    model: ResonantModel, w_lo: NDArray[np.float64], w_hi: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(lower, upper)`` with ``lower <= |G(j w)| <= upper`` for every ``w`` in
    ``[w_lo, w_hi]`` (rad/s, ``0 <= w_lo <= w_hi``, arrays of one shape).

    Exact at the ends of a degenerate interval ``w_lo = w_hi`` up to rounding;
    the bounds are products of per-factor extremes, so they are not tight
    when several factors vary much across the interval (a wide interval).
    """
    w_lo = np.asarray(w_lo, dtype=float)
    w_hi = np.asarray(w_hi, dtype=float)
    lower = np.full(w_lo.shape, abs(model.dc_gain))
    upper = lower.copy()
    for f in model.real_zeros_hz:
        lower = lower * _real_factor(w_lo, f)
        upper = upper * _real_factor(w_hi, f)
    for f in model.real_poles_hz:
        lower = lower / _real_factor(w_hi, f)
        upper = upper / _real_factor(w_lo, f)
    for pair in model.zero_pairs:
        q_min, q_max = _pair_range(pair, w_lo, w_hi)
        lower = lower * q_min
        upper = upper * q_max
    for pair in model.pole_pairs:
        q_min, q_max = _pair_range(pair, w_lo, w_hi)
        with np.errstate(divide="ignore"):
            lower = lower / q_max
            upper = upper / q_min
    return lower, upper
