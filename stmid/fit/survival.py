"""Survival functions of the chi-square and F distributions, for the order
tests of :mod:`stmid.fit.order`.

``chi2_sf(x, k) = Q(k/2, x/2)`` (the regularised upper incomplete gamma
function) and ``f_sf(f, d1, d2) = I_y(d2/2, d1/2)`` with
``y = d2 / (d2 + d1 f)`` (the regularised incomplete beta function;
Abramowitz & Stegun, chapters 6 and 26). Both are evaluated the textbook
way: for ``Q(a, x)`` the power series of ``P = 1 - Q`` below ``x = a + 1``
and the continued fraction of ``Q`` above it; for ``I_y(a, b)`` its
continued fraction on the side of
``I_y(a, b) = 1 - I_{1-y}(b, a)`` where it converges fast, with
``1 - y = d1 f / (d2 + d1 f)`` computed directly, not by subtraction. Continued fractions by the modified Lentz method.

Why not ``scipy.special.chdtrc`` / ``fdtrc`` (what ``scipy.stats.chi2.sf``
and ``f.sf`` call, and the truth of the tests): importing ``scipy.special``
costs a ``stmid fit`` 0.22-0.28 CPU-s (after matplotlib and numpy), a fifth of
the command, for two scalar functions; :mod:`stmid.scipy_lapack` gives the
fit the rest of what it took from SciPy (``scipy.linalg``: 0.04 s more).
tests/test_fit_survival.py checks them against SciPy's over survival
probabilities from 1e-200 to 1 (relative 1e-12 for chi-square with up
to 40 degrees of freedom, 1e-11 for F with up to 1e5 residual ones) and against
the closed forms for one and two degrees of freedom.
"""

from __future__ import annotations

import math

__all__ = ["chi2_sf", "f_sf"]

#: Relative step at which a series or continued fraction has converged.
_EPS = 1e-15
#: Lentz's guard against a zero denominator.
_TINY = 1e-300
#: More terms than the arguments of the order tests need (a few hundred for
#: 10^5 degrees of freedom); reaching it is an error, not a silent answer.
_MAX_TERMS = 100_000


def chi2_sf(x: float, dof: float) -> float:
    """``P(X > x)`` for ``X`` chi-square with ``dof`` degrees of freedom."""
    if not dof > 0:
        raise ValueError(f"chi2_sf: dof must be > 0, got {dof}")
    edge = _at_edge(0.5 * x)  # x/2 may underflow to 0: then P(X > x) = 1
    return _gamma_q(0.5 * dof, 0.5 * x) if edge is None else edge


def f_sf(f: float, dof_num: float, dof_den: float) -> float:
    """``P(F > f)`` for ``F`` Fisher-Snedecor with (``dof_num``, ``dof_den``)
    degrees of freedom."""
    if not (dof_num > 0 and dof_den > 0):
        raise ValueError(f"f_sf: degrees of freedom must be > 0, got ({dof_num}, {dof_den})")
    edge = _at_edge(dof_num * f)  # d1 f may underflow to 0 (P = 1) or overflow (P = 0)
    if edge is not None:
        return edge
    scale = dof_den + dof_num * f
    if math.isinf(scale):
        return 0.0
    one_minus_y = dof_num * f / scale
    if one_minus_y == 0.0:  # underflowed: F's distribution function at f is 0
        return 1.0
    return _beta_i(dof_den / scale, one_minus_y, 0.5 * dof_den, 0.5 * dof_num)


def _at_edge(statistic: float) -> float | None:
    """A survival function of a non-negative variable at a NaN (NaN), a
    statistic <= 0 (1) or infinity (0); None for a finite positive one."""
    if math.isnan(statistic):
        return math.nan
    if statistic <= 0:
        return 1.0
    if math.isinf(statistic):
        return 0.0
    return None


