"""Joint input-output division (SPEC §2, eqs. 3.9-3.12) against the generating loop."""

import numpy as np
import pytest

from stmid import DivisionError, FrequencyResponse, GridError, InputError
from stmid.loop import Campaign, Hold, PIController, closed_loop_responses, combine_responses
from stmid.reference import omicron, pyadkin

FS = 50_000.0


def test_hold_closed_form():
    f = np.array([100.0, 5000.0, 25000.0])
    ts = 1 / FS
    w = 2 * np.pi * f
    # |z| = |sinc(w Ts / 2)|, phase = -w Ts / 2 (plus n samples)
    z = Hold(FS).response(f)
    np.testing.assert_allclose(np.abs(z), np.abs(np.sin(w * ts / 2) / (w * ts / 2)), rtol=1e-12)
    np.testing.assert_allclose(np.angle(z), -w * ts / 2, atol=1e-12)
    z2 = Hold(FS, extra_delay_samples=2).response(f)
    np.testing.assert_allclose(z2 / z, np.exp(-1j * w * 2 * ts), rtol=1e-12)
    np.testing.assert_array_equal(Hold(FS, enabled=False).response(f), 1.0)


def test_pi_response():
    k = PIController(2.0, 1e4).response([1000.0])
    s = 2j * np.pi * 1000.0
    assert k[0] == pytest.approx(2.0 / s + 2.0 / 1e4, rel=1e-15)


def _campaign(model, pi, f_u, f_r=None, hold=Hold(FS), variance=None):
    f_r = f_u if f_r is None else f_r
    out = {}
    for src, f in (("r", f_r), ("u", f_u)):
        cl = closed_loop_responses(model.evaluate_s(2j * np.pi * f), pi.response(f), hold.response(f))
        for ch in "yw":
            name = f"{src}2{ch}"
            var = None if variance is None else variance * np.abs(cl[name]) ** 2
            out[name] = FrequencyResponse(f, cl[name], variance=var, name=name)
    return Campaign(hold=hold, declared_pi=pi, **out)


def test_division_recovers_plant_and_controller_exactly():
    m, pi = pyadkin(), PIController(1.5, 1e4)
    f = np.geomspace(10, 20000, 400)
    c = _campaign(m, pi, f)
    g = m.evaluate_s(2j * np.pi * f)
    est = c.plant()
    for fr in (est.g1, est.g2, est.g):
        np.testing.assert_allclose(fr.h, g, rtol=1e-10)
    assert est.alignment.identical_grids
    # noise-free FRFs without coherence: variances estimated from the data (at the
    # level of the local models' bias), and both estimates are exact anyway
    assert "variances estimated from the data" in est.rule
    np.testing.assert_allclose(est.delta_db, 0, atol=1e-9)
    k = c.controller()
    np.testing.assert_allclose(k.k1.h, pi.response(f), rtol=1e-10)
    np.testing.assert_allclose(k.k2.h, pi.response(f), rtol=1e-10)
    np.testing.assert_allclose(k.dev_db, 0, atol=1e-9)


def test_division_with_different_grids_interpolates_and_reports():
    m, pi = omicron(), PIController(-1.0, 1e4)
    f_u = np.geomspace(10, 20000, 420)
    f_r = np.geomspace(12, 15000, 361)
    est = _campaign(m, pi, f_u, f_r).plant()
    al = est.alignment
    assert not al.identical_grids and set(al.interpolated) == {"r2y", "r2w"}
    assert est.g.f_hz[0] >= 12 and est.g.f_hz[-1] <= 15000
    assert al.n_points == int(np.sum((f_u >= 12) & (f_u <= 15000)))
    g = m.evaluate_s(2j * np.pi * est.g.f_hz)
    np.testing.assert_allclose(est.g1.h, g, rtol=1e-10)
    # G2 went through interpolation of a smooth response on a ~2 % log grid
    np.testing.assert_allclose(np.abs(est.g2.h / g), 1, atol=2e-3)
    assert "interpolated" in al.describe()


def test_non_overlapping_sweeps_refused():
    m, pi = omicron(), PIController(-1.0, 1e4)
    with pytest.raises(GridError, match="overlap"):
        _campaign(m, pi, np.geomspace(10, 100, 50), np.geomspace(200, 2000, 50)).plant()


def test_inverse_variance_weighting():
    f = np.array([1.0, 2.0])
    a = FrequencyResponse(f, [1.0, 1.0], variance=[1.0, 4.0], name="G1")
    b = FrequencyResponse(f, [2.0, 2.0], variance=[1.0, 1.0], name="G2")
    g, rule = combine_responses(a, b)
    # weights 1:1 -> 1.5 ; weights 1/4:1 -> (0.25 + 2) / 1.25 = 1.8
    np.testing.assert_allclose(g.h, [1.5, 1.8], rtol=1e-14)
    np.testing.assert_allclose(g.variance, [0.5, 0.8], rtol=1e-14)
    assert "inverse-variance" in rule


def test_variance_propagates_through_division():
    m, pi = pyadkin(), PIController(1.5, 1e4)
    f = np.geomspace(10, 20000, 50)
    c = _campaign(m, pi, f, variance=1e-4)  # 1 % relative std on every FRF
    est = c.plant()
    # G1 = u2y/u2w/z: relative variances add -> 2e-4 |G|^2
    np.testing.assert_allclose(est.g1.variance, 2e-4 * np.abs(est.g1.h) ** 2, rtol=1e-9)
    np.testing.assert_allclose(est.g.variance, 1e-4 * np.abs(est.g.h) ** 2, rtol=1e-9)
    assert est.z_score is not None and np.all(est.z_score < 1e-6)


