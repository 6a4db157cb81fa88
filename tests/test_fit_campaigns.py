"""fit_plant on the formula-made test campaigns in tests/data/campaigns/ against their generating
models (stmid.reference), with the fitting tolerances (tests/_fit_data.py)."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from _fit_data import assert_recovers

from stmid.fit import FitWarning, fit_plant
from stmid.reference import scanner

DATA = Path(__file__).resolve().parent / "data" / "campaigns"  # scripts/make_test_campaigns.py


@pytest.mark.parametrize("name", ["lyding", "pyadkin", "omicron"])
def test_campaign_fit_matches_generating_model(name):
    from stmid.io.campaign import load_campaign

    path = DATA / name
    if not (path / "campaign.toml").exists():
        pytest.skip(f"{path} not present")
    est = load_campaign(path).plant()
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        r = fit_plant(est.g, g1=est.g1, g2=est.g2)
    # the only acceptable warnings: the guard reporting masked low-frequency wander, and on
    # Omicron its 4.24 kHz point, where the division's first-order variance understates the
    # error (|G - G_true|^2 / variance = 46 at r2y's 0 dB SNR dip, see test_fit_cli): named as
    # an isolated point far off the model
    # (the truth for that point: where |G - G_true|^2 / variance is largest, from the generating model)
    truth_h = scanner(name).response(est.g.f_hz).h
    worst = est.g.f_hz[int(np.argmax(np.abs(est.g.h - truth_h) ** 2 / est.g.variance))]
    for w in rec:
        text = str(w.message)
        known = "G1 and G2 disagree" in text or (
            name == "omicron" and text.startswith(f"isolated point(s) far off the model while their neighbours are "
                                                  f"not: {worst:.6g} Hz (")
        )
        assert issubclass(w.category, FitWarning) and known, text
    truth = scanner(name)
    assert r.converged
    assert_recovers(r.model, r.uncertainty, truth)
    assert 0.7 <= r.chi2_per_dof <= 1.5


def _stripped(campaign):
    import dataclasses

    return dataclasses.replace(
        campaign, **{p: getattr(campaign, p).with_(coherence=None, variance=None) for p in ("r2y", "r2w", "u2y", "u2w")}
    )


@pytest.mark.parametrize("name", ["lyding", "pyadkin", "omicron"])
def test_campaign_without_coherence_fits_the_generating_model(name):
    # the same files with their coherence removed: variances estimated from the data
    from stmid.io.campaign import load_campaign

    est = _stripped(load_campaign(DATA / name)).plant()
    assert "variances estimated from the data" in est.rule
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)  # the guard's report of the Lyding wander
        r = fit_plant(est.g, g1=est.g1, g2=est.g2)
    assert r.converged
    assert_recovers(r.model, r.uncertainty, scanner(name))
    assert 0.7 <= r.chi2_per_dof <= 1.5


def _generator():
    import importlib.util

    path = Path(__file__).resolve().parents[1] / "scripts" / "make_test_campaigns.py"
    spec = importlib.util.spec_from_file_location("make_test_campaigns", path)
    mod = importlib.util.module_from_spec(spec)
    import sys

    sys.modules.setdefault(spec.name, mod)  # its dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.slow
def test_stated_sigma_without_coherence_matches_monte_carlo():
    # 20 pyadkin campaigns from the generator's formulas (scripts/make_test_campaigns.py),
    # seeds 200-219, without coherence: the spread of the fitted parameters
    # against the stated sigma (20 repeats: the sample std scatters ~16 %, so
    # the factor 1.5 is a 2.5-sigma check; with the coherence kept, 24 repeats
    # give 1.31 / 0.97 / 1.31 for the three pole dampings, without 1.37 / 1.00 / 1.35)
    import numpy as np

    from stmid.loop import Campaign, Hold
    from stmid.physics import DEFAULT_FS_HZ

    gen = _generator()
    sc = gen.SCENARIOS["pyadkin"]
    hold = Hold(DEFAULT_FS_HZ)
    f = gen.grid(sc.model, 10.0, sc.f_max_hz, sc.n_log)
    values, sigmas = [], []
    for seed in range(200, 220):
        rng = np.random.default_rng(seed)
        frs = {}
        for source in ("r", "u"):
            g = sc.model.evaluate_s(2j * np.pi * f)
            frs.update(gen.measure_sweep(f, gen.bands(sc.model, f), g, sc.pi.response(f), hold.response(f), source, rng))
        est = _stripped(Campaign(hold=hold, declared_pi=sc.pi, **frs)).plant()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FitWarning)
            r = fit_plant(est.g, g1=est.g1, g2=est.g2, modes=3)
        m, u = r.model, r.uncertainty
        values.append([m.dc_gain_db, m.delay_s, m.pole_pairs[0].hz, m.pole_pairs[0].damping, m.zero_pairs[1].hz])
        sigmas.append([u["dc_gain_db"], u["delay_s"], u["pole_pairs"][0]["hz"], u["pole_pairs"][0]["damping"],
                       u["zero_pairs"][1]["hz"]])
    spread = np.std(values, axis=0, ddof=1)
    stated = np.sqrt(np.mean(np.square(sigmas), axis=0))
    for key, q in zip(("dc_gain_db", "delay_s", "pole_hz", "pole_damping", "zero_hz"), spread / stated):
        assert 1 / 1.5 <= q <= 1.5, (key, q)
