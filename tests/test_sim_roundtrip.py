"""Round trip (issue 5 item 5): simulate the default campaign of a reference
scanner, fit it with stmid.fit, recover Tables 3.1/3.2 and eq. (3.15).

Tolerances are the fitting issue's (tests/test_fit_pipeline.py): resonance
frequencies 0.5 %, dampings 15 % (or 3 sigma of the stated uncertainty), DC
gain 0.2 dB, delay 3 us, real poles/zeros 2 %. The simulated campaign is
noisy, drifts (low frequencies are masked by the fit's G1/G2 guard) and is
slightly nonlinear, so chi2/dof is not asserted here.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from stmid.fit import FitWarning, fit_plant
from stmid.io.campaign import load_campaign
from stmid.reference import scanner
from stmid.sim.campaign import simulate_campaign

F_RTOL = 0.005
DAMPING_RTOL = 0.15
DC_DB_ATOL = 0.2
DELAY_ATOL_S = 3e-6
REAL_RTOL = 0.02


@pytest.mark.slow
@pytest.mark.parametrize("name", ["pyadkin", "lyding", "omicron"])
def test_simulate_then_fit_recovers_the_model(tmp_path, name):
    truth = scanner(name)
    simulate_campaign(tmp_path / name, scanner=name, seed=0)
    est = load_campaign(tmp_path / name).plant()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)  # guard masking < 40 Hz is expected (drift)
        res = fit_plant(est.g, g1=est.g1, g2=est.g2)
    m, u = res.model, res.uncertainty
    assert res.converged
    assert len(m.pole_pairs) == len(truth.pole_pairs) and len(m.zero_pairs) == len(truth.zero_pairs)
    assert len(m.real_poles_hz) == len(truth.real_poles_hz)
    assert len(m.real_zeros_hz) == len(truth.real_zeros_hz)
    assert np.sign(m.dc_gain) == np.sign(truth.dc_gain)
    assert abs(m.dc_gain_db - truth.dc_gain_db) <= DC_DB_ATOL
    assert abs(m.delay_s - truth.delay_s) <= DELAY_ATOL_S
    for key in ("pole_pairs", "zero_pairs"):
        for k, (p, q) in enumerate(zip(getattr(m, key), getattr(truth, key))):
            assert p.hz == pytest.approx(q.hz, rel=F_RTOL), (key, k)
            sd = u[key][k]["damping"] if u is not None else 0.0
            assert abs(p.damping - q.damping) <= max(DAMPING_RTOL * abs(q.damping), 3 * sd), (key, k)
    for key in ("real_poles_hz", "real_zeros_hz"):
        for p, q in zip(getattr(m, key), getattr(truth, key)):
            assert p == pytest.approx(q, rel=REAL_RTOL)
