"""fit_plant end to end on synthetic closed-loop-like data (the fitting tolerances)."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from _fit_data import DELAY_ATOL_S, assert_recovers, moved, noisy_response

from stmid.errors import InputError
from stmid.fit import FitWarning, fit_plant, report_text
from stmid.reference import lyding, omicron, pyadkin


def _check_accuracy(result, truth):
    assert_recovers(result.model, result.uncertainty, truth)
    assert 0.7 <= result.chi2_per_dof <= 1.5


@pytest.mark.parametrize("factory,seed", [(lyding, 1), (pyadkin, 2), (omicron, 3)])
def test_reference_plants_auto_order(factory, seed):
    truth = factory()
    g = noisy_response(truth, seed=seed)
    r = fit_plant(g)
    assert r.converged and r.warnings == ()
    _check_accuracy(r, truth)
    assert r.modes == len(truth.pole_pairs)


def test_omicron_right_half_plane_zero_pair_sign():
    truth = omicron()
    r = fit_plant(noisy_response(truth, seed=8))
    assert r.model.dc_gain < 0
    assert r.model.zero_pairs[0].damping < -0.8
    assert r.model.delay_s < DELAY_ATOL_S


@pytest.mark.slow
@pytest.mark.parametrize(
    "factory,factor,c_db,seed",
    [
        (lyding, 0.9, 60.0, 21),
        (lyding, 1.1, 48.0, 22),
        (pyadkin, 0.9, 48.0, 23),
        (pyadkin, 1.1, 60.0, 24),
        (omicron, 0.9, 54.0, 25),
        (omicron, 1.1, 48.0, 26),
    ],
)
def test_moved_resonances_and_dc_gain_no_tuning(factory, factor, c_db, seed):
    truth = moved(factory(), factor, c_db)
    r = fit_plant(noisy_response(truth, seed=seed))
    assert r.converged and r.warnings == ()
    _check_accuracy(r, truth)


def test_forced_modes():
    truth = pyadkin()
    g = noisy_response(truth, seed=9)
    with pytest.warns(FitWarning, match="chi2/dof"):
        r2 = fit_plant(g, modes=2)
    assert r2.modes == 2 and r2.order_steps == ()
    r3 = fit_plant(g, modes=3)
    _check_accuracy(r3, truth)
    # the forced under-order is flagged: residual far above the noise
    assert r2.chi2_per_dof > 10


def test_under_ordered_fit_warns_and_lists_warning():
    g = noisy_response(pyadkin(), seed=9)
    with pytest.warns(FitWarning, match="chi2/dof"):
        r = fit_plant(g, modes=1)
    assert any("chi2/dof" in w for w in r.warnings)


def test_without_variances_the_noise_is_estimated_and_chi2_means_the_same():
    truth = omicron()
    g = noisy_response(truth, seed=4, with_variance=False)
    r = fit_plant(g)
    # chi2/dof against the variance estimated from the data (stmid.noise):
    # at the noise level, as with the true variances
    assert 0.7 <= r.chi2_per_dof <= 1.5
    assert "estimated" in r.variance_source and r.noise_rms is not None
    assert r.variance_source.startswith("estimated from the data")
    assert r.modes == 1
    assert r.model.zero_pairs[0].hz == pytest.approx(5848.0, rel=0.01)
    # rms residual at the noise level: about 0.5-2 % relative -> < 0.1 dB, < 0.6 deg
    assert r.rms_db < 0.1 and r.rms_deg < 0.6
    assert r.uncertainty is not None and r.uncertainty["delay_s"] > 0


def test_band_selection():
    truth = pyadkin()
    g = noisy_response(truth, seed=12)
    r = fit_plant(g, band=(100.0, 15000.0))
    assert r.fit["f_min_hz"] >= 100.0 and r.fit["f_max_hz"] <= 15000.0
    assert r.fit["n_points"] == int(np.count_nonzero((g.f_hz >= 100) & (g.f_hz <= 15000)))
    assert r.keep.sum() == r.fit["n_points"]


def test_vectfit_method_has_no_uncertainty_but_a_good_model():
    truth = omicron()
    r = fit_plant(noisy_response(truth, seed=6), method="vectfit")
    assert r.uncertainty is None and r.method == "vectfit"
    assert r.model.pole_pairs[0].hz == pytest.approx(782.6, rel=0.005)


def test_vectfit_method_figures_are_those_of_the_returned_model():
    """chi2/dof of ``method="vectfit"`` from the model returned (the vector fit
    grouped into resonant factors), with its own parameter count; it once
    reported the raw vector fit's chi2 (1.19 per dof on data/pyadkin, where the
    returned model has 1.53)."""
    from stmid.io.campaign import load_campaign

    g = load_campaign(Path(__file__).parents[1] / "data" / "pyadkin").plant().g
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(g, method="vectfit")
    m, d = r.model, r.data
    chi2 = np.sum(2.0 * np.abs(m.response(d.f_hz).h - d.h) ** 2 / d.variance)  # var of each real part: var/2
    n_par = 2 + len(m.real_poles_hz) + len(m.real_zeros_hz) + 2 * (len(m.pole_pairs) + len(m.zero_pairs))
    assert r.fit["chi2_per_dof"] == pytest.approx(chi2 / (2 * len(d) - n_par), rel=1e-9)
    assert r.fit["chi2_per_dof"] > 1.3  # the grouped model, not the vector fit's 1.19


def test_to_dict_is_the_spec_7_contract():
    r = fit_plant(noisy_response(omicron(), seed=3))
    d = r.to_dict()
    for key in ("stmid_model", "form", "dc_gain", "dc_gain_db", "delay_s", "real_poles_hz",
                "real_zeros_hz", "pole_pairs", "zero_pairs", "fit", "uncertainty"):
        assert key in d
    assert set(d["fit"]) >= {"f_min_hz", "f_max_hz", "n_points", "rms_db", "rms_deg", "chi2_per_dof"}
    assert set(d["uncertainty"]) >= {"dc_gain", "delay_s", "real_poles_hz", "real_zeros_hz", "pole_pairs", "zero_pairs"}
    assert len(d["uncertainty"]["real_poles_hz"]) == len(d["real_poles_hz"])
    assert len(d["uncertainty"]["zero_pairs"]) == len(d["zero_pairs"])


def test_bad_input():
    g = noisy_response(omicron(), seed=1)
    with pytest.raises(InputError, match="empty"):
        fit_plant(g, band=(5000.0, 100.0))
    with pytest.raises(InputError, match="no point"):
        fit_plant(g, band=(30000.0, 40000.0))
    with pytest.raises(InputError, match="masked"):
        fit_plant(g, exclude=np.ones(len(g), bool))
    with pytest.raises(InputError, match="too few"):
        fit_plant(g.select(np.arange(len(g)) < 8), modes=3)
    with pytest.raises(InputError, match="modes"):
        fit_plant(g, modes=-1)
    with pytest.raises(InputError, match="method"):
        fit_plant(g, method="magic")  # type: ignore[arg-type]
    with pytest.raises(InputError, match="exactly zero"):
        fit_plant(g.with_(h=np.where(np.arange(len(g)) == 5, 0, g.h)))
    with pytest.raises(InputError, match="single frequency"):
        fit_plant(g.select(np.arange(len(g)) == 3), modes=0)


def test_non_convergence_is_flagged_with_fitwarning():
    g = noisy_response(lyding(), seed=1)
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        r = fit_plant(g, modes=5, max_iterations=1)
    assert not r.converged
    assert any(issubclass(w.category, FitWarning) and "converge" in str(w.message) for w in rec)
    assert any("converge" in w for w in r.warnings)
    assert "NOT CONVERGED" in report_text(r)


def test_complex_residuals_end_to_end():
    truth = omicron()
    r = fit_plant(noisy_response(truth, seed=13), residual="complex")
    assert r.residual == "complex"
    _check_accuracy(r, truth)


def test_select_order_alone_finds_the_modes_and_stops():
    from stmid.fit import select_order

    sel = select_order(noisy_response(pyadkin(), seed=31))
    assert sel.modes == 3 and sel.noise_rms is None
    accepted = [s.modes for s in sel.steps if s.accepted]
    assert accepted[-1] == 3
    # the orders after the last accepted one were tried and rejected: either
    # insignificant or no seed with that many in-band pole pairs exists
    after = [s for s in sel.steps if s.modes > 3]
    assert after and all(not s.accepted and (s.p_value is None or s.p_value > 1e-3) for s in after)
    assert 0.7 < sel.fit.chi2_per_dof < 1.5


def test_plant_without_resonances_gets_zero_modes():
    from stmid.model import ResonantModel

    truth = ResonantModel(-50.0, 20e-6, (300.0, 5000.0), (2000.0,))
    r = fit_plant(noisy_response(truth, seed=1))
    assert r.modes == 0 and r.model.pole_pairs == () and r.model.zero_pairs == ()
    np.testing.assert_allclose(r.model.real_poles_hz, [300.0, 5000.0], rtol=0.01)
    np.testing.assert_allclose(r.model.real_zeros_hz, [2000.0], rtol=0.01)
    assert abs(r.model.delay_s - 20e-6) < 0.5e-6 and r.model.dc_gain < 0


def test_progress_is_reported_in_order_and_ends_at_one():
    seen = []
    fit_plant(noisy_response(omicron(), seed=5), progress=seen.append)
    assert seen[-1] == 1.0 and len(seen) >= 3
    assert all(0 <= a <= b <= 1 for a, b in zip(seen, seen[1:]))


def test_forced_order_beyond_the_limit_is_refused_at_once():
    from stmid.errors import InputError
    from stmid.fit.pipeline import MAX_FORCED_MODES

    g = noisy_response(omicron(), seed=5)
    with pytest.raises(InputError, match=f"more than {MAX_FORCED_MODES} pole pairs"):
        fit_plant(g, modes=MAX_FORCED_MODES + 1)


def test_vectfit_figures_with_integrators():
    """With an integrator the vector fit runs on h s (integrator divided out);
    its chi2 was taken against h itself: 1.2e13 per dof on 1 % noise."""
    from dataclasses import replace

    truth = replace(pyadkin(), integrators=1)
    g = noisy_response(truth, seed=3)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(g, method="vectfit", integrators=1)
    m, d = r.model, r.data
    chi2 = np.sum(2.0 * np.abs(m.response(d.f_hz).h - d.h) ** 2 / d.variance)
    n_par = 2 + len(m.real_poles_hz) + len(m.real_zeros_hz) + 2 * (len(m.pole_pairs) + len(m.zero_pairs))
    assert m.integrators == 1
    assert r.fit["chi2_per_dof"] == pytest.approx(chi2 / (2 * len(d) - n_par), rel=1e-9)
    assert r.fit["chi2_per_dof"] < 3.0


def test_a_model_without_delay():
    """max_delay_s = 0 asks for no delay: it failed for every plant ("no model
    could be fitted": the joint delay scan refuses an empty range). Omicron has
    no delay, so its exact response is fitted exactly, with T = 0."""
    f = np.geomspace(10.0, 2e4, 400)
    truth = omicron()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)  # noise-free: chi2 "below the estimated noise"
        r = fit_plant(truth.response(f), max_delay_s=0.0)
    assert r.model.delay_s == 0.0 and r.modes == len(truth.pole_pairs)
    np.testing.assert_allclose(r.model.response(f).h, truth.response(f).h, rtol=1e-9, atol=0)
    for bad in (-1.0, float("nan"), "0"):
        with pytest.raises(InputError, match=r"max_delay_s must be a number >= 0 s"):
            fit_plant(truth.response(f), max_delay_s=bad)


@pytest.mark.parametrize("call, needle", [
    (lambda g: fit_plant([1.0, 2.0, 3.0]), "g must be a FrequencyResponse, got list"),
    (lambda g: fit_plant(g, band=(20.0,)), r"band must be \(f_min_hz, f_max_hz\), got \(20\.0,\)"),
    (lambda g: fit_plant(g, band=(None, 5000.0)), r"band must be \(f_min_hz, f_max_hz\)"),
    (lambda g: fit_plant(g, alpha=2.0), r"alpha must be a level in \(0, 1\), got 2\.0"),
])
def test_bad_arguments_are_input_errors(call, needle):
    """They were AttributeError, IndexError, TypeError, or (alpha) accepted."""
    g = omicron().response(np.geomspace(10.0, 2e4, 100))
    with pytest.raises(InputError, match=needle):
        call(g)
