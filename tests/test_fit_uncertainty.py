"""Parameter uncertainty from the Jacobian (stmid.fit.uncertainty) against
closed forms and the Monte-Carlo spread of repeated noisy fits."""

from __future__ import annotations

import json
import warnings
from dataclasses import replace

import numpy as np
import pytest
from _fit_data import log_grid, noisy_response

from stmid.errors import InputError
from stmid.fit import FitWarning, fit_plant
from stmid.fit.structured import ParameterLayout, StructuredFit, parameter_names
from stmid.fit.uncertainty import (
    ParameterCovariance,
    bound_parameters,
    fit_covariance,
    model_uncertainty,
    parameter_covariance,
)
from stmid.model import ResonantModel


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


def test_zero_column_is_undetermined_not_certain():
    # a parameter with no influence on the residuals: infinite variance, a
    # warning that names it, never 0; the other parameter keeps 1/N exactly
    j = np.column_stack([np.ones(5), np.zeros(5)])
    with pytest.warns(FitWarning, match=r"not determined by the data.*: b$"):
        cov = parameter_covariance(j, chi2=1.0, dof=3, known_variance=True, names=["a", "b"])
    assert cov[1, 1] == np.inf
    assert np.isnan(cov[0, 1]) and np.isnan(cov[1, 0])
    np.testing.assert_allclose(cov[0, 0], 1 / 5, rtol=1e-12)


def test_duplicated_columns_are_both_undetermined():
    # y = (x0 + x1) a + x2 b: only the sum x0 + x1 is seen, so x0 and x1 are
    # infinite; x2 is estimable and its variance is that of the 2-column
    # problem [a, b] (closed form: the inverse of its normal matrix)
    rng = np.random.default_rng(4)
    a, b = rng.standard_normal(20), rng.standard_normal(20)
    j = np.column_stack([a, a, b])
    with pytest.warns(FitWarning, match="x0, x1"):
        cov = parameter_covariance(j, chi2=1.0, dof=17, known_variance=True, names=["x0", "x1", "x2"])
    sd = np.sqrt(np.diag(cov))
    assert sd[0] == np.inf and sd[1] == np.inf
    two = np.column_stack([a, b])
    np.testing.assert_allclose(cov[2, 2], np.linalg.inv(two.T @ two)[1, 1], rtol=1e-10)
    assert np.isnan(cov[0, 2]) and np.isnan(cov[2, 1])


def test_fewer_residuals_than_parameters_leaves_the_null_direction_undetermined():
    # 2 equations, 3 unknowns: null vector (1, 1, -1)/sqrt(3) touches all three
    j = np.array([[1.0, 0.0, 1.0], [0.0, 1.0, 1.0]])
    with pytest.warns(FitWarning, match="parameter 0, parameter 1, parameter 2"):
        cov = parameter_covariance(j, chi2=0.0, dof=1, known_variance=True)
    assert np.all(np.diag(cov) == np.inf)


