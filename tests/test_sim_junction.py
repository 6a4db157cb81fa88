"""Junction (eq. 3.1), pre-amplifier and A/D parameters; PI discretisation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.sim.controller import DigitalPI
from stmid.sim.junction import Adc, Junction, PreAmp


def test_junction_eq_3_1():
    """i = sigma V_b exp(-1.025 sqrt(phi) delta) with the Table 4.1 set-point."""
    j = Junction(phi_ev=4.0, bias_v=2.5, current_setpoint_a=0.2e-9, gap_setpoint_a=7.0)
    assert j.k_per_a == pytest.approx(2.05, rel=1e-15)
    assert j.current_a(7.0) == pytest.approx(0.2e-9, rel=1e-12)
    # one Å closer: current x e^2.05
    assert j.current_a(6.0) / j.current_a(7.0) == pytest.approx(math.exp(2.05), rel=1e-12)
    assert j.sigma_s == pytest.approx(0.2e-9 / 2.5 * math.exp(2.05 * 7.0), rel=1e-12)
    assert j.crash_log_ratio == pytest.approx(2.05 * 5.0, rel=1e-12)
    # eq. (3.3), phi = 0.952 (d ln i / d delta)^2, is the same law: 0.952 x 2.05^2 = 4.0008


def test_component_validation():
    with pytest.raises(InputError, match="crash gap"):
        Junction(gap_setpoint_a=3.0, crash_gap_a=3.0)
    with pytest.raises(InputError, match="phi_ev"):
        Junction(phi_ev=-1.0)
    with pytest.raises(InputError, match="noise"):
        PreAmp(noise_a_per_rthz=-1.0)
    with pytest.raises(InputError, match="bits"):
        Adc(bits=2)
    with pytest.raises(InputError, match="wc_rad_s"):
        DigitalPI(1.0, 0.0)


def test_adc_lsb():
    a = Adc(bits=20, full_scale_v=10.24)
    assert a.lsb_v == pytest.approx(20.48 / 2**20, rel=1e-15)
    assert a.max_code == 2**19 - 1


def test_tustin_pi_recursion_matches_closed_form():
    """The state recursion of the PI gives K_d(e^{jwTs}) = ki (Ts/2 (z+1)/(z-1) + 1/wc)."""
    pi = DigitalPI(2.0, 1e4, 5e4)
    n = np.arange(40500)
    fe = 5e4 * 1000 / n.size  # 1234.6 Hz: exactly 1000 periods in the record
    e = np.cos(2 * np.pi * fe * n / 5e4)
    s, v = 0.0, np.empty(n.size)
    for i, ei in enumerate(e):
        v[i] = pi.ki * (s + pi.direct_gain * ei)
        s += pi.ts_s * ei
    v -= v.mean()  # the integrator's constant offset from the start
    ph = np.exp(-2j * np.pi * fe * n / 5e4)
    h = np.sum(v * ph) / np.sum(e * ph)
    assert h == pytest.approx(complex(pi.response(fe)), rel=1e-9)
    # close to the continuous PI: phase exact, magnitude within (w Ts)^2/12 of the integral part
    kc = complex(pi.continuous_response(fe))
    assert abs(h / kc - 1) < (2 * np.pi * fe / 5e4) ** 2 / 12
