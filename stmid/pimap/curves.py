"""Exact per-frequency computation of the PI map curves (SPEC §5, seed §3.4).

For ``K = ki P(jw; wc)`` (``P = 1/s + 1/wc`` in the seed, eq. 3.17), the loop
is ``L = ki G_lp`` with ``G_lp = P G`` (eq. 3.18) and the imaging function is
``G_img = C K / (1 + K G)`` (eq. 3.19), ``G_img(0) = 1``.

Threshold sets
    At one frequency ``|G_img| > gamma`` reads ``ki^2 |C P|^2 > gamma^2
    |1 + ki G_lp|^2``, i.e. ``A ki^2 + B ki + D > 0`` with
    ``A = |C P|^2 - gamma^2 |G_lp|^2``, ``B = -2 gamma^2 Re G_lp`` and
    ``D = -gamma^2 < 0``. Its positive solutions form ``(r, inf)`` when
    ``A > 0``, a bounded interval ``(r1, r2)`` when ``A < 0``, ``B > 0`` and
    the discriminant is positive, and nothing otherwise. Over a frequency
    grid these per-point sets give the curves in closed form, vectorised over
    ``wc`` and ``w`` (no search over ``ki``).

``ki_ring(wc)``
    ``inf {ki > 0 : max_grid |G_img(jw)| > gamma}``: the union of the per-point
    sets need not be an interval starting at a threshold (a peak may rise above
    ``gamma`` and fall again as ``ki`` grows), so the curve is defined as the
    infimum of that union, ``min_w r(w)``. At that ``ki`` the peak equals
    ``gamma`` and any slightly larger ``ki`` exceeds it. With a model, the
    grid's smallest local minima of ``r`` whose bound (``r >= gamma / (|P|
    (|C| + gamma |G|))``) lets them set the minimum are refined off the grid.

``ki_bw(wc)``
    ``inf {ki > 0 : |G_img(jw)| >= 1/sqrt(2) for every grid w <= w_bw}``, i.e.
    the smallest ``ki`` whose first -3 dB crossing is at or above the requested
    bandwidth (the grid must contain ``w_bw``). Missing when that set is empty.

``ki_stab(wc)``
    ``min 1/|G_lp(jw_k)|`` over every crossing ``w_k`` of the unwrapped loop
    phase through ``-180 deg (mod 360)``; crossings are located between grid
    points by linear interpolation of phase and log-magnitude in log-frequency
    (measured data) or, for models, located on the exact model phase (regula
    falsi, to ~1e-12 in w); a model's crossings whose bound on ``|G_lp|``
    (:mod:`stmid.pimap.bounds`) shows they cannot give the minimum are not
    located at all. Missing when the phase never reaches -180 deg
    (:mod:`stmid.pimap.stability`).

All curves of one map start from ``P`` on the grid, computed once per chunk
of corner frequencies (:mod:`stmid.pimap.loopgrid`, :func:`map_rows`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..units import TWO_PI
from .bounds import BOUND_SLACK, model_magnitude_bounds
from .controller import ControllerShape
from .loopgrid import LoopGrid, loop_chunks
from .plant import PIMapWarning, PlantGrid, SparseGridWarning
from .search import brent_min
from .stability import StabilityCurve, stability_curve, stability_rows

__all__ = [
    "PIMapWarning",
    "SparseGridWarning",
    "threshold_sets",
    "stability_curve",
    "ringing_curve",
    "bandwidth_curve",
    "map_rows",
    "StabilityCurve",
    "RingingCurve",
]

#: Most steps of a ringing peak search (it stops earlier at its tolerance).
_MAX_ITER = 60
#: Width in log w (i.e. relative in w) at which the search of a ringing peak
#: stops at the latest (it stops earlier once the value has converged, see
#: :func:`stmid.pimap.search.brent_min`). Near the optimum the peak value
#: varies with the square of the offset, so it is then exact to well below
#: 1e-9 relative.
_LOG_W_TOL = 1e-9


def threshold_sets(
    cp2: NDArray[np.float64], glp: NDArray[np.complex128], gamma: float, *, with_upper: bool = True
) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
    """Per-frequency sets ``{ki > 0 : |G_img| > gamma}`` as ``(lower, upper)``.

    Parameters
    ----------
    cp2
        ``|C P(jw)|^2``, any shape.
    glp
        ``G_lp(jw) = P G``, same shape.
    gamma
        Threshold on ``|G_img|`` (linear, > 0).
    with_upper
        Also return the upper ends (the ringing curve needs only the lower).

    Returns
    -------
    lower, upper
        The set is the open interval ``(lower, upper)``; ``upper = inf`` when
        unbounded; ``lower = inf`` and ``upper = -inf`` when the set is empty.
        ``upper`` is None without ``with_upper``.

    Notes
    -----
    Written with in-place array operations (the (n_wc, N) arrays of a map
    are large): the arithmetic, and so every value, is that of the module
    docstring's quadratic, ``A = |C P|^2 - gamma^2 |G_lp|^2``,
    ``B = -2 gamma^2 Re G_lp``, roots from ``q = -(B + sign(B) sqrt(B^2 + 4 A gamma^2)) / 2``.
    """
    g2 = gamma * gamma
    re, im = glp.real, glp.imag
    a = re * re
    a += im * im
    a *= g2
    np.subtract(cp2, a, out=a)  # A
    b = re * (-2.0 * g2)  # B
    disc = b * b
    t = 4.0 * a
    t *= g2
    disc += t
    ok = a > 0
    ok |= (b > 0) & (disc >= 0)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        np.maximum(disc, 0.0, out=t)
        np.sqrt(t, out=t)  # sqrt of the discriminant
        q = np.copysign(t, b, out=t)
        q += b
        q *= -0.5
        ra = np.divide(-g2, q)
        rb = np.divide(q, a, out=q)
        pos = a > 0
        lower = np.where(pos, np.maximum(ra, rb), np.minimum(ra, rb))
        upper = np.where(pos, np.inf, np.maximum(ra, rb)) if with_upper else None
    np.copyto(lower, np.inf, where=~ok)
    if upper is not None:
        np.copyto(upper, -np.inf, where=~ok)
    # A == 0 exactly: linear, ki > gamma^2 / B (ra), unbounded above.
    lin = ok & (a == 0)
    if lin.any():
        lower[lin] = ra[lin]
        if upper is not None:
            upper[lin] = np.inf
    return lower, upper


def _lower_at(
    plant: PlantGrid, shape: ControllerShape, w: NDArray[np.float64], wc: NDArray[np.float64], gamma: float
) -> NDArray[np.float64]:
    """Lower end of the per-frequency threshold set at arbitrary ``w`` (models)."""
    g = plant.exact_value(w)
    p = shape.value(w, wc)
    lower, _ = threshold_sets(plant.dc_gain**2 * (p.real**2 + p.imag**2), p * g, gamma, with_upper=False)
    return lower


@dataclass(frozen=True)
class RingingCurve:
    """``ki`` where ``max |G_img|`` first exceeds ``gamma`` and the peak frequency."""

    ki: NDArray[np.float64]
    f_peak_hz: NDArray[np.float64]


#: Local minima of the per-frequency lower ends refined off the grid (models).
_N_REFINE = 3


def _smallest_local_minima(lower: NDArray[np.float64], n: int) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """``(rows, cols)`` of the ``n`` smallest finite grid local minima of each
    row of ``lower`` (interior points not above either neighbour)."""
    inner = lower[:, 1:-1]
    loc = (inner <= lower[:, :-2]) & (inner <= lower[:, 2:]) & np.isfinite(inner)
    rr, cc = np.nonzero(loc)
    cc += 1
    order = np.lexsort((lower[rr, cc], rr))  # by row, then by value
    rr, cc = rr[order], cc[order]
    rank = np.arange(rr.size) - np.searchsorted(rr, rr, side="left")
    keep = rank < n
    return rr[keep], cc[keep]


def _peak_may_set_minimum(
    plant: PlantGrid,
    shape: ControllerShape,
    wc: NDArray[np.float64],
    w_lo: NDArray[np.float64],
    w_hi: NDArray[np.float64],
    gamma: float,
    ki_grid: NDArray[np.float64],
) -> NDArray[np.bool_]:
    """Brackets ``[w_lo, w_hi]`` whose ringing threshold ``r(w)`` can fall
    below ``ki_grid`` (the smallest grid value of its row, which the row's
    ``ki_ring`` does not exceed).

    From ``|1 + ki G_lp| >= 1 - ki |G_lp|``, ``|G_img| > gamma`` needs
    ``ki (|C P| + gamma |G_lp|) > gamma``, so ``r(w) >= gamma / (|P| (|C| +
    gamma |G|))``, and over the bracket at least that with the largest
    ``|P|`` and ``|G|`` there (:mod:`stmid.pimap.bounds`). With notches (no
    bound on ``|P|``) every bracket is kept.
    """
    p_range = shape.magnitude_range(w_lo, w_hi, wc)
    if p_range is None:
        return np.ones(wc.size, dtype=bool)
    _, g_hi = model_magnitude_bounds(plant.model, w_lo, w_hi)
    with np.errstate(divide="ignore", over="ignore"):
        r_min = gamma / (p_range[1] * (plant.dc_gain + gamma * g_hi))
    return r_min <= ki_grid * (1.0 + BOUND_SLACK)


def ringing_curve(
    plant: PlantGrid, shape: ControllerShape, wc_rad_s: NDArray[np.float64], gamma: float
) -> RingingCurve:
    """``ki_ring(wc)`` (module doc), NaN where no ``ki`` rings.

    On measured data the infimum is over the grid. With a model, the
    ``_N_REFINE`` smallest local minima of ``r(w)`` in each row, unless a
    bound shows they cannot beat the row's grid minimum
    (:func:`_peak_may_set_minimum`), are refined between their neighbouring
    grid points by Brent's method on the exact model
    (:func:`~stmid.pimap.search.brent_min`, starting from the three grid
    values), so that closed-loop peaks sharper than the grid are not
    under-estimated.

    Parameters
    ----------
    plant
        Plant grid (N points).
    shape
        Controller shape ``P``.
    wc_rad_s
        Corner frequencies, shape (M,), rad/s.
    gamma
        Threshold on ``|G_img|`` relative to its DC value 1 (linear).
    """
    ki = np.full(wc_rad_s.shape, np.nan)
    fpk = np.full(wc_rad_s.shape, np.nan)
    for sl, loop in loop_chunks(plant, shape, wc_rad_s):
        ki[sl], fpk[sl] = _ringing_rows(loop, gamma)
    return RingingCurve(ki, fpk)


def _ringing_rows(loop: LoopGrid, gamma: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(ki_ring, f_peak_hz)`` of one chunk (:func:`ringing_curve`)."""
    plant, shape, wc = loop.plant, loop.shape, loop.wc
    w = plant.w_rad_s
    lower, _ = threshold_sets(loop.cp2, loop.glp, gamma, with_upper=False)
    rows = np.arange(lower.shape[0])
    k = np.argmin(lower, axis=1)
    best = lower[rows, k]
    wbest = w[k]
    if plant.model is not None and w.size >= 3:
        rr, cc = _smallest_local_minima(lower, _N_REFINE)
        use = _peak_may_set_minimum(plant, shape, wc[rr], w[cc - 1], w[cc + 1], gamma, best[rr])
        rr, cc = rr[use], cc[use]
        if rr.size:
            lw = np.log(w)
            wcr = wc[rr]
            x, val = brent_min(
                lambda lx: _lower_at(plant, shape, np.exp(lx), wcr, gamma),
                lw[cc - 1], lw[cc], lw[cc + 1], lower[rr, cc - 1], lower[rr, cc], lower[rr, cc + 1],
                tol=_LOG_W_TOL, max_iter=_MAX_ITER,
            )
            row_min = np.full(rows.size, np.inf)
            np.minimum.at(row_min, rr, val)
            at_min = val == row_min[rr]
            x_min = np.full(rows.size, np.nan)
            x_min[rr[at_min]] = x[at_min]
            upd = row_min < best
            best = np.where(upd, row_min, best)
            wbest = np.where(upd, np.exp(x_min), wbest)
    found = np.isfinite(best)
    return np.where(found, best, np.nan), np.where(found, wbest / TWO_PI, np.nan)


