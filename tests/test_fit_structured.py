"""Structured refinement (stmid.fit.structured): Jacobian, optimum, bounds."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.fit.structured import DELAY_UNIT_S, LOG_MAX_REL_STD, ParameterLayout, _Residual, refine_structured
from stmid.frd import FrequencyResponse
from stmid.model import Pair
from stmid.reference import lyding, omicron, pyadkin

from _fit_data import noisy_response


def _residual_case(factory):
    """A model, data from it with a 2 % error, and variances that make the
    top decade noisy (complex residuals there in a log fit)."""
    m = replace(factory(), real_zeros_hz=(-3000.0, 700.0))  # real zeros of both signs as well
    f = np.geomspace(10, 20000, 80)
    h = m.response(f).h * (1.0 + 0.02 * np.exp(1j * np.linspace(0.0, 7.0, f.size)))
    var = (np.abs(h) * np.where(f > 2000.0, 0.3, 0.01)) ** 2
    return m, FrequencyResponse(f, h, var)


@pytest.mark.parametrize("kind", ["log", "complex"])
@pytest.mark.parametrize("fit_delay", [True, False])
@pytest.mark.parametrize("factory", [lyding, pyadkin, omicron])
def test_compiled_residual_is_the_models_and_its_jacobian_the_finite_differences(factory, kind, fit_delay):
    m, g = _residual_case(factory)
    lay = ParameterLayout.of(replace(m, dc_gain=-m.dc_gain), f_ref_hz=20000.0, fit_delay=fit_delay)
    fixed_delay_s = 0.0 if fit_delay else 2e-6
    x = lay.pack(replace(m, dc_gain=-m.dc_gain)) * 1.01
    res = _Residual(g, lay, kind, None, fixed_delay_s)
    r, jac = res.evaluate(x)
    # the residual against ResonantModel's own evaluation (module docstring of stmid.fit.structured)
    model = replace(lay.unpack(x), delay_s=lay.unpack(x).delay_s + fixed_delay_s)
    gm = model.response(g.f_hz).h
    sig_ln = np.sqrt(g.variance / 2) / np.abs(g.h)
    noisy = (np.sqrt(g.variance) > LOG_MAX_REL_STD * np.abs(g.h)) if kind == "log" else np.ones(len(g), bool)
    assert 0 < noisy.sum() < len(g) or kind == "complex"
    want = np.log(gm / g.h) / sig_ln
    want[noisy] = ((gm - g.h) / np.sqrt(g.variance / 2))[noisy]
    np.testing.assert_allclose(r, np.concatenate([want.real, want.imag]), rtol=1e-9, atol=1e-9 * np.max(np.abs(r)))
    for k in range(lay.size):
        step = 1e-6 * max(1.0, abs(x[k]))
        xp, xm = x.copy(), x.copy()
        xp[k] += step
        xm[k] -= step
        fd = (res.evaluate(xp)[0] - res.evaluate(xm)[0]) / (2 * step)
        if k == 1 and not fit_delay:
            fd = 0.0 * fd  # a fixed delay is no parameter: its column is zero
        np.testing.assert_allclose(jac[:, k], fd, rtol=1e-5, atol=1e-7 * np.max(np.abs(jac)) + 1e-12)


def test_the_delay_parameter_is_in_microseconds_in_the_layout_and_the_compiled_residual():
    # the layout packs a 37 us delay as 37.0, and one unit more of that parameter turns
    # the compiled log residual's phase by -omega * 1 us (closed form: arg e^{-j omega T})
    m = replace(pyadkin(), delay_s=37e-6)
    f = np.geomspace(10, 20000, 40)
    h = m.response(f).h
    g = FrequencyResponse(f, h, (1e-3 * np.abs(h)) ** 2)
    lay = ParameterLayout.of(m, f_ref_hz=20000.0)
    x = lay.pack(m)
    assert x[1] == pytest.approx(37.0, rel=1e-12)
    res = _Residual(g, lay, "log", None, 0.0)
    x_later = x.copy()
    x_later[1] += 1.0
    turn = res.evaluate(x_later)[0][f.size :] - res.evaluate(x)[0][f.size :]
    sig_ln = np.sqrt(g.variance / 2) / np.abs(h)
    np.testing.assert_allclose(turn * sig_ln, -2 * np.pi * f * 1e-6, rtol=1e-9, atol=1e-12)
    assert DELAY_UNIT_S == 1e-6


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


def _solve_case(factory, kind):
    m, g = _residual_case(factory)
    lay = ParameterLayout.of(m, f_ref_hz=20000.0)
    lo, hi = lay.bounds(float(g.f_hz[0]), float(g.f_hz[-1]), 1e-4)
    x0 = np.clip(lay.pack(m) * 1.02, lo + 1e-9, hi - 1e-9)
    return lay, _Residual(g, lay, kind, None, 0.0), x0, lo, hi


@pytest.mark.parametrize("kind", ["log", "complex"])
@pytest.mark.parametrize("factory", [lyding, pyadkin, omicron])
def test_compiled_refinement_takes_the_reference_methods_steps(factory, kind):
    # the compiled solver (sf_kernel.solve) against bounded_lm's numpy
    # reference on the same residual: same evaluations, same solution
    from stmid.fit.bounded_lm import least_squares_bounded

    _, res, x0, lo, hi = _solve_case(factory, kind)
    want = least_squares_bounded(res.evaluate, x0, lo, hi, max_nfev=400, tol=1e-10)
    got = res.solve(x0, lo, hi, max_nfev=400, tol=1e-10)
    assert got.status == want.status and got.converged
    assert got.nfev == want.nfev
    np.testing.assert_allclose(got.x, want.x, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(got.r @ got.r, want.r @ want.r, rtol=1e-12)
    np.testing.assert_allclose(got.jac, res.evaluate(got.x)[1], rtol=1e-12, atol=1e-14)
    np.testing.assert_array_equal(got.active_mask, want.active_mask)


@pytest.mark.parametrize("factory", [lyding, pyadkin, omicron])
def test_compiled_refinement_recovers_the_model_of_exact_data(factory):
    m = factory()
    f = np.geomspace(10, 20000, 120)
    g = FrequencyResponse(f, m.response(f).h, None)
    lay = ParameterLayout.of(m, f_ref_hz=20000.0)
    lo, hi = lay.bounds(10.0, 20000.0, 1e-4)
    res = _Residual(g, lay, "log", None, 0.0)
    sol = res.solve(np.clip(lay.pack(m) * 1.01, lo + 1e-9, hi - 1e-9), lo, hi, max_nfev=400, tol=1e-12)
    assert sol.converged
    assert sol.r @ sol.r < 1e-16 * len(f)
    # the same model (pairs of a kind may trade places: compare them sorted)
    got, want = lay.unpack(sol.x).to_dict(), m.to_dict()
    assert got["dc_gain"] == pytest.approx(want["dc_gain"], rel=1e-8)
    assert got["delay_s"] == pytest.approx(want["delay_s"], rel=1e-7, abs=1e-13)
    np.testing.assert_allclose(got["real_poles_hz"], want["real_poles_hz"], rtol=1e-7)
    np.testing.assert_allclose(got["real_zeros_hz"], want["real_zeros_hz"], rtol=1e-7)
    for key in ("pole_pairs", "zero_pairs"):
        for name in ("hz", "damping"):
            np.testing.assert_allclose([p[name] for p in got[key]], [p[name] for p in want[key]], rtol=1e-7)


def test_compiled_refinement_needs_a_start_inside_its_bounds():
    _, res, x0, lo, hi = _solve_case(pyadkin, "log")
    with pytest.raises(ValueError, match="strictly inside"):
        res.solve(np.where(np.arange(x0.size) == 1, hi, x0), lo, hi, max_nfev=10, tol=1e-10)


def test_a_start_with_a_non_finite_residual_is_refused_by_both_solvers():
    from stmid.fit.bounded_lm import least_squares_bounded

    m, g = _residual_case(pyadkin)
    lay = ParameterLayout.of(m, f_ref_hz=20000.0)
    lo, hi = lay.bounds(float(g.f_hz[0]), float(g.f_hz[-1]), 1e-4)
    x0 = np.clip(lay.pack(m), lo + 1e-9, hi - 1e-9)
    x0[0] = 800.0  # |C| = e^800 overflows: the complex residual is infinite
    res = _Residual(g, lay, "complex", None, 0.0)
    assert not np.isfinite(res.evaluate(x0)[0]).all()
    with pytest.raises(ValueError, match="not finite at the start"):
        res.solve(x0, lo, hi, max_nfev=10, tol=1e-10)
    with pytest.raises(ValueError, match="not finite at the start"):
        least_squares_bounded(res.evaluate, x0, lo, hi, max_nfev=10, tol=1e-10)


@pytest.mark.parametrize("seed", range(12))
def test_compiled_refinement_on_random_problems_stays_inside_descends_and_agrees(seed):
    # random perturbations of a reference model (every parameter by up to
    # 10 %) on data with 1 % noise: the compiled solver stays inside the
    # bounds and never ends above its start; where the numpy reference
    # converges it converges too, to the same sum of squares (their paths may
    # part in the last digits over a hundred steps of a hard start; a start
    # may also sit in a valley that 400 evaluations do not leave, Omicron's
    # right-half-plane zero pair makes some)
    from stmid.fit.bounded_lm import least_squares_bounded

    rng = np.random.default_rng(seed)
    factory = (lyding, pyadkin, omicron)[seed % 3]
    kind = ("log", "complex")[seed % 2]
    m = factory()
    f = np.geomspace(10, 20000, 90)
    h = m.response(f).h * (1.0 + 0.01 * (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)))
    g = FrequencyResponse(f, h, (0.01 * np.abs(h)) ** 2)
    lay = ParameterLayout.of(m, f_ref_hz=20000.0)
    lo, hi = lay.bounds(10.0, 20000.0, 1e-4)
    x0 = lay.pack(m) * (1.0 + 0.1 * rng.uniform(-1.0, 1.0, lay.size))
    x0 = np.clip(x0, lo + 1e-9 * np.minimum(hi - lo, 1.0), hi - 1e-9 * np.minimum(hi - lo, 1.0))
    res = _Residual(g, lay, kind, None, 0.0)
    r0 = res.evaluate(x0)[0]
    got = res.solve(x0, lo, hi, max_nfev=400, tol=1e-10)
    want = least_squares_bounded(res.evaluate, x0, lo, hi, max_nfev=400, tol=1e-10)
    assert np.all(got.x >= lo) and np.all(got.x <= hi)
    assert got.r @ got.r <= r0 @ r0
    if want.converged:
        assert got.converged
        np.testing.assert_allclose(got.r @ got.r, want.r @ want.r, rtol=1e-6)


def test_with_fewer_residuals_than_parameters_both_solvers_take_the_same_steps():
    # 6 points (12 residuals) for pyadkin's 14 parameters: the step's SVD is
    # then of J D^-1 itself, not of the triangle of a QR of [J D^-1, r]
    from stmid.fit.bounded_lm import least_squares_bounded

    m = pyadkin()
    f = np.geomspace(100.0, 20000.0, 6)
    g = FrequencyResponse(f, m.response(f).h * (1.0 + 0.01j), None)
    lay = ParameterLayout.of(m, f_ref_hz=20000.0)
    assert 2 * f.size < lay.size
    lo, hi = lay.bounds(100.0, 20000.0, 1e-4)
    x0 = np.clip(lay.pack(m) * 1.02, lo + 1e-9, hi - 1e-9)
    res = _Residual(g, lay, "log", None, 0.0)
    want = least_squares_bounded(res.evaluate, x0, lo, hi, max_nfev=50, tol=1e-10)
    got = res.solve(x0, lo, hi, max_nfev=50, tol=1e-10)
    assert got.nfev == want.nfev and got.status == want.status
    np.testing.assert_allclose(got.r @ got.r, want.r @ want.r, rtol=1e-9)
    np.testing.assert_allclose(got.x, want.x, rtol=1e-8, atol=1e-9)
    assert got.r @ got.r < 1e-3 * (res.evaluate(x0)[0] @ res.evaluate(x0)[0])


def test_a_parameter_pressed_against_its_bound_is_reported_on_it():
    """A right-half-plane real zero at -f_min/1000 lies beyond the bound
    |z| >= f_min/100 (REAL_MIN_DIVISOR): the optimum is on that bound, and the
    fit says so even where the last step stopped a fraction short of it (the
    Keysight export: 6e-10 inside, reported as an ordinary "-10 +- 72 MHz")."""
    from stmid.fit.structured import REAL_MIN_DIVISOR
    from stmid.model import ResonantModel

    f = np.geomspace(1e3, 1e6, 200)
    truth = ResonantModel(1.0, real_poles_hz=(2e5,), real_zeros_hz=(-1.0,))
    g = truth.response(f)
    g = FrequencyResponse(f, g.h, (1e-3 * np.abs(g.h)) ** 2)
    start = replace(truth, real_zeros_hz=(-f[0] / 20.0,))
    r = refine_structured(g, start, residual="log", max_nfev=200)
    assert r.model.real_zeros_hz[0] == pytest.approx(-f[0] / REAL_MIN_DIVISOR, rel=1e-5)
    assert "real_zero_0" in r.at_bound
