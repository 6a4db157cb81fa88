"""Delay estimation (stmid.fit.delay)."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.fit.delay import delay_from_phase_slope, estimate_delay
from stmid.frd import FrequencyResponse
from stmid.model import ResonantModel
from stmid.reference import omicron, pyadkin

from _fit_data import log_grid, noisy_response


def test_phase_slope_exact_after_removing_the_rational_part():
    m = pyadkin()
    f = log_grid(300)
    g = m.response(f)
    rational = m.rational_s(1j * 2 * np.pi * f)
    d = delay_from_phase_slope(g, rational_h=rational)
    assert d.delay_s == pytest.approx(70e-6, rel=1e-10)
    assert d.method == "phase_slope" and d.n_points == 300


def test_phase_slope_top_of_band_for_low_dynamics():
    # G = C e^{-sT} / (1 + s/(2 pi 10 Hz)): above 10 kHz the pole adds a phase
    # slope of -fp/(fp^2 + f^2)/(2 pi) per Hz, < 0.2 us equivalent.
    m = ResonantModel(5.0, 42e-6, (10.0,))
    g = m.response(log_grid(400, 1, 20000))
    d = delay_from_phase_slope(g)
    assert d.delay_s == pytest.approx(42e-6, abs=0.2e-6)


def test_phase_slope_uncertainty_with_variances():
    m = ResonantModel(5.0, 42e-6)
    f = np.linspace(1000, 20000, 200)
    est, sd = [], []
    n = 200  # the sample sd of n estimates scatters by 1/sqrt(2 (n - 1)) = 5 %: rel 0.2 is 4 sd
    for k in range(n):
        g = noisy_response(m, f_hz=f, seed=k, rel_hi=0.01, rel_lo=0.01)
        d = delay_from_phase_slope(g, f_min_hz=1000)
        est.append(d.delay_s)
        sd.append(d.std_s)
    assert np.std(est, ddof=1) == pytest.approx(np.mean(sd), rel=0.2)
    assert abs(np.mean(est) - 42e-6) < 3 * np.mean(sd) / np.sqrt(n)


@pytest.mark.parametrize("factory,n", [(pyadkin, 7), (omicron, 4)])
def test_joint_delay_on_noisy_data(factory, n):
    m = factory()
    g = noisy_response(m, seed=7)
    d = estimate_delay(g, n_poles=n)
    assert d.method == "joint"
    assert abs(d.delay_s - m.delay_s) < 3e-6
    assert d.vector_fit is not None and d.vector_fit.delay_s == d.delay_s


def test_bad_input():
    g = FrequencyResponse(np.array([1.0, 2.0, 3.0]), np.ones(3, complex))
    with pytest.raises(InputError, match=">= 3 points"):
        delay_from_phase_slope(g, f_min_hz=2.5)
    with pytest.raises(InputError, match="shape"):
        delay_from_phase_slope(g, rational_h=np.ones(2))
    with pytest.raises(InputError, match="n_grid"):
        estimate_delay(g, n_poles=1, n_grid=2)


@pytest.mark.parametrize(
    ("fun", "lo", "hi", "where"),
    [
        (lambda x: (x - 0.3) ** 2 + 1.0, 0.0, 1.0, 0.3),  # a parabola: one parabolic step
        (np.cos, 2.0, 4.0, np.pi),
        (lambda x: abs(x - 0.7), 0.0, 1.0, 0.7),  # a kink: golden-section steps
        (lambda x: x**3 - x, -2.0, 2.0, 1.0 / np.sqrt(3.0)),  # the local minimum inside
        (lambda x: -x, 0.0, 1.0, 1.0),  # minimum on the bound
    ],
)
def test_bounded_minimum_finds_the_closed_form_minimum_and_scipys(fun, lo, hi, where):
    import scipy.optimize

    from stmid.fit.delay import bounded_minimum

    xatol = 1e-6
    x, fx = bounded_minimum(fun, lo, hi, xatol=xatol)
    assert lo <= x <= hi
    assert x == pytest.approx(where, abs=3 * xatol)
    assert fx == fun(x)
    ref = scipy.optimize.minimize_scalar(fun, bounds=(lo, hi), method="bounded", options={"xatol": xatol})
    assert x == pytest.approx(ref.x, abs=3 * xatol)