def bandwidth_curve(
    plant: PlantGrid, shape: ControllerShape, wc_rad_s: NDArray[np.float64], bandwidth_hz: float
) -> NDArray[np.float64]:
    """``ki_bw(wc)`` (module doc), NaN where the bandwidth is unreachable.

    ``plant`` must contain ``bandwidth_hz`` as a grid point
    (:meth:`PlantGrid.with_point`).
    """
    band = _band_end(plant, bandwidth_hz)
    out = np.full(wc_rad_s.shape, np.nan)
    head = replace(plant, f_hz=plant.f_hz[:band], g=plant.g[:band], phase_rad=plant.phase_rad[:band])
    for sl, loop in loop_chunks(head, shape, wc_rad_s):
        out[sl] = _bandwidth_rows(loop, band)
    return out


def _band_end(plant: PlantGrid, bandwidth_hz: float) -> int:
    """Number of grid points at or below ``bandwidth_hz`` (which must be one)."""
    if not np.any(np.isclose(plant.f_hz, bandwidth_hz, rtol=1e-12, atol=0.0)):
        raise InputError(f"the plant grid must contain the bandwidth frequency {bandwidth_hz:g} Hz")
    return int(np.count_nonzero(plant.f_hz <= bandwidth_hz * (1 + 1e-12)))


