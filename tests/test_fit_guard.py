"""Band selection, masking and the G1/G2 low-frequency guard (stmid.fit.guard)."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

from stmid.errors import GridError, InputError
from stmid.fit import FitWarning, fit_plant, g1_g2_guard, select_band
from stmid.frd import FrequencyResponse
from stmid.reference import pyadkin

from _fit_data import noisy_response


def _pair_with_wander(model, *, wander_db=1.8, f_wander_hz=40.0, seed=0, isolated_hz=None):
    """G1 and G2 with independent noise; G1 also wanders (log-normal, std
    ``wander_db``) below ``f_wander_hz`` as after a tip crash (seed Fig. 3.8)."""
    g1 = noisy_response(model, seed=seed)
    g2 = noisy_response(model, seed=seed + 1000)
    rng = np.random.default_rng(seed + 7)
    f = g1.f_hz
    low = f < f_wander_hz
    dev = np.ones(len(f), complex)
    dev[low] = np.exp(wander_db / 8.686 * rng.standard_normal(low.sum()) + 1j * 0.1 * rng.standard_normal(low.sum()))
    if isolated_hz is not None:
        dev[np.argmin(np.abs(f - isolated_hz))] *= 1.3
    g1 = g1.with_(h=g1.h * dev)
    w1, w2 = 1 / g1.variance, 1 / g2.variance
    g = FrequencyResponse(f, (w1 * g1.h + w2 * g2.h) / (w1 + w2), 1 / (w1 + w2), name="G")
    return g, g1, g2


def test_guard_masks_the_wandering_low_band_and_downweights_isolated_points():
    g, g1, g2 = _pair_with_wander(pyadkin(), isolated_hz=1000.0)
    gr = g1_g2_guard(g1, g2, variance=g.variance)
    assert gr.cutoff_hz is not None and 30.0 <= gr.cutoff_hz < 40.0
    assert np.array_equal(gr.masked, g.f_hz <= gr.cutoff_hz)
    k = int(np.argmin(np.abs(g.f_hz - 1000.0)))
    assert gr.downweighted[k] and gr.downweighted.sum() <= 3
    # inflated to |G1 - G2|^2 / 4 there, untouched elsewhere above the cutoff
    assert gr.variance[k] == pytest.approx(abs(g1.h[k] - g2.h[k]) ** 2 / 4, rel=1e-12)
    other = ~gr.downweighted & ~gr.masked
    np.testing.assert_array_equal(gr.variance[other], g.variance[other])
    assert "masked" in gr.message()


def test_guard_changes_nothing_when_g1_and_g2_agree():
    g1 = noisy_response(pyadkin(), seed=1)
    g2 = noisy_response(pyadkin(), seed=2)
    gr = g1_g2_guard(g1, g2)
    assert gr.cutoff_hz is None and not gr.masked.any()
    # e^-9 per point: at most a stray point of 600
    assert gr.downweighted.sum() <= 2
    # z has mean 1 under agreement
    assert np.mean(gr.statistic) == pytest.approx(1.0, abs=0.15)


def test_guard_without_variances_uses_relative_disagreement():
    g, g1, g2 = _pair_with_wander(pyadkin(), seed=3)
    gr = g1_g2_guard(g1.with_(variance=None), g2.with_(variance=None))
    assert gr.variance is None
    assert gr.cutoff_hz is not None and 25.0 <= gr.cutoff_hz < 40.0


def test_fit_with_guard_recovers_the_model_and_reports_the_mask():
    truth = pyadkin()
    g, g1, g2 = _pair_with_wander(truth, seed=5)
    with pytest.warns(FitWarning, match="masked"):
        r = fit_plant(g, g1=g1, g2=g2)
    assert r.fit["f_min_hz"] >= 30.0
    assert abs(r.model.dc_gain_db - truth.dc_gain_db) < 0.2
    assert 0.7 <= r.chi2_per_dof <= 1.5
    # without the guard the wander biases the fit: chi2/dof far above 1
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        bad = fit_plant(g, g1=g1, g2=g2, guard=False)
    assert bad.chi2_per_dof > 2.0
    assert any(issubclass(w.category, FitWarning) and "chi2/dof" in str(w.message) for w in rec)


def test_guard_grid_mismatch():
    g1 = noisy_response(pyadkin(), seed=1)
    g2 = g1.select(np.arange(len(g1)) > 0)
    with pytest.raises(GridError):
        g1_g2_guard(g1, g2)


def test_select_band_errors_and_mask():
    g = noisy_response(pyadkin(), seed=1)
    kept, keep = select_band(g, (100.0, 1000.0))
    assert kept.f_hz.min() >= 100.0 and kept.f_hz.max() <= 1000.0
    assert keep.sum() == len(kept)
    ex = g.f_hz < 200
    kept2, _ = select_band(g, None, exclude=ex)
    assert kept2.f_hz.min() >= 200
    with pytest.raises(InputError, match="empty"):
        select_band(g, (10.0, 10.0))
    with pytest.raises(InputError, match="no point"):
        select_band(g, (1e5, 2e5))
    with pytest.raises(InputError, match="masked"):
        select_band(g, None, exclude=np.ones(len(g), bool))
    with pytest.raises(InputError, match="shape"):
        select_band(g, None, exclude=np.ones(3, bool))


def test_repeated_points_name_both_frequencies():
    # pyadkin's response on a log grid has no repeated value; copying the first point's value to the
    # last makes exactly one repeat, at the last frequency, and fit_plant warns about it
    from stmid.fit import FitWarning, fit_plant
    from stmid.fit.guard import repeated_points
    from stmid.reference import pyadkin

    fr = pyadkin().response(np.geomspace(10.0, 20_000.0, 120))
    assert repeated_points(fr) == []
    h = fr.h.copy()
    h[-1] = h[0]
    bad = fr.with_(h=h)
    msgs = repeated_points(bad)
    assert msgs == ["the response at 20000 Hz repeats the one at 10 Hz exactly (a copied row?); exclude it, "
                    "e.g. with a band"]
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always", FitWarning)
        result = fit_plant(bad, modes=3)
    dropped = msgs[0].replace("exclude it, e.g. with a band", "left out of the fit")
    assert dropped in result.warnings and any(dropped in str(w.message) for w in seen)
    # the copy is left out, and the noise-free rest gives back the truth
    assert not result.keep[-1] and result.keep[:-1].all()
    np.testing.assert_allclose(result.model.response(fr.f_hz).h, fr.h, rtol=1e-6)


def test_runs_of_equal_values_are_no_copied_rows():
    """A flat response (or one printed with few digits) repeats its
    neighbours: every repeat was dropped as a "copied row", leaving one point
    ("the fit band holds a single frequency"). Only an isolated repeat of a
    point that is not its neighbour is a copy; repeats of more than 5 % of the
    points are the print's resolution."""
    from stmid.fit import FitWarning, fit_plant
    from stmid.fit.guard import MAX_REPEATED_SHARE, repeated_indices
    from stmid.frd import FrequencyResponse

    f = np.geomspace(1.0, 100.0, 10)
    flat = FrequencyResponse(f, np.full(10, 2.0 + 0j))
    assert repeated_indices(flat) == []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(flat)
    assert r.fit["n_points"] == 10 and r.model.dc_gain == pytest.approx(2.0, rel=1e-9)
    # a step: two runs; plus one isolated copy of the first value at the end
    h = np.r_[np.full(5, 1.0), np.full(4, 3.0), 1.0].astype(complex)
    assert repeated_indices(FrequencyResponse(f, h)) == [(9, 0)]
    # coarse print: 45 of 50 points repeat a non-neighbour: resolution, not copies
    g = np.tile([1.0, 2.0, 3.0, 4.0, 5.0], 10).astype(complex)
    assert 45 / 50 > MAX_REPEATED_SHARE and repeated_indices(FrequencyResponse(np.geomspace(1.0, 100.0, 50), g)) == []


