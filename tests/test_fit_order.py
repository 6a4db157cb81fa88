"""Order-selection p-values (stmid.fit.order) against scipy.stats' distributions.

stmid computes them with stmid.fit.survival (no SciPy import); the truth here is scipy.stats.chi2.sf and scipy.stats.f.sf of the
statistics written out from the module docstring.
"""

from __future__ import annotations

import math

import pytest
import scipy.stats

from stmid.fit.order import bic, improvement_p_value


@pytest.mark.parametrize(
    ("chi2_small", "n_small", "chi2_large", "n_large", "dof_large"),
    [(250.0, 8, 231.0, 12, 120), (140.0, 8, 139.5, 12, 120), (1e4, 4, 90.0, 8, 60), (31.0, 3, 12.0, 5, 2)],
)
def test_known_variance_is_chi2_survival(chi2_small, n_small, chi2_large, n_large, dof_large):
    p = improvement_p_value(chi2_small, n_small, chi2_large, n_large, dof_large=dof_large, known_variance=True)
    want = scipy.stats.chi2.sf(chi2_small - chi2_large, n_large - n_small)
    assert p == pytest.approx(want, rel=1e-12, abs=1e-300)


@pytest.mark.parametrize(
    ("chi2_small", "n_small", "chi2_large", "n_large", "dof_large"),
    [(2.5, 8, 2.31, 12, 120), (1.4, 8, 1.395, 12, 120), (10.0, 4, 0.09, 8, 60), (3.1, 3, 1.2, 5, 2)],
)
def test_unknown_variance_is_f_survival(chi2_small, n_small, chi2_large, n_large, dof_large):
    p = improvement_p_value(chi2_small, n_small, chi2_large, n_large, dof_large=dof_large, known_variance=False)
    dp = n_large - n_small
    f_stat = ((chi2_small - chi2_large) / dp) / (chi2_large / dof_large)
    want = scipy.stats.f.sf(f_stat, dp, dof_large)
    assert p == pytest.approx(want, rel=1e-12, abs=1e-300)


def test_edge_cases():
    # no drop: never accepted; a better fit with no more parameters: always accepted
    assert improvement_p_value(10.0, 4, 12.0, 8, dof_large=50, known_variance=True) == 1.0
    assert improvement_p_value(10.0, 4, 9.0, 4, dof_large=50, known_variance=False) == 0.0


def test_bic_is_chi2_plus_k_ln_n_or_its_gaussian_likelihood_form():
    # known variances: chi2 + k ln n; unknown: n ln(RSS / n) + k ln n (-2 ln L of a
    # Gaussian with the variance estimated, constants dropped)
    assert bic(812.0, 9, 400, known_variance=True) == pytest.approx(812.0 + 9 * math.log(400), rel=1e-15)
    assert bic(3.2e-4, 9, 400, known_variance=False) == pytest.approx(
        400 * math.log(3.2e-4 / 400) + 9 * math.log(400), rel=1e-14
    )
    # one parameter more costs ln n, so it pays only for a chi2 drop larger than that
    assert bic(801.0, 10, 400, known_variance=True) > bic(806.0, 9, 400, known_variance=True)  # 5 < ln 400
    assert bic(799.0, 10, 400, known_variance=True) < bic(806.0, 9, 400, known_variance=True)  # 7 > 5.99
