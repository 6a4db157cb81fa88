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
    ``gamma`` and any slightly larger ``ki`` exceeds it.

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
    located at all. Missing when the phase never reaches -180 deg.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..model import ResonantModel
from ..units import TWO_PI
from .bounds import model_magnitude_bounds
from .controller import ControllerShape
from .search import brent_min
from .plant import PIMapWarning, PlantGrid, SparseGridWarning, model_phase_rad, some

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

#: A crossing whose bracket spans a larger phase step (deg) is flagged as unresolved.
MAX_PHASE_STEP_DEG = 45.0
#: Most steps of a crossing or peak search (each stops earlier at its tolerance).
_MAX_ITER = 60
#: Width in log w (i.e. relative in w) at which the search of a ringing peak
#: stops at the latest (it stops earlier once the value has converged, see
#: :func:`stmid.pimap.search.brent_min`); a crossing's bracket may go 1000
#: times narrower. Near the optimum the peak value varies with the square of
#: the offset, and |G_lp| at a crossing at most ~1/zeta times the offset, so
#: either is then exact to well below 1e-9 relative.
_LOG_W_TOL = 1e-9
#: Phase error (rad) at which a crossing counts as located: with the phase
#: turning by at least ~0.1 rad per unit of log w at a crossing, w is then exact
#: to ~1e-12 relative (where rounding of a large phase prevents it, the bracket
#: width decides).
_PHASE_TOL_RAD = 1e-13
#: Relative slack on the bounds of :func:`_may_set_minimum` (far above rounding).
_BOUND_SLACK = 1e-9
#: Cap on complex elements per chunk of the (n_wc, N) work arrays.
_CHUNK = 1_500_000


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


