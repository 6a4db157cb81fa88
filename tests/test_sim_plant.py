"""Tests of stmid.sim.plant: cascade realisation, exact sampled-data form, gamma."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stmid.reference import lyding, omicron, pyadkin
from stmid.sim.loop import StmLoop
from stmid.sim.plant import (
    augmented_discrete,
    cascade_state_space,
    discrete_response,
    sample_path,
    split_preamp_pole,
)
from stmid.units import TWO_PI

FS = 50_000.0
TS = 1.0 / FS
MODELS = [lyding, pyadkin, omicron]


def _delay_free(m):
    from dataclasses import replace

    return replace(m, delay_s=0.0)


@pytest.mark.parametrize("make", MODELS)
def test_cascade_matches_model_response(make):
    """The state-space cascade equals the model's closed-form G(s) (no delay)."""
    m = make()
    ss = cascade_state_space(_delay_free(m))
    f = np.array([1.0, 100.0, 456.0, 468.0, 1890.0, 8250.0, 9110.0, 12200.0, 20000.0])
    np.testing.assert_allclose(ss.frequency_response(f), m.rational_s(1j * TWO_PI * f), rtol=1e-9, atol=0)


def _alias_sum(m, f_hz, n_alias=40000):
    """Independent truth: sampled held response as the alias sum of z(s) G(s)."""
    k = np.arange(-n_alias, n_alias + 1)
    out = []
    for f in np.atleast_1d(f_hz):
        w = TWO_PI * (f + k * FS)
        s = 1j * w
        zoh = (1.0 - np.exp(-s * TS)) / (s * TS)
        out.append(np.sum(zoh * m.evaluate_s(s)))
    return np.array(out)


@pytest.mark.parametrize("make", [pyadkin, omicron])
def test_sampled_path_equals_alias_sum(make):
    """Exact ZOH + fractional-delay discretisation equals sum_k z G at aliases.

    Pyadkin has a 3.5-sample delay (the fractional part is exercised),
    Omicron none. Truncation of the sum at 40000 aliases: < 1e-6 relative.
    """
    m = make()
    ss = cascade_state_space(_delay_free(m))
    p = sample_path(ss, delay_s=m.delay_s, ts_s=TS)
    a, b, c, _ = augmented_discrete(p, ss.c, ss.d)
    f = np.array([10.0, 1000.0, 8250.0, 15000.0, 24000.0])
    np.testing.assert_allclose(discrete_response(a, b, c, f, TS), _alias_sum(m, f), rtol=2e-6, atol=0)


def test_pyadkin_delay_split():
    """70 us at 50 kHz is 3 whole samples plus 10 us."""
    p = pyadkin()
    ss = cascade_state_space(_delay_free(p))
    sp = sample_path(ss, delay_s=p.delay_s, ts_s=TS)
    assert sp.kd == 3
    assert sp.theta_s == pytest.approx(10e-6, abs=1e-15)
    # Gauss weights cover the interval exactly
    assert sp.weights_s.sum() == pytest.approx(TS, rel=1e-12)


def test_discrete_plant_close_to_z_times_g_at_low_frequency():
    """Mapping to SPEC §2: G_d ~ z(s) G(s) where aliasing is negligible."""
    loop = StmLoop.from_model(pyadkin())
    f = np.array([10.0, 100.0, 500.0])
    s = 1j * TWO_PI * f
    zg = (1 - np.exp(-s * TS)) / (s * TS) * pyadkin().evaluate_s(s)
    np.testing.assert_allclose(loop.plant_discrete_response(f), zg, rtol=1e-4)


def test_gamma_from_eq_3_16():
    """Pyadkin at 56.9 dB and phi = 4 eV: gamma = -C/(1.025 sqrt(4) 13.5) = -25.288 Å/V."""
    loop = StmLoop.from_model(pyadkin())
    c = 10 ** (56.9 / 20)
    assert loop.mechanics.gamma_a_per_v == pytest.approx(-c / (1.025 * 2.0 * 13.5), rel=1e-12)
    assert loop.mechanics.gamma_a_per_v == pytest.approx(-25.288, abs=1e-3)
    # C = -1.025 sqrt(phi) A_H gamma reproduces 56.9 dB
    c_back = -1.025 * math.sqrt(4.0) * 13.5 * loop.mechanics.gamma_a_per_v
    assert 20 * math.log10(c_back) == pytest.approx(56.9, abs=1e-12)


def test_preamp_pole_choice():
    assert split_preamp_pole(pyadkin())[0] == 1100.0
    assert split_preamp_pole(lyding())[0] == 1000.0
    # Omicron: (s+13270)(s+3135): the 2112 Hz pole is the pre-amplifier
    assert split_preamp_pole(omicron())[0] == pytest.approx(13270 / TWO_PI, rel=1e-9)
    pole, rest = split_preamp_pole(pyadkin())
    assert rest.real_poles_hz == () and rest.dc_gain == pyadkin().dc_gain


def test_phi_scales_loop_gain():
    """C grows with sqrt(phi) at fixed gamma (eq. 3.16)."""
    from stmid.sim.junction import Junction

    loop = StmLoop.from_model(pyadkin(), junction=Junction(phi_ev=9.0))
    assert loop.plant_model.dc_gain == pytest.approx(pyadkin().dc_gain * 1.5, rel=1e-12)