def test_well_determined_linear_problem_is_sigma2_inverse_normal_matrix():
    # unknown variance: sigma^2 = chi2/dof times (A^T A)^-1, columns of very
    # different scale (the normalisation must not change the answer)
    rng = np.random.default_rng(5)
    a = rng.standard_normal((40, 4)) * np.array([1e-3, 1.0, 1e3, 10.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no warning for a determined problem
        cov = parameter_covariance(a, chi2=72.0, dof=36, known_variance=False)
    np.testing.assert_allclose(cov, 2.0 * np.linalg.inv(a.T @ a), rtol=1e-10, atol=0)


def test_fixed_parameter_is_zero_and_not_warned():
    # the delay column zeroed because the delay was not fitted: sd 0, no warning,
    # and the free parameters as if the column were absent
    rng = np.random.default_rng(6)
    a = rng.standard_normal((30, 3))
    j = np.column_stack([a[:, 0], np.zeros(30), a[:, 1:]])
    expected = np.linalg.inv(a.T @ a)
    for fixed in (["delay_s"], np.array([False, True, False, False]), [1]):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            cov = parameter_covariance(
                j, chi2=1.0, dof=27, known_variance=True, names=["c", "delay_s", "p", "q"], fixed=fixed
            )
        assert np.all(cov[1] == 0.0) and np.all(cov[:, 1] == 0.0)
        np.testing.assert_allclose(cov[np.ix_([0, 2, 3], [0, 2, 3])], expected, rtol=1e-10)


def test_fixed_and_undetermined_together():
    # a fixed zero column and a duplicated pair: the fixed one 0, the pair inf
    a = np.linspace(1.0, 2.0, 10)
    j = np.column_stack([np.zeros(10), a, a])
    with pytest.warns(FitWarning, match="p, q"):
        cov = parameter_covariance(j, chi2=1.0, dof=8, known_variance=True, names=["t", "p", "q"], fixed=["t"])
    assert np.all(cov[0] == 0.0) and np.all(cov[:, 0] == 0.0)
    assert cov[1, 1] == np.inf and cov[2, 2] == np.inf and np.isnan(cov[1, 2])


@pytest.mark.parametrize(
    "fixed,message",
    [(["nope"], "'nope' is not a parameter"), ([True, False], "fixed mask of 2 entries for 3"), ([3], "index 3 out of range")],
)
def test_bad_fixed_is_an_input_error(fixed, message):
    with pytest.raises(InputError, match=message):
        parameter_covariance(np.eye(3), chi2=1.0, dof=1, known_variance=True, names=["a", "b", "c"], fixed=fixed)


def test_parameter_covariance_object_correlation_and_json():
    # hand-made 3x3: one undetermined (index 2), correlation closed form
    mat = np.array([[4.0, 1.2, np.nan], [1.2, 1.0, np.nan], [np.nan, np.nan, np.inf]])
    pc = ParameterCovariance(("a", "b", "c"), ("u", "v", "w"), mat, undetermined=("c",))
    np.testing.assert_allclose(pc.sd, [2.0, 1.0, np.inf], rtol=0, atol=0)
    corr = pc.correlation()
    np.testing.assert_allclose(corr[:2, :2], [[1.0, 0.6], [0.6, 1.0]], rtol=1e-15)
    assert np.all(np.isnan(corr[2])) and np.all(np.isnan(corr[:, 2]))
    with pytest.raises(ValueError):
        pc.matrix[0, 0] = 1.0  # read-only
    assert pc.strongly_correlated(0.5) == [("a", "b", pytest.approx(0.6, rel=1e-15))]
    assert pc.strongly_correlated(0.6) == []
    d = json.loads(json.dumps(pc.to_dict(), allow_nan=False))
    assert d["matrix"][2] == [None, None, None] and d["matrix"][0] == [4.0, 1.2, None]
    assert d["undetermined"] == ["c"] and "not determined" in d["null_means"]
    back = ParameterCovariance.from_dict(d)
    np.testing.assert_array_equal(back.matrix, mat)  # inf on the diagonal, NaN off it
    assert back.names == pc.names and back.coordinates == pc.coordinates


def _pair_crossed_fit():
    """A StructuredFit whose layout holds the 3 kHz pair before the 1 kHz pair
    (the refinement moved them past each other), with a diagonal Jacobian so
    that each parameter's variance is known in closed form: 1/w_k^2."""
    model = ResonantModel(10.0, 0.0, (), (), ((1000.0, 0.1), (3000.0, 0.2)), ())
    layout = ParameterLayout.of(model, f_ref_hz=5000.0)
    x = np.array([np.log(10.0), 0.0, np.log(3000.0), 0.2, np.log(1000.0), 0.1])
    w = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    jac = np.vstack([np.diag(w), np.zeros((4, 6))])
    return StructuredFit(
        model=layout.unpack(x), layout=layout, x=x, jacobian=jac, chi2=1.0, dof=4, known_variance=True,
        residual="log", nfev=1, converged=True, message="", at_bound=("pole_pair_0_damping",),
    ), w


def test_fit_covariance_and_bounds_follow_the_sorted_model():
    sf, w = _pair_crossed_fit()
    pc = fit_covariance(sf)
    assert pc.names == tuple(parameter_names(sf.layout))
    # sorted order: the 1 kHz pair (layout 4, 5) first
    np.testing.assert_allclose(pc.sd, 1.0 / w[[0, 1, 4, 5, 2, 3]], rtol=1e-12)
    assert sf.model.pole_pairs[1].damping == pytest.approx(0.2, rel=1e-12)
    # the layout's pair 0 (3 kHz) is the model's pair 1
    assert bound_parameters(sf) == ("pole_pair_1_damping",)
    u = model_uncertainty(sf, pc)
    assert u["pole_pairs"][0]["damping"] == pytest.approx(1 / 6, rel=1e-12)
    assert u["pole_pairs"][0]["hz"] == pytest.approx(1000.0 / 5, rel=1e-12)  # d f = f d(ln f)
    # the old call with a layout-order matrix gives the same
    u_old = model_uncertainty(sf, np.diag(1.0 / w**2))
    assert _flat(u_old).keys() == _flat(u).keys()
    for key, value in _flat(u).items():
        assert _flat(u_old)[key] == pytest.approx(value, rel=1e-12), key


def _flat(d, prefix=""):
    """Nested dicts/lists of numbers as {"a.0.hz": value} (pytest.approx
    compares flat mappings only)."""
    if isinstance(d, dict):
        items = d.items()
    elif isinstance(d, list):
        items = enumerate(d)
    else:
        return {prefix: d}
    out = {}
    for k, v in items:
        out.update(_flat(v, f"{prefix}.{k}" if prefix else str(k)))
    return out


def test_fit_covariance_fixes_an_unfitted_delay():
    sf, _ = _pair_crossed_fit()
    jac = sf.jacobian.copy()
    jac[:, 1] = 0.0
    sf = replace(sf, layout=replace(sf.layout, fit_delay=False), jacobian=jac)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pc = fit_covariance(sf)
    assert pc.fixed == ("delay_s",) and pc.undetermined == () and pc.sd[1] == 0.0
    assert model_uncertainty(sf, pc)["delay_s"] == 0.0


def test_fit_covariance_undetermined_pair_gives_inf_in_model_units():
    sf, _ = _pair_crossed_fit()
    jac = sf.jacobian.copy()
    jac[:, 2] = 0.0  # the 3 kHz pair's frequency (layout 2) unseen
    with pytest.warns(FitWarning, match="pole_pair_1_hz"):
        pc = fit_covariance(replace(sf, jacobian=jac))
    assert pc.undetermined == ("pole_pair_1_hz",)
    u = model_uncertainty(sf, pc)
    assert u["pole_pairs"][1]["hz"] == np.inf and u["pole_pairs"][0]["hz"] == pytest.approx(200.0, rel=1e-12)


SMALL = ResonantModel(-300.0, 50e-6, (800.0,), (), ((2000.0, 0.02),), ((2600.0, 0.03),), name="small")
KEYS = ("dc_gain_db", "delay_s", "real_pole", "pole_hz", "pole_damping", "zero_hz", "zero_damping")


def _values(m, u):
    return (
        [m.dc_gain_db, m.delay_s, m.real_poles_hz[0], m.pole_pairs[0].hz, m.pole_pairs[0].damping,
         m.zero_pairs[0].hz, m.zero_pairs[0].damping],
        [u["dc_gain_db"], u["delay_s"], u["real_poles_hz"][0], u["pole_pairs"][0]["hz"],
         u["pole_pairs"][0]["damping"], u["zero_pairs"][0]["hz"], u["zero_pairs"][0]["damping"]],
    )


def _monte_carlo(n_repeats, with_variance, rel_lo=0.03, zoom=False):
    f = log_grid(300, 10, 10000)
    if zoom:
        # +-10 % windows of 60 points around the pair frequencies, as an
        # experimenter adds after a coarse first sweep (the test campaigns do too)
        f = np.unique(np.concatenate([f] + [np.linspace(0.9 * p, 1.1 * p, 60) for p in (2000.0, 2600.0)]))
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
    # within a factor 1.5 (30 repeats: the sample std itself scatters ~13 %)
    for key, q in zip(KEYS, ratio):
        assert 1 / 1.5 <= q <= 1.5, (key, q)
    # and the estimates are unbiased within 3 standard errors of the mean
    truth = [SMALL.dc_gain_db, SMALL.delay_s, 800.0, 2000.0, 0.02, 2600.0, 0.03]
    for key, m, t, e in zip(KEYS, est.mean(axis=0), truth, empirical):
        assert abs(m - t) <= 3 * e / np.sqrt(len(est)) + 1e-12, key


@pytest.mark.slow
def test_stated_uncertainty_matches_monte_carlo_unknown_variance():
    # no variances: estimated from the data (stmid.noise), covariance scaled
    # by chi2/dof. On the coarse 300-point grid alone (two points per
    # half-power band of the 2 kHz pair) the local rational model near the
    # pair absorbs part of the noise and the stated sd of its frequency is
    # 1.7x too small; with the zoom windows it is within the factor 1.5.
    est, sd = _monte_carlo(20, with_variance=False, rel_lo=0.01, zoom=True)
    ratio = est.std(axis=0, ddof=1) / np.sqrt(np.mean(sd**2, axis=0))
    for key, q in zip(KEYS, ratio):
        assert 1 / 1.5 <= q <= 1.5, (key, q)
