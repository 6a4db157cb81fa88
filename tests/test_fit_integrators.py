"""Loops with integrators (poles at the origin): detected from the
low-frequency end, carried explicitly by the model, fitted back.

Independent truth: the reference scanner models times 1/s^k, with noise of
known variance; the detector on closed-form slopes.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import replace

import numpy as np
import pytest
from _fit_data import assert_recovers, noisy_response

from stmid.errors import InputError
from stmid.fit import FitWarning, fit_plant
from stmid.fit.integrators import detect_integrators, remove_integrators
from stmid.frd import FrequencyResponse
from stmid.model import ResonantModel
from stmid.reference import lyding, pyadkin


@pytest.mark.parametrize("k", [1, 2])
@pytest.mark.parametrize("factory", [pyadkin, lyding])
def test_scanner_times_integrators_fits_back_with_the_count(factory, k):
    truth = replace(factory(), integrators=k)
    g = noisy_response(truth, seed=40 + k)
    r = fit_plant(g)
    assert r.model.integrators == k
    assert_recovers(r.model, r.uncertainty, truth)
    assert 0.7 <= r.chi2_per_dof <= 1.5


def test_forced_count_and_detector_on_closed_forms():
    f = np.geomspace(1.0, 1e4, 200)
    s = 2j * np.pi * f
    # C/s^2 (phase -180) and -C/s (phase +90): the sign of C is not a count
    assert detect_integrators(FrequencyResponse(f, 5.0 / s**2)).count == 2
    assert detect_integrators(FrequencyResponse(f, -5.0 / s)).count == 1
    # a real pole well above the low end is no integrator
    assert detect_integrators(FrequencyResponse(f, 1.0 / (1 + s / (2 * np.pi * 100)))).count == 0
    ev = detect_integrators(FrequencyResponse(f, 3.0 / s))
    assert ev.slope_db_per_decade == pytest.approx(-20.0, abs=1e-9)
    assert ev.phase_deg == pytest.approx(-90.0, abs=1e-9)
    g = FrequencyResponse(f, 3.0 / s, np.full(f.size, 1e-6))
    back = remove_integrators(g, 1)
    np.testing.assert_allclose(back.h, 3.0, rtol=1e-12)
    np.testing.assert_allclose(back.variance, 1e-6 * np.abs(s) ** 2, rtol=1e-12)
    # forcing 0 on integrator data: the fit does not invent a count
    truth = replace(pyadkin(), integrators=1)
    r = fit_plant(noisy_response(truth, seed=3), integrators=1, modes=3)
    assert r.model.integrators == 1
    with pytest.raises(InputError, match="integrators"):
        fit_plant(noisy_response(truth, seed=3), integrators=7)


def test_model_with_integrators_round_trips_through_json_and_zpk():
    m = replace(pyadkin(), integrators=2)
    d = json.loads(json.dumps(m.to_dict()))
    assert d["integrators"] == 2
    back = ResonantModel.from_dict(d)
    assert back.integrators == 2
    f = np.geomspace(10, 1e4, 50)
    np.testing.assert_allclose(back.response(f).h, m.response(f).h, rtol=1e-12)
    # the closed form: pyadkin's response divided by s^2
    np.testing.assert_allclose(m.response(f).h, pyadkin().response(f).h / (2j * np.pi * f) ** 2, rtol=1e-12)
    z, p, k = m.zpk()
    assert np.count_nonzero(p == 0) == 2
    old = dict(d)
    del old["integrators"]  # older files: none
    assert ResonantModel.from_dict(old).integrators == 0
    with pytest.raises(InputError, match="integrators"):
        ResonantModel.from_dict({**d, "integrators": 1.5})


def test_a_forced_count_the_data_contradict_is_named():
    """Pyadkin (type 0: flat and 0 deg at low frequency) with integrators=2
    forced: the fit cancels them with zeros on their bounds; it now says that
    the low-frequency end shows 0. A count the data show gives no such warning."""
    g = noisy_response(pyadkin(), seed=5)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(g, integrators=2, modes=3)
        ok = fit_plant(noisy_response(replace(pyadkin(), integrators=1), seed=3), integrators=1, modes=3)
    assert any(w.startswith("integrators = 2 was asked, but the low-frequency end shows 0 (slope ") for w in r.warnings)
    assert not any("was asked" in w for w in ok.warnings)