def test_an_isolated_glitch_is_named_and_model_error_is_not():
    """One point 5 % off (10 sigma) on a Pyadkin response with 0.5 % noise: the
    fit names it (a single bad point can change the chosen order); the example
    campaigns and a model error that moves neighbours alike (the loudspeaker's
    semi-inductance, chi2/dof 1e3) name nothing."""
    from stmid.fit import FitWarning, fit_plant
    from stmid.fit.guard import isolated_outliers
    from stmid.frd import FrequencyResponse
    from stmid.io.campaign import load_campaign
    from stmid.io.read import read_frf
    from stmid.reference import pyadkin

    f = np.geomspace(10.0, 2e4, 400)
    rng = np.random.default_rng(1)
    h = pyadkin().response(f).h
    noisy = h + 0.005 * np.abs(h) * (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)) / np.sqrt(2)
    noisy[200] *= 1.05
    g = FrequencyResponse(f, noisy, (0.005 * np.abs(h)) ** 2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(g)
        real = fit_plant(read_frf(Path(__file__).parent / "data" / "real" / "speakerbench_L16RNX_0g_impedance.zma",
                                  columns=["freq_hz", "mag_lin", "phase_deg"]))
    far = isolated_outliers(r.model.response(r.data.f_hz).h, r.data)
    assert [round(x[0], 3) for x in far] == [round(f[200], 3)] and far[0][1] > 8.0
    assert any(w.startswith(f"isolated point(s) far off the model while their neighbours are not: {f[200]:.6g} Hz")
               for w in r.warnings)
    assert r.modes == 3  # here the glitch did not change the order
    for name in ("pyadkin", "lyding", "omicron"):
        est = load_campaign(Path(__file__).parents[1] / "data" / name).plant()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FitWarning)
            rc = fit_plant(est.g, g1=est.g1, g2=est.g2)
        assert isolated_outliers(rc.model.response(rc.data.f_hz).h, rc.data) == [], name
    assert real.chi2_per_dof > 100 and isolated_outliers(real.model.response(real.data.f_hz).h, real.data) == []
