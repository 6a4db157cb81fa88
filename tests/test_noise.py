"""Noise estimated from the data alone (stmid.noise.local_noise).

Independent truth: the variances the test campaigns were generated with
(recovered exactly from their coherence, scripts/make_test_campaigns.py), and
synthetic responses with noise of known variance on log, linear and banded
grids.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.frd import FrequencyResponse
from stmid.io.campaign import load_campaign
from stmid.noise import local_noise
from stmid.reference import lyding, omicron, pyadkin

CAMPAIGNS = Path(__file__).parent / "data" / "campaigns"
MODELS = {"lyding": lyding(), "pyadkin": pyadkin(), "omicron": omicron()}
PATHS = ("r2y", "r2w", "u2y", "u2w")


def _noisy(model, f, rel_sigma, seed):
    """Response with circular complex noise of variance (rel_sigma |h|)^2."""
    rng = np.random.default_rng(seed)
    h = model.evaluate_s(2j * np.pi * f)
    var = (rel_sigma * np.abs(h)) ** 2
    noise = np.sqrt(var / 2) * (rng.normal(size=f.size) + 1j * rng.normal(size=f.size))
    return FrequencyResponse(f, h + noise), var


def _trusted(fr, name, f):
    """Points where the coherence-derived variance is exact to first order
    (SNR >= 10 dB: at lower SNR it is computed from a noise-dominated |h|) and,
    for Lyding, above the tip wander (per-point plant wander below ~150 Hz is
    real scatter the coherence does not contain)."""
    snr_db = 10 * np.log10(np.abs(fr.h) ** 2 / fr.variance)
    ok = snr_db >= 10
    if name == "lyding":
        ok &= f > 150
    return ok


@pytest.mark.parametrize("name", sorted(MODELS))
def test_campaign_variances_have_median_ratio_near_one(name):
    c = load_campaign(CAMPAIGNS / name)
    for p in PATHS:
        fr = c.frf(p)
        est = local_noise(fr.with_(variance=None, coherence=None))
        ok = _trusted(fr, name, fr.f_hz)
        ratio = est.variance[ok] / fr.variance[ok]
        # an accuracy bound, not a statistical one: the medians over 240-600 points scatter by
        # about 0.025, but the estimator reads structured responses 0.93-1.18 times the truth
        # (the 12 FRFs at the time of writing), so +-25 % is what it is held to
        assert 0.8 <= np.median(ratio) <= 1.25, (p, np.median(ratio))
        assert est.dof.min() >= 12


def test_near_the_lightly_damped_lyding_pairs():
    # the +-3 % zoom windows around every Lyding pair (dampings 0.001-0.011),
    # pooled over the pairs and the four FRFs
    c = load_campaign(CAMPAIGNS / "lyding")
    m = MODELS["lyding"]
    ratios = []
    for p in PATHS:
        fr = c.frf(p)
        est = local_noise(fr.with_(variance=None, coherence=None))
        ok = _trusted(fr, "lyding", fr.f_hz)
        near = np.zeros(len(fr), bool)
        for pair in m.pole_pairs + m.zero_pairs:
            near |= np.abs(fr.f_hz / pair.hz - 1) < 0.03
        ratios.append(est.variance[ok & near] / fr.variance[ok & near])
        assert est.rational[near].any()  # the rational model took over somewhere there
    assert 0.8 <= np.median(np.concatenate(ratios)) <= 1.25


@pytest.mark.parametrize("grid", ["log", "linear"])
def test_synthetic_grids_with_known_noise(grid):
    # Lyding over 10 Hz - 10 kHz, relative noise 1e-3: 2000 log points
    # (~1.7 points per half-power band of the 0.001 pair), or 2000 linear
    # points (5 Hz apart: the low decades are sampled coarsely in log terms)
    f = np.geomspace(10, 1e4, 2000) if grid == "log" else np.linspace(10, 1e4, 2000)
    g, var = _noisy(MODELS["lyding"], f, 1e-3, seed=4)
    est = local_noise(g)
    ratio = est.variance / var
    # an empirical regression bound: over seeds 0-15 the median was 1.026 +- 0.025 on either
    # grid (the estimator's own small bias included), and [0.92, 1.13] is 4 sd of that
    assert 0.92 <= np.median(ratio) <= 1.13
    # the band edges (first and last 20 points) too; a median of 20 ratios scatters by about
    # 0.3 (same seeds), so this catches only a gross error there
    for edge in (slice(0, 20), slice(-20, None)):
        assert 0.6 <= np.median(ratio[edge]) <= 1.6


def test_noise_free_data_give_tiny_variance_and_white_noise_its_level():
    f = np.geomspace(100, 1e4, 300)
    clean = FrequencyResponse(f, MODELS["pyadkin"].evaluate_s(2j * np.pi * f))
    rel = np.sqrt(local_noise(clean).variance) / np.abs(clean.h)
    assert np.median(rel) < 1e-5
    # a constant response with noise of variance 0.04: the estimate is 0.04
    rng = np.random.default_rng(1)
    flat = FrequencyResponse(f, 1.0 + np.sqrt(0.02) * (rng.normal(size=300) + 1j * rng.normal(size=300)))
    np.testing.assert_allclose(np.median(local_noise(flat).variance), 0.04, rtol=0.15)


def test_too_few_points_and_bad_window_are_input_errors():
    f = np.geomspace(10, 100, 10)
    with pytest.raises(InputError, match="need >= 11 points"):
        local_noise(FrequencyResponse(f, np.ones(10, complex)))
    with pytest.raises(InputError, match="odd"):
        local_noise(FrequencyResponse(f, np.ones(10, complex)), window=8)


def _strip(c):
    import dataclasses

    return dataclasses.replace(c, **{p: getattr(c, p).with_(coherence=None, variance=None) for p in PATHS})


def _on(fr, f):
    return fr.select(np.isin(fr.f_hz, f))


@pytest.mark.parametrize("name", sorted(MODELS))
def test_division_without_coherence_is_near_the_ideal_combination(name):
    # ideal: the inverse-variance combination with the true variances (the
    # campaign's coherence); estimated: the same files without coherence.
    # Median |G/G_true - 1| over the points where the ideal's standard
    # deviation is below 1 %.
    c = load_campaign(CAMPAIGNS / name)
    ideal, est = c.plant(), _strip(c).plant()
    assert "variances estimated from the data" in est.rule
    f = np.intersect1d(ideal.g.f_hz, est.g.f_hz)
    g_true = MODELS[name].evaluate_s(2j * np.pi * f)
    gi, ge = _on(ideal.g, f), _on(est.g, f)
    sel = np.sqrt(gi.variance) / np.abs(g_true) < 0.01
    err_ideal = np.median(np.abs(gi.h[sel] / g_true[sel] - 1))
    err_est = np.median(np.abs(ge.h[sel] / g_true[sel] - 1))
    err_mean = np.median(np.abs(0.5 * (_on(est.g1, f).h + _on(est.g2, f).h)[sel] / g_true[sel] - 1))
    assert err_est <= 1.3 * err_ideal, (err_est, err_ideal)
    assert err_est < err_mean  # better than the unweighted mean it replaces


def test_windows_in_chunks_give_the_same_bits(monkeypatch):
    """A million points at once took about 6 GB (the models' stacks); in
    chunks the estimate is the same to the last bit (each window's rows alone)."""
    import stmid.noise as noise_mod
    from stmid.reference import pyadkin

    f = np.geomspace(10.0, 20_000.0, 3001)
    rng = np.random.default_rng(3)
    h = pyadkin().response(f).h * (1 + 0.01 * (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)))
    g = FrequencyResponse(f, h)
    whole = noise_mod.local_noise(g)
    monkeypatch.setattr(noise_mod, "WINDOW_CHUNK", 257)
    chunked = noise_mod.local_noise(g)
    np.testing.assert_array_equal(chunked.variance, whole.variance)
