"""Parameter uncertainty from the Jacobian (stmid.fit.uncertainty) against
closed forms and the Monte-Carlo spread of repeated noisy fits."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.fit import fit_plant
from stmid.fit.uncertainty import parameter_covariance
from stmid.model import ResonantModel

from _fit_data import log_grid, noisy_response


def test_covariance_of_a_straight_line_fit_closed_form():
    # y = a + b x with unit-variance noise: cov = (X^T X)^-1 exactly.
    x = np.linspace(0, 1, 11)
    j = np.column_stack([np.ones_like(x), x])
    n = x.size
    sxx = np.sum((x - x.mean()) ** 2)
    expected = np.array([[1 / n + x.mean() ** 2 / sxx, -x.mean() / sxx], [-x.mean() / sxx, 1 / sxx]])
    cov = parameter_covariance(j, chi2=5.0, dof=9, known_variance=True)
    np.testing.assert_allclose(cov, expected, rtol=1e-12)
    # unknown variance: scaled by chi2/dof
    cov_u = parameter_covariance(j, chi2=5.0, dof=9, known_variance=False)
    np.testing.assert_allclose(cov_u, expected * 5.0 / 9.0, rtol=1e-12)


def test_undetermined_parameter_is_not_reported_as_certain():
    # a zero column (parameter with no influence) gets variance 0 from the
    # pseudo-inverse, never a negative or NaN value
    j = np.column_stack([np.ones(5), np.zeros(5)])
    cov = parameter_covariance(j, chi2=1.0, dof=3, known_variance=True)
    assert np.all(np.isfinite(cov)) and cov[1, 1] == 0.0


SMALL = ResonantModel(-300.0, 50e-6, (800.0,), (), ((2000.0, 0.02),), ((2600.0, 0.03),), name="small")
KEYS = ("dc_gain_db", "delay_s", "real_pole", "pole_hz", "pole_damping", "zero_hz", "zero_damping")


def _values(m, u):
    return (
        [m.dc_gain_db, m.delay_s, m.real_poles_hz[0], m.pole_pairs[0].hz, m.pole_pairs[0].damping,
         m.zero_pairs[0].hz, m.zero_pairs[0].damping],
        [u["dc_gain_db"], u["delay_s"], u["real_poles_hz"][0], u["pole_pairs"][0]["hz"],
         u["pole_pairs"][0]["damping"], u["zero_pairs"][0]["hz"], u["zero_pairs"][0]["damping"]],
    )


def _monte_carlo(n_repeats, with_variance, rel_lo=0.03):
    f = log_grid(300, 10, 10000)
    est, sd = [], []
    for k in range(n_repeats):
        g = noisy_response(SMALL, f_hz=f, seed=100 + k, rel_hi=0.01, rel_lo=rel_lo, with_variance=with_variance)
        r = fit_plant(g, modes=1)
        v, s = _values(r.model, r.uncertainty)
        est.append(v)
        sd.append(s)
    return np.array(est), np.array(sd)


@pytest.mark.slow
def test_stated_uncertainty_matches_monte_carlo_known_variance():
    est, sd = _monte_carlo(30, with_variance=True)
    empirical = est.std(axis=0, ddof=1)
    stated = np.sqrt(np.mean(sd**2, axis=0))
    ratio = empirical / stated
    # issue 3: within a factor 1.5 (30 repeats: the sample std itself scatters ~13 %)
    for key, q in zip(KEYS, ratio):
        assert 1 / 1.5 <= q <= 1.5, (key, q)
    # and the estimates are unbiased within 3 standard errors of the mean
    truth = [SMALL.dc_gain_db, SMALL.delay_s, 800.0, 2000.0, 0.02, 2600.0, 0.03]
    for key, m, t, e in zip(KEYS, est.mean(axis=0), truth, empirical):
        assert abs(m - t) <= 3 * e / np.sqrt(len(est)) + 1e-12, key


@pytest.mark.slow
def test_stated_uncertainty_matches_monte_carlo_unknown_variance():
    # no variances: uniform weights, covariance scaled by chi2/dof (exact for
    # noise of equal relative size at every point)
    est, sd = _monte_carlo(20, with_variance=False, rel_lo=0.01)
    ratio = est.std(axis=0, ddof=1) / np.sqrt(np.mean(sd**2, axis=0))
    for key, q in zip(KEYS, ratio):
        assert 1 / 1.5 <= q <= 1.5, (key, q)
