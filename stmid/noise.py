"""Noise level of a response that carries no variances, from the data alone.

The local polynomial method (LPM) of Pintelon & Schoukens (*System
Identification: A Frequency Domain Approach*, 2nd ed., Wiley 2012, ch. 7) and
its rational variant (LRM, McKelvey & Guérin, IFAC SYSID 2012): a frequency
response is smooth over a few neighbouring frequencies, its noise is not. Over
a window of ``m`` neighbouring points around each frequency ``f_k`` fit

* **polynomial**: ``h(f) ~ sum_{i<=2} b_i u^i`` (``q = 3`` complex parameters),
* **rational**: ``h(f) ~ (b_0 + b_1 u + b_2 u^2) / (1 + a_1 u + a_2 u^2)``
  (``q = 5``; linearised as ``h A - B = 0``, Levy's form, residuals divided
  by ``A`` again), which also follows a lightly damped pole pair inside the
  window,

with ``u = (f - f_k) / span`` the offset in the window's own scale (so log,
linear and banded grids are all handled alike; windows at the band edges are
shifted inwards, not shortened). With independent circular noise of complex
variance ``sigma^2`` constant over the window, the residual sum of squares
``S`` satisfies ``E S = (m - q) sigma^2``: ``s^2 = S / (m - q)`` is an unbiased
estimate with ``nu = 2 (m - q)`` real degrees of freedom
(``2 S / sigma^2 ~ chi2(nu)``).

Choice per window: the polynomial estimate, unless its residual exceeds the
rational one's by more than :data:`RATIONAL_SWITCH` (a resonance the
quadratic cannot follow: then the polynomial ``s^2`` is bias, not noise).

Per-point value: the window estimates, each divided by the median of its
``chi2(nu)/nu`` law, go through a running median over ``m`` windows. A window
whose local model still fails (a pair between grid points) then cannot
inflate its neighbours, and the median-unbiased scaling keeps the result an
estimate of the variance itself. The dof reported per point are those of the
window it rests on (the running median only adds to them).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .errors import InputError
from .frd import FrequencyResponse

__all__ = ["NoiseEstimate", "local_noise", "clip_relative_variance", "WINDOW_POINTS", "RATIONAL_SWITCH"]

#: Points per local window (odd): 11 leaves 8 complex (16 real) dof to the
#: polynomial and 6 complex (12 real) to the rational model.
WINDOW_POINTS = 11
#: The rational window is taken when the polynomial residual variance exceeds
#: the rational one by this factor. Two estimates of one variance with 16 and
#: 12 real dof differ by this much by chance in about 3 % of windows, so the
#: choice rarely picks the smaller of two good estimates (which would bias the
#: variance low); a resonance inside the window gives ratios of 10-1000.
RATIONAL_SWITCH = 3.0
_POLY_PARAMS = 3
_RATIONAL_PARAMS = 5
#: Sanathanan-Koerner re-weightings of the local rational fit.
_SK_STEPS = 2
#: Floor of the local rational fit's denominator (1 at the window's centre) in the
#: Sanathanan-Koerner weights; a fit whose denominator comes this close to a pole in the
#: window is not used (the polynomial estimate is kept).
_DEN_FLOOR = 1e-3


@dataclass(frozen=True)
class NoiseEstimate:
    """Per-point noise of a response, estimated from the data (see module).

    Attributes
    ----------
    variance
        Complex-value variance ``E|h_k - H(f_k)|^2`` per point (units of ``|h|^2``).
    dof
        Real degrees of freedom of the window each value rests on.
    rational
        True where the window used the local rational model.
    window
        Points per window.
    """

    variance: NDArray[np.float64]
    dof: NDArray[np.int64]
    rational: NDArray[np.bool_]
    window: int

    def relative_rms(self, g: FrequencyResponse) -> float:
        """Median of ``sqrt(var_k / 2) / |h_k|`` over the points of ``g``: the
        noise of each of ``ln|h|`` (nepers) and the phase (radians)."""
        return float(np.median(np.sqrt(self.variance / 2.0) / np.abs(g.h)))

    def describe(self) -> str:
        """One line for reports: the method and the degrees of freedom."""
        what = "local polynomial"
        if self.rational.any():
            what += ", local rational near resonances"
        return f"estimated from the data ({what}, {int(np.median(self.dof))} dof)"


def _windows(n: int, m: int) -> NDArray[np.int64]:
    """Index matrix (n, m): the ``m`` consecutive points around each point,
    shifted inwards at the ends."""
    start = np.clip(np.arange(n) - m // 2, 0, n - m)
    return start[:, None] + np.arange(m)[None, :]


def _residual_ss(a: NDArray[np.complex128], y: NDArray[np.complex128]) -> tuple[NDArray, NDArray]:
    """Batched least squares ``min |a x - y|``: residual vectors and the
    solutions, for stacks ``a`` (n, m, q), ``y`` (n, m)."""
    q, r = np.linalg.qr(a)
    x = np.linalg.solve(r, np.einsum("nmq,nm->nq", q.conj(), y)[..., None])[..., 0]
    return y - np.einsum("nmq,nq->nm", a, x), x


#: Windows estimated at a time: the stacks of a window's models are
#: (windows, points, parameters) complex arrays, about 6 GB for a million points
#: at once; in chunks the peak stays near 100 MB. Each window's numbers are the
#: same either way (every operation acts on one window's rows).
WINDOW_CHUNK = 20_000


def _window_estimates(f_hz: NDArray[np.float64], h: NDArray[np.complex128], m: int):
    """Per window (one per point): the residual variance of the chosen local
    model, its real dof, and whether the rational model was chosen."""
    idx = _windows(f_hz.size, m)
    parts = [_chunk_estimates(f_hz[idx[a:a + WINDOW_CHUNK]], h[idx[a:a + WINDOW_CHUNK]], f_hz[a:a + WINDOW_CHUNK], m)
             for a in range(0, idx.shape[0], WINDOW_CHUNK)]
    return tuple(np.concatenate(col) for col in zip(*parts))


def _chunk_estimates(fw: NDArray[np.float64], yw: NDArray[np.complex128], f_centre: NDArray[np.float64], m: int):
    """:func:`_window_estimates` for the windows ``fw``, ``yw`` (rows) centred
    on ``f_centre``."""
    span = fw[:, -1] - fw[:, 0]
    u = (fw - f_centre[:, None]) / span[:, None]
    # per-window scale so that both models see O(1) numbers
    scale = np.sqrt(np.mean(np.abs(yw) ** 2, axis=1))
    scale[scale == 0] = 1.0
    y = yw / scale[:, None]
    powers = np.stack([np.ones_like(u), u, u * u], axis=-1).astype(complex)
    r_poly, _ = _residual_ss(powers, y)
    s2_poly = np.sum(np.abs(r_poly) ** 2, axis=1) / (m - _POLY_PARAMS)
    a_rat = np.concatenate([powers, -y[..., None] * powers[..., 1:]], axis=-1)
    with np.errstate(all="ignore"):
        # Levy's linearised fit, then Sanathanan-Koerner re-weighting by the
        # previous denominator so that the residual is that of h - B/A itself
        wt = np.ones(u.shape)
        for _ in range(_SK_STEPS + 1):
            _, x = _residual_ss(wt[..., None] * a_rat, wt * y)
            den = 1.0 + x[:, 3:4] * u + x[:, 4:5] * u * u
            wt = 1.0 / np.maximum(np.abs(den), _DEN_FLOOR)
        r_rat = y - np.einsum("nmq,nq->nm", powers, x[:, :3]) / den
        s2_rat = np.sum(np.abs(r_rat) ** 2, axis=1) / (m - _RATIONAL_PARAMS)
    ok_rat = np.isfinite(s2_rat) & (np.min(np.abs(den), axis=1) > _DEN_FLOOR)
    use_rat = ok_rat & (s2_poly > RATIONAL_SWITCH * s2_rat)
    s2 = np.where(use_rat, s2_rat, s2_poly) * scale**2
    dof = np.where(use_rat, 2 * (m - _RATIONAL_PARAMS), 2 * (m - _POLY_PARAMS))
    return s2, dof.astype(np.int64), use_rat


def _chi2_median_over_nu(nu: NDArray[np.int64]) -> NDArray[np.float64]:
    """Median of ``chi2(nu) / nu`` (Wilson-Hilferty, accurate to 1e-3 for nu >= 4)."""
    nu = nu.astype(float)
    return (1.0 - 2.0 / (9.0 * nu)) ** 3


def local_noise(g: FrequencyResponse, *, window: int = WINDOW_POINTS) -> NoiseEstimate:
    """Per-point noise variance of ``g`` from its local smoothness (see module).

    Parameters
    ----------
    g
        Response, at least ``window`` points.
    window
        Points per local window (odd, >= 7).

    Returns
    -------
    NoiseEstimate

    Raises
    ------
    InputError
        Too few points, or a bad window.
    """
    if window < 7 or window % 2 == 0:
        raise InputError(f"window must be odd and >= 7, got {window}")
    n = len(g)
    if n < window:
        raise InputError(
            f"need >= {window} points to estimate the noise from the data, got {n}"
            + (f" ({g.name})" if g.name else "")
        )
    s2, dof, use_rat = _window_estimates(g.f_hz, g.h, window)
    s2_med = s2 / _chi2_median_over_nu(dof)
    smooth = _running_median(s2_med, window)
    floor = (np.finfo(float).eps * np.abs(g.h)) ** 2
    var = np.maximum(smooth, np.maximum(floor, np.finfo(float).tiny))
    return NoiseEstimate(variance=var, dof=dof, rational=use_rat, window=window)


def _running_median(x: NDArray[np.float64], m: int) -> NDArray[np.float64]:
    """Median over ``m`` consecutive values around each point (windows
    shifted inwards at the ends, like the local fits)."""
    idx = _windows(x.size, min(m, x.size))
    return np.median(x[idx], axis=1)


def clip_relative_variance(
    h: NDArray[np.complex128], variance: NDArray[np.float64], *, lo: float | None = None, hi: float | None = None
) -> NDArray[np.float64]:
    """``variance`` with the relative noise ``sqrt(var)/|h|`` kept within
    ``lo``-``hi`` times its median (either bound may be None).

    The one guard against a variance estimated from the data being trusted
    too far at single points: its tiny values where an export is smooth for
    systematic reasons, its large ones where the local models cannot follow
    crowded resonances (see the module docstring's limits).
    """
    mag = np.maximum(np.abs(h), np.finfo(float).tiny)
    rel = np.sqrt(variance) / mag
    med = max(float(np.median(rel)), np.finfo(float).tiny)
    rel = np.clip(rel, None if lo is None else lo * med, None if hi is None else hi * med)
    return (rel * mag) ** 2
