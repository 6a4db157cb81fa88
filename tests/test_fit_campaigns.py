"""fit_plant on the example campaigns in data/ against their generating
models (stmid.reference), with the issue-3 tolerances."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

from stmid.fit import FitWarning, fit_plant
from stmid.reference import scanner

DATA = Path(__file__).resolve().parents[1] / "data"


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
    # the only acceptable warning is the guard reporting masked low-frequency wander
    for w in rec:
        assert issubclass(w.category, FitWarning) and "G1 and G2 disagree" in str(w.message), str(w.message)
    truth = scanner(name)
    m, u = r.model, r.uncertainty
    assert r.converged
    assert (len(m.pole_pairs), len(m.zero_pairs)) == (len(truth.pole_pairs), len(truth.zero_pairs))
    assert (len(m.real_poles_hz), len(m.real_zeros_hz)) == (len(truth.real_poles_hz), len(truth.real_zeros_hz))
    assert np.sign(m.dc_gain) == np.sign(truth.dc_gain)
    assert abs(m.dc_gain_db - truth.dc_gain_db) <= 0.2
    assert abs(m.delay_s - truth.delay_s) <= 3e-6
    for key in ("pole_pairs", "zero_pairs"):
        for k, (p, q) in enumerate(zip(getattr(m, key), getattr(truth, key))):
            assert p.hz == pytest.approx(q.hz, rel=0.005)
            assert abs(p.damping - q.damping) <= max(0.15 * abs(q.damping), 3 * u[key][k]["damping"])
            assert np.sign(p.damping) == np.sign(q.damping)
    assert 0.7 <= r.chi2_per_dof <= 1.5
