"""The stability curve ``ki_stab(wc)`` of a PI map (SPEC §5, seed §3.4).

``ki_stab(wc) = min 1/|G_lp(jw_k)|`` over every crossing ``w_k`` of the
unwrapped loop phase through ``-180 deg (mod 360)``. On measured data the
crossings are interpolated between grid points (phase and log-magnitude
linear in log-frequency); with a model they are located on the exact model
phase by vectorised Illinois regula falsi, and only the crossings whose bound
on ``|G_lp|`` (:mod:`stmid.pimap.bounds`) lets them set the minimum are
located at all.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..model import ResonantModel
from ..units import TWO_PI
from .bounds import BOUND_SLACK, model_magnitude_bounds
from .controller import ControllerShape
from .loopgrid import LoopGrid, loop_chunks
from .plant import PlantGrid, SparseGridWarning, model_phase_rad, some

__all__ = [
    "StabilityCurve",
    "stability_curve",
    "stability_rows",
    "warn_unresolved",
    "warn_unknown_stability",
    "MAX_PHASE_STEP_DEG",
]

#: A crossing whose bracket spans a larger phase step (deg) is flagged as unresolved.
MAX_PHASE_STEP_DEG = 45.0
#: Most steps of a crossing search (each stops earlier at its tolerance).
_MAX_ITER = 60
#: Width in log w (i.e. relative in w) at which a crossing's bracket counts
#: as located: |G_lp| at a crossing moves at most ~1/zeta times the offset,
#: so it is then exact to well below 1e-9 relative.
_LOG_W_TOL = 1e-12
#: Phase error (rad) at which a crossing counts as located: with the phase
#: turning by at least ~0.1 rad per unit of log w at a crossing, w is then exact
#: to ~1e-12 relative (where rounding of a large phase prevents it, the bracket
#: width decides).
_PHASE_TOL_RAD = 1e-13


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
        active = (b - a > _LOG_W_TOL) & (np.minimum(np.abs(ga), np.abs(gb)) > _PHASE_TOL_RAD)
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
    return upper * (1.0 + BOUND_SLACK) >= best[rows]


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
    for sl, loop in loop_chunks(plant, shape, wc_rad_s):
        ki[sl], fx[sl], bad_hz = stability_rows(loop)
        unresolved.extend(bad_hz.tolist())
    return StabilityCurve(ki, fx, np.unique(np.asarray(unresolved, dtype=float)))


def stability_rows(loop: LoopGrid) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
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


def warn_unresolved(name: str, unresolved_hz: NDArray[np.float64], *, stacklevel: int) -> None:
    """Issue one :class:`SparseGridWarning` listing unresolved crossings."""
    if unresolved_hz.size == 0:
        return
    # one crossing per wc row, a hair apart: each frequency once, as printed
    shown = list(dict.fromkeys(f"{f:.4g} Hz" for f in np.sort(unresolved_hz)))
    warnings.warn(
        f"{name}: data too sparse to resolve the -180 deg crossing near "
        f"{some(shown, 5)} "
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