def _gamma_q(a: float, x: float) -> float:
    """Regularised upper incomplete gamma ``Q(a, x)``, ``a, x > 0``."""
    log_front = a * math.log(x) - x - math.lgamma(a)
    if x < a + 1.0:
        # P(a, x) = x^a e^-x / Gamma(a + 1) * sum_n x^n / ((a + 1) ... (a + n))
        term = total = 1.0 / a
        denominator = a
        for _ in range(_MAX_TERMS):
            denominator += 1.0
            term *= x / denominator
            total += term
            if abs(term) <= abs(total) * _EPS:
                return 1.0 - total * math.exp(log_front)
        raise ArithmeticError(f"incomplete gamma series did not converge (a={a}, x={x})")
    # Q(a, x) = x^a e^-x / Gamma(a) * 1/(x+1-a- 1(1-a)/(x+3-a- 2(2-a)/(x+5-a- ...)))
    b = x + 1.0 - a
    c = 1.0 / _TINY
    d = 1.0 / b
    h = d
    for i in range(1, _MAX_TERMS):
        an = -i * (i - a)
        b += 2.0
        d = an * d + b
        d = _TINY if abs(d) < _TINY else d
        c = b + an / c
        c = _TINY if abs(c) < _TINY else c
        d = 1.0 / d
        delta = d * c
        h *= delta
        if abs(delta - 1.0) <= _EPS:
            return h * math.exp(log_front)
    raise ArithmeticError(f"incomplete gamma continued fraction did not converge (a={a}, x={x})")


def _beta_i(y: float, one_minus_y: float, a: float, b: float) -> float:
    """Regularised incomplete beta ``I_y(a, b)``, ``0 < y < 1``, with
    ``one_minus_y = 1 - y`` computed by the caller without cancellation."""
    # log(y) and log(1 - y) from whichever of the two is small (log1p of it):
    # with a or b in the thousands their rounding is multiplied by that much
    log_y, log_1my = ((math.log1p(-one_minus_y), math.log(one_minus_y)) if one_minus_y < 0.5
                      else (math.log(y), math.log1p(-y)))
    big, small = max(a, b), min(a, b)
    log_front = a * log_y + b * log_1my + _log_gamma_ratio(big, small) - math.lgamma(small)
    if y < (a + 1.0) / (a + b + 2.0):
        return math.exp(log_front) * _beta_fraction(y, a, b) / a
    return 1.0 - math.exp(log_front) * _beta_fraction(one_minus_y, b, a) / b


#: Above this argument :func:`_log_gamma_ratio` uses Stirling's series (its
#: first omitted term is below 1e-16 there).
_STIRLING_MIN = 30.0


def _log_gamma_ratio(a: float, b: float) -> float:
    """``ln Gamma(a + b) - ln Gamma(a)`` for ``a >= b > 0``. For large ``a``
    the two log-gammas are large and nearly equal (about 5e5 at ``a = 5e4``),
    and their difference would keep their rounding (1e-10): there Stirling's
    series is differenced term by term, ``(a - 1/2) log1p(b/a) + b ln(a + b)
    - b`` plus the difference of the ``1/(12 z) - 1/(360 z^3) + ...`` tails."""
    if a < _STIRLING_MIN:
        return math.lgamma(a + b) - math.lgamma(a)

    def tail(z: float) -> float:
        z2 = z * z
        return (1.0 / 12.0 - (1.0 / 360.0 - (1.0 / 1260.0 - 1.0 / (1680.0 * z2)) / z2) / z2) / z

    return (a - 0.5) * math.log1p(b / a) + b * math.log(a + b) - b + (tail(a + b) - tail(a))


def _beta_fraction(y: float, a: float, b: float) -> float:
    """The continued fraction ``1/(1+ d1/(1+ d2/(1+ ...)))`` of ``I_y(a, b)``,
    with ``d_{2m+1} = -(a+m)(a+b+m) y / ((a+2m)(a+2m+1))`` and
    ``d_{2m} = m(b-m) y / ((a+2m-1)(a+2m))``."""
    c = 1.0
    d = 1.0 - (a + b) * y / (a + 1.0)
    d = 1.0 / (_TINY if abs(d) < _TINY else d)
    h = d
    for m in range(1, _MAX_TERMS):
        for an in (m * (b - m) * y / ((a + 2 * m - 1.0) * (a + 2 * m)),
                   -(a + m) * (a + b + m) * y / ((a + 2 * m) * (a + 2 * m + 1.0))):
            d = 1.0 + an * d
            d = 1.0 / (_TINY if abs(d) < _TINY else d)
            c = 1.0 + an / c
            c = _TINY if abs(c) < _TINY else c
            delta = d * c
            h *= delta
        if abs(delta - 1.0) <= _EPS:
            return h
    raise ArithmeticError(f"incomplete beta continued fraction did not converge (a={a}, b={b}, y={y})")
