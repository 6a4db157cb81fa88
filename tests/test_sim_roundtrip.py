"""Round trip: simulate the default campaign of a reference
scanner, fit it with stmid.fit, recover Tables 3.1/3.2 and eq. (3.15).

Tolerances are the fitting issue's (tests/test_fit_pipeline.py): resonance
frequencies 0.5 %, dampings 15 % (or 3 sigma of the stated uncertainty), DC
gain 0.2 dB, delay 3 us, real poles/zeros 2 %. The simulated campaign is
noisy, drifts (low frequencies are masked by the fit's G1/G2 guard) and is
slightly nonlinear, so chi2/dof is not asserted here.
"""

from __future__ import annotations

import warnings

import pytest
from _fit_data import assert_recovers

from stmid.fit import FitWarning, fit_plant
from stmid.io.campaign import load_campaign
from stmid.reference import scanner
from stmid.sim.campaign import simulate_campaign


@pytest.mark.slow
@pytest.mark.parametrize("name", ["pyadkin", "lyding", "omicron"])
def test_simulate_then_fit_recovers_the_model(tmp_path, name):
    truth = scanner(name)
    simulate_campaign(tmp_path / name, scanner=name, seed=0)
    est = load_campaign(tmp_path / name).plant()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)  # guard masking < 40 Hz is expected (drift)
        res = fit_plant(est.g, g1=est.g1, g2=est.g2)
    assert res.converged
    assert_recovers(res.model, res.uncertainty, truth)
