"""fit_plant on the formula-made test campaigns in tests/data/campaigns/ against their generating
models (stmid.reference), with the issue-3 tolerances."""

from __future__ import annotations

import warnings
from pathlib import Path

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
    # the only acceptable warning is the guard reporting masked low-frequency wander
    for w in rec:
        assert issubclass(w.category, FitWarning) and "G1 and G2 disagree" in str(w.message), str(w.message)
    truth = scanner(name)
    assert r.converged
    assert_recovers(r.model, r.uncertainty, truth)
    assert 0.7 <= r.chi2_per_dof <= 1.5