def test_zero_divisor_refused_with_frequency():
    f = np.array([10.0, 20.0, 30.0])
    one = FrequencyResponse(f, np.ones(3))
    zero = FrequencyResponse(f, [1.0, 0.0, 1.0])
    with pytest.raises(DivisionError, match=r"u2w is exactly 0 at 20 Hz \(1 of 3 points\)"):  # when built
        Campaign(r2w=one, r2y=one, u2w=zero, u2y=one, hold=Hold(FS))


def _output_noise_campaign(noise_model, sigma=1e-3, seed=3):
    """Closed loop with noise v entering at y (like an r injection of -v): within a
    sweep dY = (1 - r2y) v and dW = -r2w v (hold disabled)."""
    m, pi = pyadkin(), PIController(1.5, 1e4)
    f = np.geomspace(10, 20000, 400)
    hold = Hold(FS, enabled=False)
    cl = closed_loop_responses(m.evaluate_s(2j * np.pi * f), pi.response(f), hold.response(f))
    rng = np.random.default_rng(seed)
    s = 1 - cl["r2y"]
    frs = {}
    for src in "ru":
        v = (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)) * sigma / np.sqrt(2)
        frs[f"{src}2y"] = FrequencyResponse(f, cl[f"{src}2y"] + s * v, variance=np.abs(s) ** 2 * sigma**2)
        frs[f"{src}2w"] = FrequencyResponse(f, cl[f"{src}2w"] - cl["r2w"] * v, variance=np.abs(cl["r2w"]) ** 2 * sigma**2)
    return Campaign(hold=hold, declared_pi=pi, noise_model=noise_model, **frs), m.evaluate_s(2j * np.pi * f), s


def test_output_noise_model_variances_match_the_scatter():
    camp, g_true, s = _output_noise_campaign("output")
    est = camp.plant()
    for fr in (est.g1, est.g2):
        r = np.abs(fr.h - g_true) ** 2 / fr.variance
        assert np.mean(r) == pytest.approx(1.0, abs=0.15)
    # closed form of the exact first-order error: dG1 = v / u2w -> var = sigma^2 / |u2w|^2
    # (to the noise level: the rule evaluates 1 - r2y on measured data)
    np.testing.assert_allclose(est.g1.variance, 1e-6 / np.abs(camp.u2w.h) ** 2, rtol=2e-2)
    assert "output y" in est.rule


def test_independent_rule_overestimates_correlated_noise():
    ind, _, s = _output_noise_campaign("independent")
    out, _, _ = _output_noise_campaign("output")
    ratio = ind.plant().g1.variance / out.plant().g1.variance
    # independent / exact = |S|^2 + |T|^2 with T = 1 - S (hold disabled)
    np.testing.assert_allclose(ratio, np.abs(s) ** 2 + np.abs(1 - s) ** 2, rtol=2e-2)  # noisy data in both
    assert ratio.max() > 1.15  # near crossover, where |S| and |T| are both near 1


def test_unknown_noise_model_refused():
    f = np.array([1.0, 2.0])
    one = FrequencyResponse(f, np.ones(2))
    with pytest.raises(InputError, match="noise model"):
        Campaign(r2w=one, r2y=one, u2w=one, u2y=one, hold=Hold(FS), noise_model="pink")


def test_coherence_without_averages_is_flagged_relative():
    f = np.array([10.0, 20.0, 30.0])
    fr = FrequencyResponse(f, np.ones(3), coherence=np.full(3, 0.9))
    c = Campaign(r2w=fr, r2y=fr, u2w=fr, u2y=fr, hold=Hold(FS, enabled=False))
    assert c.variances_relative and "relative" in c.variance_basis
    est = c.plant()
    assert "variances relative" in est.rule
    # n = 1: |H|^2 (1 - g2) / g2 = 1/9 per FRF; G1 = u2y/u2w adds two relative variances
    np.testing.assert_allclose(est.g1.variance, 2 / 9, rtol=1e-12)
    declared = Campaign(r2w=fr, r2y=fr, u2w=fr, u2y=fr, hold=Hold(FS, enabled=False), n_averages=10)
    assert not declared.variances_relative


@pytest.mark.parametrize("integrator", ["tustin", "backward_euler"])
def test_digital_pi_response_is_the_z_domain_law(integrator):
    # K_d(z) at z = exp(j w Ts): Tustin Ts/2 (z+1)/(z-1), backward Euler Ts z/(z-1) (plus 1/wc), ki = 2
    fs = 50_000.0
    f = np.array([10.0, 1000.0, 20_000.0])
    z = np.exp(1j * 2 * np.pi * f / fs)
    integ = (0.5 / fs) * (z + 1) / (z - 1) if integrator == "tustin" else (1 / fs) * z / (z - 1)
    pi = PIController(2.0, 1e4, integrator, fs)
    np.testing.assert_allclose(pi.response(f), 2.0 * (integ + 1e-4), rtol=1e-12)
    # far below fs both tend to the continuous K(s) = ki (1/s + 1/wc)
    np.testing.assert_allclose(pi.response([1.0]), PIController(2.0, 1e4).response([1.0]), rtol=1e-4)
    assert f"{integrator.replace('_', ' ')} integrator at 50000 Hz" in pi.describe()


def test_digital_pi_needs_fs_and_a_known_integrator():
    with pytest.raises(InputError, match="needs fs_hz"):
        PIController(2.0, 1e4, "tustin")
    with pytest.raises(InputError, match="unknown integrator"):
        PIController(2.0, 1e4, "trapez", 5e4)
