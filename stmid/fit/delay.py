"""Delay estimation (SPEC §4: "phase slope after removing the rational part,
or joint fit").

Two estimators, each returning a :class:`DelayEstimate`:

* :func:`delay_from_phase_slope` - weighted straight-line fit
  ``arg(h / R) = phi_0 - omega T`` of the unwrapped phase once a rational part
  ``R`` (e.g. a vector fit or a structured model without delay) is divided out;
  with no ``R`` it uses the top of the band, where a plant whose dynamics lie
  below the band has constant phase.
* :func:`estimate_delay` - joint: the ``T`` that minimises the weighted
  residual of a vector fit of ``h e^{sT}`` of a given order (a grid scan,
  then Brent's bounded search in the bracket, :func:`bounded_minimum`; poles
  warm-started from the previous ``T``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..frd import FrequencyResponse
from ..units import TWO_PI
from .vectfit import Asymptote, VectorFitResult, vector_fit

__all__ = ["DelayEstimate", "delay_from_phase_slope", "estimate_delay", "default_max_delay_s"]

DelayMethod = Literal["phase_slope", "joint"]


@dataclass(frozen=True)
class DelayEstimate:
    """A delay estimate.

    Attributes
    ----------
    delay_s
        Estimated delay ``T`` in seconds (>= 0 for ``joint``; the phase-slope
        estimate may be negative, meaning phase lead).
    std_s
        Standard deviation of ``delay_s`` in seconds, or None when unknown.
    method
        ``"phase_slope"`` or ``"joint"``.
    n_points
        Points used.
    rms_rel
        Relative rms residual of the fit that determined ``T`` (dimensionless;
        phase rms in radians for ``phase_slope``).
    vector_fit
        For ``joint``: the vector fit at the optimum, else None.
    """

    delay_s: float
    std_s: float | None
    method: DelayMethod
    n_points: int
    rms_rel: float
    vector_fit: VectorFitResult | None = None


def default_max_delay_s(f_max_hz: float) -> float:
    """Upper bound of the delay search: ten periods of the highest frequency."""
    return 10.0 / f_max_hz


def delay_from_phase_slope(
    g: FrequencyResponse,
    *,
    rational_h: ArrayLike | None = None,
    f_min_hz: float | None = None,
) -> DelayEstimate:
    """Delay from the slope of the unwrapped phase of ``g / rational_h``.

    Parameters
    ----------
    g
        Measured response.
    rational_h
        Delay-free rational part on ``g.f_hz`` to divide out (complex, shape
        (N,)); None fits the raw phase.
    f_min_hz
        Use only ``f >= f_min_hz``; default: the whole band when
        ``rational_h`` is given, else the upper half of the band in linear
        frequency (where the phase of a plant with in-band dynamics below it
        is nearly constant).

    Returns
    -------
    DelayEstimate
        ``T = -d(phase)/d(omega)``, weighted by the phase variance when ``g``
        has variances; ``std_s`` from the weighted regression.
    """
    h = np.asarray(g.h, complex)
    if rational_h is not None:
        r = np.asarray(rational_h, complex)
        if r.shape != h.shape:
            raise InputError(f"rational_h has shape {r.shape}, expected {h.shape}")
        if np.any(r == 0) or not np.all(np.isfinite(r)):
            raise InputError("rational_h must be finite and non-zero")
        h = h / r
    f = g.f_hz
    if f_min_hz is None:
        f_min_hz = float(f[0]) if rational_h is not None else 0.5 * float(f[-1])
    keep = f >= f_min_hz
    if np.count_nonzero(keep) < 3:
        raise InputError(f"phase-slope delay needs >= 3 points above {f_min_hz:g} Hz")
    w_rad = TWO_PI * f[keep]
    ph = np.unwrap(np.angle(h[keep]))
    if g.variance is not None:
        sig = np.sqrt(g.variance[keep] / 2.0) / np.abs(g.h[keep])
        wt = 1.0 / np.maximum(sig, 1e-12)
    else:
        wt = np.ones(w_rad.size)
    a = np.column_stack([np.ones_like(w_rad), -w_rad]) * wt[:, None]
    coef, *_ = np.linalg.lstsq(a, ph * wt, rcond=None)
    resid = ph - (coef[0] - coef[1] * w_rad)
    dof = max(w_rad.size - 2, 1)
    cov = np.linalg.pinv(a.T @ a)
    if g.variance is None:
        cov = cov * float(np.sum(resid**2) / dof)
    return DelayEstimate(
        delay_s=float(coef[1]),
        std_s=float(np.sqrt(max(cov[1, 1], 0.0))),
        method="phase_slope",
        n_points=int(w_rad.size),
        rms_rel=float(np.sqrt(np.mean(resid**2))),
    )


def estimate_delay(
    g: FrequencyResponse,
    *,
    n_poles: int,
    weights: ArrayLike | None = None,
    max_delay_s: float | None = None,
    asymptote: Asymptote = "constant",
    n_grid: int = 21,
    initial_poles_rad_s: ArrayLike | None = None,
    max_iterations: int = 10,
) -> DelayEstimate:
    """Joint delay: minimise the weighted vector-fit residual of ``h e^{sT}``
    over ``0 <= T <= max_delay_s``.

    A grid of ``n_grid`` delays (poles warm-started from the previous grid
    point) brackets the minimum; Brent's bounded search
    (:func:`bounded_minimum`) refines it to ``1e-3 max_delay_s``.

    Parameters
    ----------
    g
        Response to fit.
    n_poles
        Vector-fitting order used for the rational part.
    weights
        Per-point weights for :func:`~stmid.fit.vectfit.vector_fit`
        (default ``1/sigma`` when ``g`` has variances, else ``1/|h|``).
    max_delay_s
        Upper bound; default :func:`default_max_delay_s`.
    asymptote
        Passed to :func:`~stmid.fit.vectfit.vector_fit`.
    n_grid
        Grid size of the bracketing scan (>= 3).
    initial_poles_rad_s
        Starting poles for the first grid point.
    max_iterations
        Relocations of each vector fit (warm-started: a few suffice).

    Returns
    -------
    DelayEstimate
        ``std_s`` is None (see the structured fit for a delay uncertainty).
    """
    if n_grid < 3:
        raise InputError(f"n_grid must be >= 3, got {n_grid}")
    f = g.f_hz
    if weights is None:
        weights = default_weights(g)
    t_max = default_max_delay_s(float(f[-1])) if max_delay_s is None else float(max_delay_s)
    if not t_max > 0:
        raise InputError(f"max_delay_s must be > 0, got {max_delay_s!r}")
    state: dict[str, NDArray[np.complex128] | None] = {
        "poles": None if initial_poles_rad_s is None else np.asarray(initial_poles_rad_s, complex)
    }

    def run(t: float) -> VectorFitResult:
        vf = vector_fit(
            f,
            g.h,
            n_poles=n_poles,
            weights=weights,
            delay_s=t,
            asymptote=asymptote,
            initial_poles_rad_s=state["poles"],
            max_iterations=max_iterations,
            tol=1e-4,
        )
        state["poles"] = vf.poles_rad_s
        return vf

    grid = np.linspace(0.0, t_max, n_grid)
    scan = [run(t) for t in grid]
    costs = np.array([vf.rms for vf in scan])
    k = int(np.argmin(costs))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, n_grid - 1)]
    state["poles"] = scan[k].poles_rad_s  # the search starts from the best grid point's poles
    searched: dict[float, VectorFitResult] = {}

    def searched_rms(t: float) -> float:
        searched[t] = run(t)
        return searched[t].rms

    t_opt, cost_opt = bounded_minimum(searched_rms, lo, hi, xatol=1e-3 * t_max)
    # the delay and the fit whose cost chose it (Brent returns a point it evaluated)
    t_best, vf = (t_opt, searched[t_opt]) if cost_opt <= costs[k] else (float(grid[k]), scan[k])
    return DelayEstimate(
        delay_s=t_best,
        std_s=None,
        method="joint",
        n_points=int(f.size),
        rms_rel=vf.rms_rel,
        vector_fit=vf,
    )


#: The golden section's smaller part, (3 - sqrt(5)) / 2.
_GOLDEN_STEP = 0.5 * (3.0 - 5.0**0.5)
_SQRT_EPS = float(np.sqrt(np.finfo(float).eps))


def bounded_minimum(fun: Callable[[float], float], lo: float, hi: float, *, xatol: float,
                    max_evaluations: int = 500) -> tuple[float, float]:
    """``(x, fun(x))``: a local minimum of ``fun`` on ``[lo, hi]`` by Brent's
    method (R. P. Brent, *Algorithms for Minimization without Derivatives*,
    1973, ch. 5; the bounded form of Forsythe, Malcolm & Moler's ``fmin``,
    which ``scipy.optimize.minimize_scalar(method="bounded")`` also follows):
    parabolic interpolation through the three best points while its steps
    shrink, a golden-section step otherwise, until ``x`` is within
    ``2 tol`` of the bracket's middle, ``tol = sqrt(eps) |x| + xatol / 3``.
    (Written here because ``scipy.optimize`` alone costs every ``stmid fit``
    0.17 CPU-s to import, for this one search.)"""
    a, b = float(lo), float(hi)
    x = w = v = a + _GOLDEN_STEP * (b - a)
    fx = fw = fv = fun(x)
    n_eval = 1
    d = e = 0.0
    while n_eval < max_evaluations:
        middle = 0.5 * (a + b)
        tol1 = _SQRT_EPS * abs(x) + xatol / 3.0
        tol2 = 2.0 * tol1
        if abs(x - middle) <= tol2 - 0.5 * (b - a):
            break
        golden = True
        if abs(e) > tol1:
            # the parabola through (v, fv), (w, fw), (x, fx): its vertex is x + p / q
            r = (x - w) * (fx - fv)
            q = (x - v) * (fx - fw)
            p = (x - v) * q - (x - w) * r
            q = 2.0 * (q - r)
            if q > 0.0:
                p = -p
            q = abs(q)
            e_before, e = e, d
            # accepted if inside the bracket and shorter than half the step before last
            if abs(p) < abs(0.5 * q * e_before) and q * (a - x) < p < q * (b - x):
                d = p / q
                golden = False
                if (x + d) - a < tol2 or b - (x + d) < tol2:
                    d = tol1 if middle >= x else -tol1
        if golden:
            e = (a - x) if x >= middle else (b - x)
            d = _GOLDEN_STEP * e
        u = x + (d if abs(d) >= tol1 else (tol1 if d >= 0 else -tol1))
        fu = fun(u)
        n_eval += 1
        if fu <= fx:
            if u >= x:
                a = x
            else:
                b = x
            v, fv, w, fw, x, fx = w, fw, x, fx, u, fu
        else:
            if u < x:
                a = u
            else:
                b = u
            if fu <= fw or w == x:
                v, fv, w, fw = w, fw, u, fu
            elif fu <= fv or v == x or v == w:
                v, fv = u, fu
    return x, fx


def default_weights(g: FrequencyResponse) -> NDArray[np.float64]:
    """Vector-fitting weights: ``1/sigma`` (sigma = sqrt(variance)) when ``g``
    has variances, else ``1/|h|`` (relative error)."""
    if g.variance is not None:
        sig = np.sqrt(g.variance)
        floor = 1e-6 * np.abs(g.h)
        return 1.0 / np.maximum(sig, np.maximum(floor, 1e-300))
    return 1.0 / np.maximum(np.abs(g.h), 1e-300)
