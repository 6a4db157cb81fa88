"""Structured refinement (stmid.fit.structured): Jacobian, optimum, bounds."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.fit.structured import ParameterLayout, refine_structured
from stmid.model import Pair
from stmid.reference import lyding, omicron, pyadkin
from stmid.units import TWO_PI

from _fit_data import noisy_response


@pytest.mark.parametrize("factory", [lyding, pyadkin, omicron])
def test_analytic_jacobian_matches_finite_differences(factory):
    m = factory()
    lay = ParameterLayout.of(m, f_ref_hz=20000.0)
    x = lay.pack(m)
    s = 1j * TWO_PI * np.geomspace(10, 20000, 50)
    lng, jac = lay.log_response_and_jacobian(x, s)
    # ln G itself against the model's own evaluation (principal branch aside).
    np.testing.assert_allclose(np.exp(lng), m.evaluate_s(s), rtol=1e-10)
    for k in range(lay.size):
        h = 1e-6 * max(1.0, abs(x[k]))
        xp, xm = x.copy(), x.copy()
        xp[k] += h
        xm[k] -= h
        fd = (lay.log_response_and_jacobian(xp, s)[0] - lay.log_response_and_jacobian(xm, s)[0]) / (2 * h)
        np.testing.assert_allclose(jac[:, k], fd, rtol=1e-5, atol=1e-7 * np.max(np.abs(fd)) + 1e-12)


def test_pack_unpack_round_trip():
    m = pyadkin()
    lay = ParameterLayout.of(m, f_ref_hz=20000.0)
    a, b = lay.unpack(lay.pack(m)).to_dict(), m.to_dict()
    for key in ("dc_gain", "delay_s"):
        assert a[key] == pytest.approx(b[key], rel=1e-12)
    np.testing.assert_allclose(a["real_zeros_hz"], b["real_zeros_hz"], rtol=1e-12)
    for key in ("pole_pairs", "zero_pairs"):
        np.testing.assert_allclose([p["hz"] for p in a[key]], [p["hz"] for p in b[key]], rtol=1e-12)
        np.testing.assert_allclose([p["damping"] for p in a[key]], [p["damping"] for p in b[key]], rtol=1e-12)


def _perturbed(m, df=1.01, dz=1.3):
    return replace(
        m,
        dc_gain=m.dc_gain * 1.05,
        delay_s=m.delay_s * 0.95,
        real_poles_hz=tuple(p * df for p in m.real_poles_hz),
        pole_pairs=tuple(Pair(p.hz * df, min(p.damping * dz, 0.9)) for p in m.pole_pairs),
        zero_pairs=tuple(Pair(p.hz / df, max(min(p.damping * dz, 0.9), -0.9)) for p in m.zero_pairs),
    )


@pytest.mark.parametrize("residual", ["log", "complex"])
def test_refinement_from_perturbed_start(residual):
    m = pyadkin()
    g = noisy_response(m, seed=11)
    r = refine_structured(g, _perturbed(m), residual=residual)
    assert r.converged
    assert 0.85 < r.chi2_per_dof < 1.15
    fm = r.model
    assert fm.delay_s == pytest.approx(m.delay_s, abs=0.5e-6)
    for p, q in zip(fm.pole_pairs + fm.zero_pairs, m.pole_pairs + m.zero_pairs):
        assert p.hz == pytest.approx(q.hz, rel=1e-3)
        assert p.damping == pytest.approx(q.damping, rel=0.05)


def test_right_half_plane_zero_pair_and_sign_kept():
    m = omicron()
    g = noisy_response(m, seed=2)
    r = refine_structured(g, _perturbed(m, df=1.02, dz=0.8))
    assert r.model.dc_gain < 0
    assert r.model.zero_pairs[0].damping == pytest.approx(-0.8784, abs=0.01)
    assert r.model.zero_pairs[0].hz == pytest.approx(5848.0, rel=2e-3)


def test_fixed_delay_is_kept():
    m = pyadkin()
    g = noisy_response(m, seed=1)
    start = replace(_perturbed(m), delay_s=72e-6)
    r = refine_structured(g, start, fit_delay=False)
    assert r.model.delay_s == 72e-6
    assert np.all(r.jacobian[:, 1] == 0)
    # the wrong delay cannot be absorbed: the fit is far above the noise.
    assert r.chi2_per_dof > 5


def test_budget_exhausted_is_not_converged():
    m = lyding()
    g = noisy_response(m, seed=4)
    r = refine_structured(g, _perturbed(m, df=1.003), max_nfev=2)
    assert not r.converged


def test_too_few_points():
    m = lyding()
    g = noisy_response(m, f_hz=np.geomspace(100, 5000, 11))
    with pytest.raises(InputError, match="too few"):
        refine_structured(g, m)


def test_log_fit_takes_complex_residuals_where_snr_is_low(monkeypatch):
    """Omicron with relative noise rising from 1e-3 to 1.5 at 20 kHz (its
    roll-off), 20 seeds: with the complex residual above 10 % relative noise
    the RHP zero pair's mean is within 3 standard errors of the truth
    (measured: +20 Hz, s.e. 24 Hz) and the real-pole bias is halved; with log
    residuals everywhere, ln of noise-dominated points biases both (zero pair
    -77 Hz, s.e. 13 Hz; real pole +17 Hz against +8 Hz)."""
    import stmid.fit.structured as structured
    from stmid.frd import FrequencyResponse

    m = omicron()
    f = np.geomspace(10.0, 20_000.0, 200)
    h = m.response(f).h
    var = ((1e-3 + 1.5 * (f / 20_000.0) ** 2) * np.abs(h)) ** 2
    est, default = {}, structured.LOG_MAX_REL_STD
    for limit in (default, np.inf):
        monkeypatch.setattr(structured, "LOG_MAX_REL_STD", limit)
        fits = []
        for seed in range(20):
            rng = np.random.default_rng(seed)
            noise = (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size)) * np.sqrt(var / 2)
            r = refine_structured(FrequencyResponse(f, h + noise, variance=var), m, residual="log")
            fits.append([r.model.zero_pairs[0].hz, r.model.real_poles_hz[1]])
        est[limit] = np.array(fits)
    hybrid, log_only = est[default], est[np.inf]
    truth = np.array([m.zero_pairs[0].hz, m.real_poles_hz[1]])
    se = hybrid.std(axis=0, ddof=1) / np.sqrt(20)
    assert abs(hybrid[:, 0].mean() - truth[0]) < 3 * se[0]
    assert abs(log_only[:, 0].mean() - truth[0]) > 3 * log_only[:, 0].std(ddof=1) / np.sqrt(20)
    assert np.all(np.abs(hybrid.mean(axis=0) - truth) < np.abs(log_only.mean(axis=0) - truth))
