"""Chi-square and F survival functions of the order tests (stmid.fit.survival).

Truths: the closed forms for one and two degrees of freedom (erfc and
exponentials, from the densities), and scipy.special's chdtrc / fdtrc (what
scipy.stats.chi2.sf and f.sf call) over the degrees of freedom and
probabilities the order search meets and beyond.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.special

from stmid.fit.survival import chi2_sf, f_sf

#: Survival probabilities of the grids: from far below any test level to 1.
P_GRID = np.geomspace(1e-200, 1.0, 120)[:-1]


@pytest.mark.parametrize("x", [1e-8, 0.3, 1.0, 2.0, 9.5, 40.0, 300.0, 1400.0])
def test_chi2_closed_forms(x):
    assert chi2_sf(x, 1) == pytest.approx(math.erfc(math.sqrt(x / 2)), rel=1e-13, abs=0)
    assert chi2_sf(x, 2) == pytest.approx(math.exp(-x / 2), rel=1e-13, abs=0)


@pytest.mark.parametrize("d2", [1, 2, 7, 120, 3000])
@pytest.mark.parametrize("f", [1e-6, 0.2, 1.0, 3.3, 50.0, 1e4])
def test_f_closed_forms(f, d2):
    # d1 = 2: P(F > f) = (d2 / (d2 + 2 f))^(d2/2);
    # d2 = 2: 1 - (d1 f / (2 + d1 f))^(d1/2), written with expm1 and log1p (no cancellation)
    assert f_sf(f, 2, d2) == pytest.approx((d2 / (d2 + 2 * f)) ** (d2 / 2), rel=1e-12, abs=0)
    for d1 in (1, 3, 6):
        want = -math.expm1(d1 / 2 * math.log1p(-2 / (2 + d1 * f)))
        assert f_sf(f, d1, 2) == pytest.approx(want, rel=1e-12, abs=0)


@pytest.mark.parametrize("dof", [1, 2, 3, 4, 5, 7, 10, 16, 25, 40])
def test_chi2_sf_is_scipys(dof):
    x = scipy.special.chdtri(dof, P_GRID)
    got = np.array([chi2_sf(v, dof) for v in x])
    np.testing.assert_allclose(got, scipy.special.chdtrc(dof, x), rtol=1e-12, atol=0)


@pytest.mark.parametrize("dof_den", [1, 2, 3, 5, 30, 120, 250, 2000])
@pytest.mark.parametrize("dof_num", [1, 2, 3, 4, 5, 8, 12])
def test_f_sf_is_scipys(dof_num, dof_den):
    f = scipy.special.fdtri(dof_num, dof_den, 1.0 - np.geomspace(1e-15, 1.0, 60)[:-1])
    f = np.concatenate([f, np.geomspace(1e-6, 1e6, 40)])
    want = scipy.special.fdtrc(dof_num, dof_den, f)
    keep = want > 1e-200  # SciPy's own relative accuracy degrades near underflow
    got = np.array([f_sf(v, dof_num, dof_den) for v in f[keep]])
    np.testing.assert_allclose(got, want[keep], rtol=1e-11, atol=0)


@pytest.mark.parametrize("dof_den", [20_000, 100_000])
def test_f_sf_with_many_residual_degrees_of_freedom(dof_den):
    # dense responses: 2N - P in the tens of thousands (log-gamma differences of
    # arguments near 5e4, taken from Stirling's series rather than math.lgamma's rounding)
    f = np.geomspace(1e-3, 1e3, 50)
    for dof_num in (1, 3, 10):
        want = scipy.special.fdtrc(dof_num, dof_den, f)
        keep = want > 1e-200
        got = np.array([f_sf(v, dof_num, dof_den) for v in f[keep]])
        np.testing.assert_allclose(got, want[keep], rtol=1e-11, atol=0)


def test_large_chi2_dof_and_tails():
    for dof in (100, 1000):
        x = scipy.special.chdtri(dof, P_GRID)
        got = np.array([chi2_sf(v, dof) for v in x])
        np.testing.assert_allclose(got, scipy.special.chdtrc(dof, x), rtol=2e-12, atol=0)
    # far tail: underflows to 0 as SciPy does
    assert chi2_sf(5000.0, 3) == scipy.special.chdtrc(3, 5000.0) == 0.0


def test_edges_and_bad_arguments():
    assert chi2_sf(0.0, 3) == 1.0 and chi2_sf(-1.0, 3) == 1.0 and chi2_sf(math.inf, 3) == 0.0
    assert f_sf(0.0, 2, 9) == 1.0 and f_sf(math.inf, 2, 9) == 0.0
    assert math.isnan(chi2_sf(math.nan, 3)) and math.isnan(f_sf(math.nan, 2, 9))
    # statistics whose scaled forms under- or overflow: SciPy's limits, not a math domain error
    assert chi2_sf(5e-324, 3) == scipy.special.chdtrc(3, 5e-324) == 1.0
    assert f_sf(5e-324, 0.5, 3) == scipy.special.fdtrc(0.5, 3, 5e-324) == 1.0
    assert f_sf(1e308, 10, 5) == scipy.special.fdtrc(10, 5, 1e308) == 0.0
    assert f_sf(1e-320, 1, 1e5) == scipy.special.fdtrc(1, 1e5, 1e-320) == 1.0  # 1 - y underflows, d1 f does not
    for bad in (0, -1, math.nan):
        with pytest.raises(ValueError, match="dof"):
            chi2_sf(1.0, bad)
        with pytest.raises(ValueError, match="degrees of freedom"):
            f_sf(1.0, bad, 9)
        with pytest.raises(ValueError, match="degrees of freedom"):
            f_sf(1.0, 2, bad)
