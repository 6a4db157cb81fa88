"""Bounded Levenberg-Marquardt (stmid.fit.bounded_lm) against closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.fit.bounded_lm import TO_BOUND, least_squares_bounded

INF = np.inf


def _linear(a, b):
    return lambda x: (a @ x - b, a.copy())


def test_linear_problem_is_solved_as_the_normal_equations_solve_it():
    rng = np.random.default_rng(3)
    a = rng.normal(size=(40, 5)) * np.array([1.0, 10.0, 1e-2, 1e3, 1.0])  # badly scaled columns
    b = rng.normal(size=40)
    want = np.linalg.lstsq(a, b, rcond=None)[0]
    sol = least_squares_bounded(_linear(a, b), np.zeros(5), np.full(5, -INF), np.full(5, INF), max_nfev=100, tol=1e-12)
    assert sol.converged
    np.testing.assert_allclose(sol.x, want, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(sol.r, a @ want - b, rtol=1e-8, atol=1e-12)
    assert not sol.active_mask.any()


def test_rosenbrock_valley_ends_at_its_minimum():
    # r = (10 (x1 - x0^2), 1 - x0): F = 0 only at (1, 1)
    def fun(x):
        r = np.array([10.0 * (x[1] - x[0] ** 2), 1.0 - x[0]])
        jac = np.array([[-20.0 * x[0], 10.0], [-1.0, 0.0]])
        return r, jac

    sol = least_squares_bounded(fun, np.array([-1.2, 1.0]), np.full(2, -INF), np.full(2, INF), max_nfev=200, tol=1e-12)
    assert sol.converged
    np.testing.assert_allclose(sol.x, [1.0, 1.0], rtol=0, atol=1e-6)


def test_bounds_hold_and_the_constrained_minimum_is_the_clipped_one():
    # separable: r_i = w_i (x_i - c_i), so the bounded minimum is clip(c, lo, hi)
    c = np.array([-3.0, 0.5, 4.0, 2.0])
    w = np.array([1.0, 2.0, 0.5, 3.0])
    lo = np.array([-1.0, 0.0, -INF, 1.0])
    hi = np.array([1.0, 1.0, 3.0, INF])
    fun = lambda x: (w * (x - c), np.diag(w))
    sol = least_squares_bounded(fun, np.array([0.5, 0.9, 0.0, 1.5]), lo, hi, max_nfev=200, tol=1e-10)
    assert sol.converged
    want = np.clip(c, lo, hi)
    np.testing.assert_allclose(sol.x, want, rtol=0, atol=1e-9)
    assert np.all(sol.x >= lo) and np.all(sol.x <= hi)
    np.testing.assert_array_equal(sol.active_mask, [-1, 0, 1, 0])


def test_a_step_covers_at_most_to_bound_of_the_way_to_a_bound():
    # the unconstrained minimum (x = -5) lies beyond the bound 0: from x = 1 each
    # full step would cross it, so the iterates approach it geometrically,
    # their distance multiplied by 1 - TO_BOUND at every step
    seen = []

    def fun(x):
        seen.append(float(x[0]))
        return np.array([x[0] + 5.0]), np.array([[1.0]])

    least_squares_bounded(fun, np.array([1.0]), np.array([0.0]), np.array([INF]), max_nfev=4, tol=1e-12)
    np.testing.assert_allclose(seen, (1.0 - TO_BOUND) ** np.arange(4), rtol=1e-9)


def test_an_exhausted_budget_is_reported_not_converged():
    def fun(x):
        r = np.array([10.0 * (x[1] - x[0] ** 2), 1.0 - x[0]])
        return r, np.array([[-20.0 * x[0], 10.0], [-1.0, 0.0]])

    sol = least_squares_bounded(fun, np.array([-1.2, 1.0]), np.full(2, -INF), np.full(2, INF), max_nfev=3, tol=1e-12)
    assert sol.nfev == 3 and sol.status == 0 and not sol.converged
    assert "budget" in sol.message


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_a_trial_point_with_a_non_finite_residual_is_refused(bad):
    # the residual is not finite for x > 2: the fit must stay below and reach x = 2's neighbourhood
    def fun(x):
        if x[0] > 2.0:
            return np.array([bad]), np.array([[1.0]])
        return np.array([x[0] - 3.0]), np.array([[1.0]])

    sol = least_squares_bounded(fun, np.array([0.0]), np.array([-INF]), np.array([INF]), max_nfev=200, tol=1e-12)
    assert np.isfinite(sol.r).all()
    assert 1.99 < sol.x[0] <= 2.0