def _chunks(n_wc: int, n_w: int) -> list[slice]:
    step = max(1, _CHUNK // max(n_w, 1))
    return [slice(i, min(i + step, n_wc)) for i in range(0, n_wc, step)]


class _Loop:
    """``P`` and what the curves derive from it on the whole grid, for a
    chunk of corner frequencies: each array is computed once, when a curve
    first needs it, and shared by the others (one map evaluates ``P`` on the
    grid once, not once per curve)."""

    def __init__(self, plant: PlantGrid, shape: ControllerShape, wc: NDArray[np.float64]) -> None:
        self.plant, self.shape, self.wc = plant, shape, wc
        self._p: NDArray[np.complex128] | None = None
        self._phase: NDArray[np.float64] | None = None
        self._cp2: NDArray[np.float64] | None = None
        self._glp: NDArray[np.complex128] | None = None

    @property
    def p(self) -> NDArray[np.complex128]:
        """``P(j w; wc)``, shape (chunk, N)."""
        if self._p is None:
            self._p = self.shape.value(self.plant.w_rad_s[None, :], self.wc[:, None])
        return self._p

    @property
    def phase_rad(self) -> NDArray[np.float64]:
        """Continuous phase of ``G_lp = P G``, shape (chunk, N)."""
        if self._phase is None:
            p, php = self.shape.response(self.plant.w_rad_s[None, :], self.wc[:, None])
            if self._p is None:
                self._p = p
            self._phase = self.plant.phase_rad[None, :] + php
        return self._phase

    @property
    def cp2(self) -> NDArray[np.float64]:
        """``|C P|^2``."""
        if self._cp2 is None:
            p = self.p
            self._cp2 = self.plant.dc_gain**2 * (p.real**2 + p.imag**2)
        return self._cp2

    @property
    def glp(self) -> NDArray[np.complex128]:
        """``G_lp = P G``."""
        if self._glp is None:
            self._glp = self.p * self.plant.g[None, :]
        return self._glp


def _loops(plant: PlantGrid, shape: ControllerShape, wc_rad_s: NDArray[np.float64]) -> list[tuple[slice, _Loop]]:
    """The corner frequencies in chunks of at most ``_CHUNK`` grid values each."""
    return [(sl, _Loop(plant, shape, wc_rad_s[sl])) for sl in _chunks(wc_rad_s.size, plant.f_hz.size)]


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
    return r_min <= ki_grid * (1.0 + _BOUND_SLACK)


def ringing_curve(
    plant: PlantGrid, shape: ControllerShape, wc_rad_s: NDArray[np.float64], gamma: float
) -> RingingCurve:
    """``ki_ring(wc)`` (module doc), NaN where no ``ki`` rings.

    On measured data the infimum is over the grid. With a model, the
    ``_N_REFINE`` smallest local minima of ``r(w)`` in each row are refined
    between their neighbouring grid points by Brent's method on the exact
    model (:func:`~stmid.pimap.search.brent_min`, starting from the three
    grid values), so that closed-loop peaks sharper than the grid are not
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
    for sl, loop in _loops(plant, shape, wc_rad_s):
        ki[sl], fpk[sl] = _ringing_rows(loop, gamma)
    return RingingCurve(ki, fpk)


def _ringing_rows(loop: _Loop, gamma: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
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
    for sl, loop in _loops(head, shape, wc_rad_s):
        out[sl] = _bandwidth_rows(loop, band)
    return out


def _band_end(plant: PlantGrid, bandwidth_hz: float) -> int:
    """Number of grid points at or below ``bandwidth_hz`` (which must be one)."""
    if not np.any(np.isclose(plant.f_hz, bandwidth_hz, rtol=1e-12, atol=0.0)):
        raise InputError(f"the plant grid must contain the bandwidth frequency {bandwidth_hz:g} Hz")
    return int(np.count_nonzero(plant.f_hz <= bandwidth_hz * (1 + 1e-12)))


def _bandwidth_rows(loop: _Loop, band: int) -> NDArray[np.float64]:
    """``ki_bw`` of one chunk from the first ``band`` grid points (:func:`bandwidth_curve`)."""
    lower, upper = threshold_sets(loop.cp2[:, :band], loop.glp[:, :band], 1.0 / math.sqrt(2.0))
    lo = lower.max(axis=1)
    hi = upper.min(axis=1)
    return np.where(np.isfinite(lo) & (lo <= hi), lo, np.nan)


@dataclass(frozen=True)
class StabilityCurve:
    """``ki_stab(wc)``, the critical crossing frequency and unresolved crossings."""

    ki: NDArray[np.float64]
    f_crossing_hz: NDArray[np.float64]
    unresolved_hz: NDArray[np.float64]


def _crossings(phase: NDArray[np.float64]) -> tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.float64], NDArray[np.intp]]:
    """Brackets ``(row, j)`` where the phase crosses ``-pi + 2 pi m`` between
    columns ``j`` and ``j+1``; returns rows, columns, target phases, count of
    multiples crossed in the bracket."""
    n = np.floor((phase + np.pi) / TWO_PI)
    dn = np.diff(n, axis=1)
    rows, cols = np.nonzero(dn)
    m = np.maximum(n[rows, cols], n[rows, cols + 1])
    return rows, cols, TWO_PI * m - np.pi, np.abs(dn[rows, cols]).astype(np.intp)


def _refine(
    plant: PlantGrid,
    shape: ControllerShape,
    wc: NDArray[np.float64],
    w_lo: NDArray[np.float64],
    w_hi: NDArray[np.float64],
    target: NDArray[np.float64],
    phase_lo: NDArray[np.float64],
    phase_hi: NDArray[np.float64],
) -> NDArray[np.float64]:
    """Crossing w in each bracket ``[w_lo, w_hi]`` of the exact model phase,
    whose values at the ends, ``phase_lo`` and ``phase_hi``, the grid already holds.

    Regula falsi in log w with the Illinois modification (the kept end's
    function value is halved when the same end is kept twice), which keeps
    the bracket and converges superlinearly: about 8 evaluations instead of
    bisection's 40 for the same width. A step that is not strictly inside
    the bracket is replaced by the midpoint. Returns the end of the final
    bracket with the smaller phase error.
    """
    model = plant.model
    assert model is not None

    def f(lw: NDArray[np.float64]) -> NDArray[np.float64]:
        w = np.exp(lw)
        _, php = shape.response(w, wc)
        return model_phase_rad(model, w) + php - target

    a, b = np.log(w_lo), np.log(w_hi)
    fa, fb = phase_lo - target, phase_hi - target  # of opposite signs (or zero): a crossing in between
    ga, gb = fa.copy(), fb.copy()  # true values (fa, fb get halved)
    kept = np.zeros(a.shape, dtype=np.int8)  # +1: a moved last time, -1: b moved
    for _ in range(_MAX_ITER):
        active = (b - a > _LOG_W_TOL * 1e-3) & (np.minimum(np.abs(ga), np.abs(gb)) > _PHASE_TOL_RAD)
        if not active.any():
            break
        with np.errstate(invalid="ignore", divide="ignore"):
            x = (a * fb - b * fa) / (fb - fa)
        x = np.where((x > a) & (x < b), x, 0.5 * (a + b))
        fx = f(x)
        move_a = active & (np.sign(fx) == np.sign(ga))  # root in [x, b]
        move_b = active & ~move_a
        fb = np.where(move_a & (kept == 1), 0.5 * fb, fb)
        fa = np.where(move_b & (kept == -1), 0.5 * fa, fa)
        a, fa, ga = np.where(move_a, x, a), np.where(move_a, fx, fa), np.where(move_a, fx, ga)
        b, fb, gb = np.where(move_b, x, b), np.where(move_b, fx, fb), np.where(move_b, fx, gb)
        kept = np.where(move_a, 1, np.where(move_b, -1, kept)).astype(np.int8)
    return np.exp(np.where(np.abs(ga) <= np.abs(gb), a, b))


def _may_set_minimum(
    model: ResonantModel,
    shape: ControllerShape,
    wc: NDArray[np.float64],
    rows: NDArray[np.intp],
    w_lo: NDArray[np.float64],
    w_hi: NDArray[np.float64],
) -> NDArray[np.bool_]:
    """Crossing brackets ``[w_lo, w_hi]`` of rows ``rows`` that can hold the
    row's largest ``|G_lp|`` at a crossing (hence its ``ki_stab``).

    A bracket whose upper bound of ``|G_lp|`` (:mod:`stmid.pimap.bounds`) is
    below the largest lower bound among its row's brackets cannot: some
    other crossing of that row certainly reaches more. With notches (no
    bound on ``|P|``) every bracket is kept.
    """
    p_range = shape.magnitude_range(w_lo, w_hi, wc[rows])
    if p_range is None:
        return np.ones(rows.size, dtype=bool)
    g_lo, g_hi = model_magnitude_bounds(model, w_lo, w_hi)
    lower, upper = g_lo * p_range[0], g_hi * p_range[1]
    best = np.zeros(wc.size)
    np.maximum.at(best, rows, lower)
    return upper * (1.0 + _BOUND_SLACK) >= best[rows]


def stability_curve(
    plant: PlantGrid, shape: ControllerShape, wc_rad_s: NDArray[np.float64]
) -> StabilityCurve:
    """``ki_stab(wc)``: gain margin of ``G_lp`` over all -180 deg crossings.

    Parameters
    ----------
    plant
        Plant grid; with a model attached, crossings are refined exactly.
    shape
        Controller shape ``P``.
    wc_rad_s
        Corner frequencies, shape (M,), rad/s.

    Notes
    -----
    For measured data, crossings whose bracket spans more than
    ``MAX_PHASE_STEP_DEG`` of phase (or several multiples of 360 deg) and that
    decide ``ki_stab`` are returned in ``unresolved_hz``.
    """
    ki = np.full(wc_rad_s.shape, np.nan)
    fx = np.full(wc_rad_s.shape, np.nan)
    unresolved: list[float] = []
    for sl, loop in _loops(plant, shape, wc_rad_s):
        ki[sl], fx[sl], bad_hz = _stability_rows(loop)
        unresolved.extend(bad_hz.tolist())
    return StabilityCurve(ki, fx, np.unique(np.asarray(unresolved, dtype=float)))


def _stability_rows(loop: _Loop) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """``(ki_stab, f_crossing_hz, unresolved_hz)`` of one chunk (:func:`stability_curve`)."""
    plant, shape, wc = loop.plant, loop.shape, loop.wc
    w = plant.w_rad_s
    ki = np.full(wc.shape, np.nan)
    fx = np.full(wc.shape, np.nan)
    phase = loop.phase_rad
    rows, cols, target, mult = _crossings(phase)
    if rows.size == 0:
        return ki, fx, np.empty(0)
    if plant.model is not None:
        mag = np.zeros(rows.size)
        need = _may_set_minimum(plant.model, shape, wc, rows, w[cols], w[cols + 1])
        wx = np.sqrt(w[cols] * w[cols + 1])  # reported only where refined
        r, c = rows[need], cols[need]
        wx[need] = _refine(plant, shape, wc[r], w[c], w[c + 1], target[need], phase[r, c], phase[r, c + 1])
        gx = plant.exact_value(wx[need])
        px = shape.value(wx[need], wc[rows[need]])
        mag[need] = np.abs(gx * px)
    else:
        lw = np.log(w)
        ph0, ph1 = phase[rows, cols], phase[rows, cols + 1]
        t = (target - ph0) / (ph1 - ph0)
        glp = np.abs(loop.glp[rows, cols]), np.abs(loop.glp[rows, cols + 1])
        lm = np.log(glp[0]) + t * (np.log(glp[1]) - np.log(glp[0]))
        wx = np.exp(lw[cols] + t * (lw[cols + 1] - lw[cols]))
        mag = np.exp(lm)
    with np.errstate(divide="ignore"):
        cand = 1.0 / mag  # inf for the crossings skipped as unable to set the minimum
    # Smallest candidate of each row: sort by (row, candidate), keep the first.
    order = np.lexsort((cand, rows))
    first = np.ones(order.size, dtype=bool)
    first[1:] = rows[order][1:] != rows[order][:-1]
    sel = order[first]
    ki[rows[sel]] = cand[sel]
    fx[rows[sel]] = wx[sel] / TWO_PI
    if plant.model is not None:
        return ki, fx, np.empty(0)
    step = np.abs(phase[rows[sel], cols[sel] + 1] - phase[rows[sel], cols[sel]])
    bad = (step > math.radians(MAX_PHASE_STEP_DEG)) | (mult[sel] > 1)
    return ki, fx, wx[sel][bad] / TWO_PI


def map_rows(
    plant: PlantGrid,
    shape: ControllerShape,
    wc_rad_s: NDArray[np.float64],
    *,
    gammas: tuple[float, ...],
    bandwidth_hz: float,
) -> tuple[StabilityCurve, tuple[RingingCurve, ...], NDArray[np.float64]]:
    """:func:`stability_curve`, :func:`ringing_curve` at each of ``gammas`` and
    :func:`bandwidth_curve` together, the same values, with ``P`` and ``G_lp``
    on the grid computed once per chunk of corner frequencies for all of them."""
    band = _band_end(plant, bandwidth_hz)
    n = wc_rad_s.size
    ki, fx = np.full(n, np.nan), np.full(n, np.nan)
    rings = [(np.full(n, np.nan), np.full(n, np.nan)) for _ in gammas]
    bw = np.full(n, np.nan)
    unresolved: list[float] = []
    for sl, loop in _loops(plant, shape, wc_rad_s):
        ki[sl], fx[sl], bad_hz = _stability_rows(loop)
        unresolved.extend(bad_hz.tolist())
        for (r_ki, r_f), gamma in zip(rings, gammas):
            r_ki[sl], r_f[sl] = _ringing_rows(loop, gamma)
        bw[sl] = _bandwidth_rows(loop, band)
    stab = StabilityCurve(ki, fx, np.unique(np.asarray(unresolved, dtype=float)))
    return stab, tuple(RingingCurve(*r) for r in rings), bw


def warn_unresolved(name: str, unresolved_hz: NDArray[np.float64], *, stacklevel: int) -> None:
    """Issue one :class:`SparseGridWarning` listing unresolved crossings."""
    if unresolved_hz.size == 0:
        return
    warnings.warn(
        f"{name}: data too sparse to resolve the -180 deg crossing near "
        f"{some([f'{f:.4g} Hz' for f in unresolved_hz], 5)} "
        f"(phase step > {MAX_PHASE_STEP_DEG:g} deg between neighbouring points); "
        "ki_stability there is interpolated",
        SparseGridWarning,
        stacklevel=stacklevel + 1,
    )


def warn_unknown_stability(name: str, f_max_hz: float, wc_rad_s: NDArray[np.float64], n_wc: int, *, stacklevel: int) -> None:
    """Issue one :class:`SparseGridWarning` when a measured FRD ends before the
    -180 deg crossing that would set ``ki_stability`` at some ``wc``."""
    if wc_rad_s.size == 0:
        return
    warnings.warn(
        f"{name}: ki_stability cannot be determined within the measured band (no -180 deg crossing up to "
        f"{f_max_hz:.4g} Hz) at {wc_rad_s.size} of {n_wc} wc values ({wc_rad_s.min():.3g}-{wc_rad_s.max():.3g} rad/s): "
        "the stability limit is unknown there and no ki is admissible; measure to higher frequencies or map a "
        "fitted model",
        SparseGridWarning,
        stacklevel=stacklevel + 1,
    )
