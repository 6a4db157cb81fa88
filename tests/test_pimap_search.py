"""The vectorised Brent minimiser that refines ringing peaks (stmid.pimap.search).

Truths are closed forms: the minimum of a parabola, of a hyperbolic valley
``sqrt(x^2 + s^2)`` (the shape of a ringing threshold near a lightly damped
pair, far from parabolic over a grid step), of a function that ends at a
point beyond which it is ``inf`` (a threshold set that ends), and of a
constant. Lanes must not influence each other.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from stmid.pimap.search import brent_min

TOL = 1e-9


def _run(fun, a, x, b, **kw):
    a, x, b = (np.asarray(v, dtype=float) for v in (a, x, b))
    return brent_min(fun, a, x, b, fun(a), fun(x), fun(b), tol=TOL, max_iter=60, **kw)


def test_parabolas_reach_their_vertex_value():
    rng = np.random.default_rng(3)
    n = 200
    x0 = rng.uniform(-1.0, 1.0, n)
    h = 10 ** rng.uniform(-4.0, -1.0, n)  # half-width of the bracket
    a, b = x0 - h * rng.uniform(0.6, 1.0, n), x0 + h * rng.uniform(0.6, 1.0, n)
    x = np.where(rng.uniform(size=n) < 0.5, 0.5 * (a + x0), 0.5 * (b + x0))  # best grid point off the vertex
    curv = 10 ** rng.uniform(0.0, 6.0, n)
    f_min = rng.uniform(0.1, 10.0, n)

    def fun(t):
        return f_min + curv * (t - x0) ** 2

    xs, fs = _run(fun, a, x, b)
    np.testing.assert_allclose(fs, f_min, rtol=1e-13, atol=0)
    np.testing.assert_allclose(fs, fun(xs), rtol=0, atol=0)  # an evaluated point
    assert np.all((xs >= a) & (xs <= b))


@pytest.mark.parametrize("s", [1e-2, 1e-4, 1e-6])
def test_hyperbolic_valley_narrower_than_the_bracket(s):
    """``f = 1 + sqrt((t - t0)^2 + s^2)``: minimum 1 + s at t0, a kink-like
    valley when s is far below the bracket width 2e-2."""
    t0 = np.array([0.3e-2, -0.7e-2, 0.1e-2, 0.0])
    a, b = np.full(4, -1e-2), np.full(4, 1e-2)
    x = np.array([0.5e-2, -0.5e-2, 0.0, 0.25e-2])

    def fun(t):
        return 1.0 + np.sqrt((t - t0) ** 2 + s * s)

    _, fs = _run(fun, a, x, b)
    # within the final bracket (1e-9) of t0: the value is within 1e-9 of 1 + s
    np.testing.assert_allclose(fs, 1.0 + s, rtol=0, atol=2e-9)


def test_symmetric_bracket_is_not_taken_for_convergence():
    """Best point in the middle of a symmetric bracket and the valley's
    minimum 5e-8 beside it: the parabola through the three starting points
    has its vertex almost at the middle (it promises nothing), yet the
    minimum 10 + 1e-9 is 5e-8 lower; the search must go on to it."""
    t0, s = 5e-8, 1e-9
    _, fs = _run(lambda t: 10.0 + np.sqrt((t - t0) ** 2 + s * s), [-1e-2], [0.0], [1e-2])
    np.testing.assert_allclose(fs, 10.0 + s, rtol=0, atol=2e-9)


def test_minimum_at_the_end_of_the_domain():
    """``f = 2 + (e - t)`` up to ``e`` and inf beyond it: the infimum 2 is
    approached to the final bracket width."""
    e = np.array([0.004, -0.002, 0.0099])
    a, b = np.full(3, -1e-2), np.full(3, 1e-2)
    x = e - 1e-3

    def fun(t):
        return np.where(t <= e, 2.0 + (e - t), np.inf)

    xs, fs = _run(fun, a, x, b)
    assert np.all(xs <= e)
    np.testing.assert_allclose(fs, 2.0, rtol=0, atol=2 * TOL)


def test_constant_returns_the_constant():
    a, x, b = np.array([0.0, 5.0]), np.array([0.5, 5.1]), np.array([1.0, 5.3])
    xs, fs = _run(lambda t: np.full(t.shape, 7.25), a, x, b)
    np.testing.assert_array_equal(fs, [7.25, 7.25])
    assert np.all((xs >= a) & (xs <= b))  # any point of a constant is a minimum


def test_lanes_are_independent():
    """Each lane alone gives bitwise what it gives among others."""
    t0 = np.array([0.1, -0.3, 0.25])
    s = np.array([1e-3, 0.0, 1e-7])

    def fun_for(idx):
        return lambda t: 3.0 + np.sqrt((t - t0[idx]) ** 2 + s[idx] ** 2) + (t - t0[idx]) ** 2

    a, x, b = np.full(3, -0.5), np.array([0.0, -0.2, 0.3]), np.full(3, 0.5)
    together = _run(fun_for(slice(None)), a, x, b)
    for i in range(3):
        alone = _run(fun_for(slice(i, i + 1)), a[i : i + 1], x[i : i + 1], b[i : i + 1])
        assert alone[0][0] == together[0][i] and alone[1][0] == together[1][i]
    np.testing.assert_allclose(together[1], 3.0 + s, rtol=0, atol=2e-9)
    assert math.isfinite(float(together[1].sum()))
