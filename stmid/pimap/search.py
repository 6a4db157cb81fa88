"""Vectorised one-dimensional searches used to refine PI-map curves off the grid.

Each search runs many independent problems at once (one per array lane):
every step is a handful of array operations and one call of the function on
all lanes, so the Python overhead is paid per step, not per problem. Lanes
that have converged keep their values while the others go on.

* :func:`brent_min`: minimum in a bracket by Brent's method (R. P. Brent,
  *Algorithms for Minimization without Derivatives*, 1973, ch. 5):
  successive parabolic interpolation through the three best points,
  safeguarded by golden-section steps, so that a smooth minimum is found
  in a few steps and a kink or an end of the function's domain (where it
  is ``inf``) in no more steps than golden section would take.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

__all__ = ["brent_min"]

#: The golden-section fraction ``(3 - sqrt 5) / 2``.
_GOLDEN = 0.5 * (3.0 - math.sqrt(5.0))


def brent_min(
    fun: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    a: NDArray[np.float64],
    x: NDArray[np.float64],
    b: NDArray[np.float64],
    fa: NDArray[np.float64],
    fx: NDArray[np.float64],
    fb: NDArray[np.float64],
    *,
    tol: float,
    max_iter: int,
    rtol: float = 1e-14,
    local: float = 1e-5,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Local minima of ``fun`` in the brackets ``a < x < b`` (one per lane).

    Parameters
    ----------
    fun
        Evaluated on an array of shape ``a.shape`` (one point per lane);
        may return ``inf`` where it is undefined.
    a, x, b
        Brackets with ``fx <= fa`` and ``fx <= fb`` (the search keeps the
        best point inside ``[a, b]``).
    fa, fx, fb
        ``fun`` at ``a``, ``x``, ``b``, already known (for example grid
        values): the first step is a parabola through them.
    tol
        Width of the final bracket (absolute, in the units of ``x``).
    max_iter
        Most steps (each lane stops earlier at its tolerance).

    Returns
    -------
    x, fx
        The best evaluated point of each lane and ``fun`` there.

    Notes
    -----
    Brent's rules, written per lane: ``x`` is the best point, ``w`` the second
    best and ``v`` the previous ``w``; a parabolic step through them is taken
    when it falls inside the bracket and is shorter than half the step before
    last, otherwise a golden-section step into the larger part of the
    bracket; no point closer than ``tol / 4`` to ``x`` or to an end is
    evaluated. Here ``w`` and ``v`` start at the bracket's ends (with their
    known values) rather than at ``x``.
    """
    a, x, b = (np.array(v, dtype=float) for v in (a, x, b))
    fx = np.array(fx, dtype=float)
    w, fw = b.copy(), np.array(fb, dtype=float)
    v, fv = a.copy(), np.array(fa, dtype=float)
    e = b - a  # step before last: any first parabolic step inside the bracket is accepted
    d = np.zeros_like(x)
    tol1 = 0.25 * tol
    tol2 = 2.0 * tol1
    done = np.zeros(x.shape, dtype=bool)
    for _ in range(max_iter):
        mid = 0.5 * (a + b)
        active = ~done & (np.abs(x - mid) > tol2 - 0.5 * (b - a))
        if not active.any():
            break
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            xw, xv = x - w, x - v
            r = xw * (fx - fv)
            q = xv * (fx - fw)
            p = xv * q - xw * r
            q = 2.0 * (q - r)
            # the parabola through x, w, v has curvature c2 and its vertex is
            # ``step`` from x, where it is lower than fx by 0.5 c2 step^2
            c2 = q / (xw * xv * (w - v))
            p = np.where(q > 0.0, -p, p)
            q = np.abs(q)
            parabolic = (
                (np.abs(e) > tol1)
                & (np.abs(p) < np.abs(0.5 * q * e))
                & (p > q * (a - x))
                & (p < q * (b - x))
            )
            step = np.where(parabolic, p / np.where(parabolic, q, 1.0), 0.0)
            # converged in value: x, w, v lie within ``local`` of each other and
            # either the (convex) parabola through them promises less than
            # ``rtol |fx|`` or their values agree to that (flat to rounding)
            small = rtol * np.abs(fx)
            promise = parabolic & (c2 > 0.0) & (0.5 * c2 * step * step <= small)
            flat = (np.abs(fw - fx) <= small) & (np.abs(fv - fx) <= small)
        near = (np.abs(xw) <= local) & (np.abs(xv) <= local)
        done |= active & near & (promise | flat)
        active &= ~done
        u_par = x + step
        near_end = (u_par - a < tol2) | (b - u_par < tol2)
        step = np.where(parabolic & near_end, np.copysign(tol1, mid - x), step)
        golden_e = np.where(x >= mid, a - x, b - x)
        e = np.where(active, np.where(parabolic, d, golden_e), e)
        d = np.where(active, np.where(parabolic, step, _GOLDEN * golden_e), d)
        u = x + np.where(np.abs(d) >= tol1, d, np.copysign(tol1, d))
        u = np.where(active, u, x)
        fu = fun(u)
        better = active & (fu <= fx)
        worse = active & ~better
        # bracket: the new best point's neighbours become the ends
        a = np.where(better & (u >= x), x, np.where(worse & (u < x), u, a))
        b = np.where(better & (u < x), x, np.where(worse & (u >= x), u, b))
        to_w = worse & ((fu <= fw) | (w == x))
        to_v = worse & ~to_w & ((fu <= fv) | (v == x) | (v == w))
        v_new = np.where(better | to_w, w, np.where(to_v, u, v))
        fv = np.where(better | to_w, fw, np.where(to_v, fu, fv))
        w_new = np.where(better, x, np.where(to_w, u, w))
        fw = np.where(better, fx, np.where(to_w, fu, fw))
        x = np.where(better, u, x)
        fx = np.where(better, fu, fx)
        v, w = v_new, w_new
    return x, fx
