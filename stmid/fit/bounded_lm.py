"""Bounded nonlinear least squares: a Levenberg-Marquardt method for the
structured refinement (:mod:`stmid.fit.structured`).

Minimises ``F(x) = |r(x)|^2`` subject to ``lo <= x <= hi``, with the
residual and its Jacobian from one call ``fun(x) -> (r, J)``. The structured
refinement runs the compiled copy of this method, :func:`stmid.fit.sf_kernel.solve`,
on its compiled residual (one call a refinement, no Python between the
steps); :func:`least_squares_bounded` here is the reference it is tested
against, written with numpy for any residual function. Each iteration:

* scaling ``D``: the largest column norms of ``J`` seen so far (Moré 1978,
  "The Levenberg-Marquardt algorithm: implementation and theory"), so that the
  damping is invariant to the parameters' units (``x_scale="jac"`` of
  :func:`scipy.optimize.least_squares`);
* a variable on a bound whose gradient pushes it outwards is held there (the
  active set); the others take the damped Gauss-Newton step
  ``(J'J + lam D^2) dx = -J'r``, solved through the SVD of ``J D^-1`` so that
  every trial damping costs a matrix-vector product (the SVD of the triangle
  of a QR of ``[J D^-1, r]``: the same values and right vectors, and ``U'r``,
  without the tall left factor);
* the step goes at most :data:`TO_BOUND` of the way to any bound: iterates
  stay strictly feasible, as in interior and reflective trust-region methods
  (Coleman & Li 1996; 0.995 is the step-back factor of SciPy's "trf", whose
  fits of the example campaigns and real exports this one reproduces); a
  parameter pressed on its bound reaches it within ``1e-10`` in five steps and is
  then held;
* a step that lowers ``F`` is taken and the damping updated from the ratio
  ``rho`` of actual to predicted reduction, ``lam *= max(1/3, 1 - (2 rho -
  1)^3)``; a step that does not is refused and ``lam`` grows by 2, 4, 8, ...
  (Nielsen 1999, "Damping parameter in Marquardt's method", IMM-REP-1999-05).

Termination as :func:`scipy.optimize.least_squares` tests it, with one
tolerance ``tol``: the scaled projected gradient ``max |g_i / D_i| < tol``
(status 1), a taken step lowering ``F`` by less than ``tol F`` with ``rho >
0.25`` (status 2), a step shorter than ``tol (tol + |x|)`` (status 3); the
evaluation budget spent first is status 0 (not converged). A residual that is
not finite at the start is a ValueError (as SciPy's); at a trial point, a
refused step.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .lm_parameters import INITIAL_DAMPING, ON_BOUND_RTOL, TO_BOUND

__all__ = ["BoundedFit", "active_mask", "least_squares_bounded", "TO_BOUND"]

MESSAGES = {
    0: "the function evaluation budget is exhausted",
    1: "the scaled gradient is below the tolerance",
    2: "the relative reduction of the sum of squares is below the tolerance",
    3: "the step is below the tolerance",
}


@dataclass(frozen=True)
class BoundedFit:
    """Result of :func:`least_squares_bounded`: the solution ``x``, its
    residual ``r`` and Jacobian ``jac``, the evaluations spent, the status
    (module docstring) and ``active_mask`` (-1 on the lower bound, +1 on the
    upper one, 0 inside; by distance, as ``scipy.optimize.least_squares`` marks it)."""

    x: NDArray[np.float64]
    r: NDArray[np.float64]
    jac: NDArray[np.float64]
    nfev: int
    status: int
    active_mask: NDArray[np.int_]

    @property
    def converged(self) -> bool:
        """A tolerance was met before the budget ran out."""
        return self.status > 0

    @property
    def message(self) -> str:
        """What ended the iterations."""
        return MESSAGES[self.status]


def least_squares_bounded(
    fun: Callable[[NDArray[np.float64]], tuple[NDArray[np.float64], NDArray[np.float64]]],
    x0: NDArray[np.float64],
    lo: NDArray[np.float64],
    hi: NDArray[np.float64],
    *,
    max_nfev: int,
    tol: float,
) -> BoundedFit:
    """Minimise ``|r(x)|^2`` over ``lo <= x <= hi`` from ``x0`` (strictly
    inside), ``fun(x) = (r, J)``; see the module docstring."""
    x = np.array(x0, dtype=float)
    r, jac = fun(x)
    nfev = 1
    cost = float(r @ r)
    if not np.isfinite(cost):
        raise ValueError("the residual is not finite at the start point")
    n_par = x.size
    fin_lo, fin_hi = np.isfinite(lo), np.isfinite(hi)
    lo_f, hi_f = np.where(fin_lo, lo, 0.0), np.where(fin_hi, hi, 0.0)
    near_lo = ON_BOUND_RTOL * np.maximum(1.0, np.abs(lo_f))
    near_hi = ON_BOUND_RTOL * np.maximum(1.0, np.abs(hi_f))
    scale = np.zeros(n_par)
    damping, growth = INITIAL_DAMPING, 2.0
    status = 0
    while status == 0 and nfev < max_nfev:
        scale = np.maximum(scale, np.sqrt(np.einsum("ij,ij->j", jac, jac)))
        scale[scale == 0.0] = 1.0
        grad = jac.T @ r
        held = (fin_lo & (x <= lo_f + near_lo) & (grad > 0)) | (fin_hi & (x >= hi_f - near_hi) & (grad < 0))
        free = ~held
        if np.max(np.abs(np.where(free, grad, 0.0)) / scale) < tol:
            status = 1
            break
        sv, vt, ut_r = _scaled_svd(jac[:, free] / scale[free], r)
        # the step may cover at most TO_BOUND of the distance to each bound
        low = np.where(fin_lo, x - TO_BOUND * (x - lo_f), -np.inf)
        high = np.where(fin_hi, x + TO_BOUND * (hi_f - x), np.inf)
        while nfev < max_nfev:
            step = np.zeros(n_par)
            step[free] = -(vt.T @ (sv / (sv * sv + damping) * ut_r)) / scale[free]
            x_try = np.minimum(np.maximum(x + step, low), high)
            dx = x_try - x
            lin = r + jac @ dx
            predicted = cost - float(lin @ lin)
            r_try, jac_try = fun(x_try)
            nfev += 1
            cost_try = float(r_try @ r_try)
            actual = cost - cost_try if np.isfinite(cost_try) else -np.inf
            ratio = actual / predicted if predicted > 0 else -1.0
            short = np.linalg.norm(dx) < tol * (tol + np.linalg.norm(x))
            if actual > 0:
                damping *= max(1.0 / 3.0, 1.0 - (2.0 * ratio - 1.0) ** 3) if ratio > 0 else 1.0
                growth = 2.0
                if actual < tol * cost and ratio > 0.25:
                    status = 2
                elif short:
                    status = 3
                x, r, jac, cost = x_try, r_try, jac_try, cost_try
                break
            damping *= growth
            growth *= 2.0
            if short:
                status = 3
                break
    return BoundedFit(x=x, r=r, jac=jac, nfev=nfev, status=status, active_mask=active_mask(x, lo, hi, tol))


def _scaled_svd(js: NDArray[np.float64], r: NDArray[np.float64]):
    """``(s, V', U'r)`` of the SVD ``js = U diag(s) V'``: with more rows than
    columns through the triangle of a QR of ``[js, r]``, whose last column
    holds ``Q'r`` (the SVD of the small ``R`` gives ``s`` and ``V``, and
    ``U'r = U_R' Q'r``; the tall left factor is never formed: in the compiled
    copy 1.5x cheaper at 258 x 16, 2.8x at 802 x 14, 5.5x at 4000 x 16), else
    directly."""
    n_rows, n_cols = js.shape
    if n_rows <= n_cols:
        u, sv, vt = np.linalg.svd(js, full_matrices=False)
        return sv, vt, u.T @ r
    tri = np.linalg.qr(np.column_stack([js, r]), mode="r")
    u, sv, vt = np.linalg.svd(tri[:n_cols, :n_cols])
    return sv, vt, u.T @ tri[:n_cols, n_cols]


def active_mask(x: NDArray[np.float64], lo: NDArray[np.float64], hi: NDArray[np.float64], tol: float) -> NDArray[np.int_]:
    """-1 where ``x`` is within ``tol max(1, |bound|)`` of its lower bound, +1
    of its upper one, else 0 (as ``scipy.optimize.least_squares`` marks them)."""
    active = np.zeros(x.size, dtype=int)
    fin_lo, fin_hi = np.isfinite(lo), np.isfinite(hi)
    lo_f, hi_f = np.where(fin_lo, lo, 0.0), np.where(fin_hi, hi, 0.0)
    active[fin_lo & (x <= lo_f + tol * np.maximum(1.0, np.abs(lo_f)))] = -1
    active[fin_hi & (x >= hi_f - tol * np.maximum(1.0, np.abs(hi_f)))] = 1
    return active