def _bandwidth_rows(loop: LoopGrid, band: int) -> NDArray[np.float64]:
    """``ki_bw`` of one chunk from the first ``band`` grid points (:func:`bandwidth_curve`)."""
    lower, upper = threshold_sets(loop.cp2[:, :band], loop.glp[:, :band], 1.0 / math.sqrt(2.0))
    lo = lower.max(axis=1)
    hi = upper.min(axis=1)
    return np.where(np.isfinite(lo) & (lo <= hi), lo, np.nan)


def map_rows(
    plant: PlantGrid,
    shape: ControllerShape,
    wc_rad_s: NDArray[np.float64],
    *,
    gammas: tuple[float, ...],
    bandwidth_hz: float | None = None,
) -> tuple[StabilityCurve, tuple[RingingCurve, ...], NDArray[np.float64] | None]:
    """:func:`stability_curve`, :func:`ringing_curve` at each of ``gammas`` and
    (given ``bandwidth_hz``) :func:`bandwidth_curve` together, the same
    values, with ``P`` and ``G_lp`` on the grid computed once per chunk of
    corner frequencies for all of them; without ``bandwidth_hz`` the third
    result is None."""
    band = _band_end(plant, bandwidth_hz) if bandwidth_hz is not None else None
    n = wc_rad_s.size
    ki, fx = np.full(n, np.nan), np.full(n, np.nan)
    rings = [(np.full(n, np.nan), np.full(n, np.nan)) for _ in gammas]
    bw = np.full(n, np.nan) if band is not None else None
    unresolved: list[float] = []
    for sl, loop in loop_chunks(plant, shape, wc_rad_s):
        ki[sl], fx[sl], bad_hz = stability_rows(loop)
        unresolved.extend(bad_hz.tolist())
        for (r_ki, r_f), gamma in zip(rings, gammas):
            r_ki[sl], r_f[sl] = _ringing_rows(loop, gamma)
        if bw is not None:
            bw[sl] = _bandwidth_rows(loop, band)
    stab = StabilityCurve(ki, fx, np.unique(np.asarray(unresolved, dtype=float)))
    return stab, tuple(RingingCurve(*r) for r in rings), bw
