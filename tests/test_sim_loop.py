"""Small-signal linearisation of the time-domain loop (issue 5, item 2).

Truth: SPEC §2's four closed-loop formulas evaluated with the sampled-data
plant and controller. The simulator injects r and u and records y and w as
digital sequences, so SPEC's ``z K z`` and ``z G`` are ``K_d`` (Tustin PI)
and ``G_d`` (exact ZOH discretisation of G with its delay), and the outer
conversions are 1: r2w = K_d/(1+K_d G_d), r2y = K_d G_d/(1+K_d G_d),
u2w = 1/(1+K_d G_d), u2y = G_d/(1+K_d G_d). ``G_d`` itself is checked against
the alias sum of z(s) G(s) in test_sim_plant.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from stmid.reference import lyding, omicron, pyadkin
from stmid.sim.junction import Adc
from stmid.sim.loop import StmLoop, simulate

F_TEST_HZ = np.array([50.0, 300.0, 1000.0, 3000.0, 8000.0, 12000.0])
PERIODS = 40
SETTLE = 30000


def _lockin(x, f_hz, fs, sl):
    n = np.arange(sl.start, sl.stop)
    return 2.0 / n.size * np.sum(x[sl] * np.exp(-2j * np.pi * f_hz * n / fs))


@pytest.mark.parametrize("make", [lyding, pyadkin, omicron])
def test_linearisation_matches_spec_formulas(make):
    """Tiny sines at r and at u: the four simulated FRFs equal the formulas
    within 0.5 % in magnitude and 0.5 deg in phase (measured: < 1e-3)."""
    loop = StmLoop.from_model(make(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0, adc=Adc(bits=None))
    fs = loop.fs_hz
    n_blk = np.round(PERIODS * fs / F_TEST_HZ).astype(int)
    f = PERIODS * fs / n_blk  # whole periods in whole samples
    n = SETTLE + n_blk.max()
    t = np.arange(n) / fs
    sines = np.sin(2 * np.pi * f[None, :] * t[:, None])
    a_r = 1e-3  # nepers on the log set-point
    a_u = 5e-3 / abs(loop.model.dc_gain)  # V on the command
    zeros = np.zeros_like(sines)
    rec = simulate(loop, r=np.hstack([a_r * sines, zeros]), u=np.hstack([zeros, a_u * sines]), seed=0)
    truth = loop.linear_frfs(f)
    for j, fj in enumerate(f):
        sl = slice(SETTLE, SETTLE + n_blk[j])
        ref = -1j  # lock-in of sin is -j
        sim = {
            "r2y": _lockin(rec.y[:, j], fj, fs, sl) / (a_r * ref),
            "r2w": _lockin(rec.w[:, j], fj, fs, sl) / (a_r * ref),
            "u2y": _lockin(rec.y[:, j + f.size], fj, fs, sl) / (a_u * ref),
            "u2w": _lockin(rec.w[:, j + f.size], fj, fs, sl) / (a_u * ref),
        }
        for name, h in sim.items():
            ratio = h / truth[name][j]
            assert abs(abs(ratio) - 1) < 5e-3, (name, fj, abs(ratio))
            assert abs(np.degrees(np.angle(ratio))) < 0.5, (name, fj, np.degrees(np.angle(ratio)))


def test_equilibrium_is_stationary():
    """Without injection, noise or drift the loop stays at the set-point."""
    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0, adc=Adc(bits=None))
    rec = simulate(loop, n_steps=2000)
    np.testing.assert_allclose(rec.y, loop.log_setpoint, rtol=0, atol=1e-9)
    np.testing.assert_allclose(rec.gap_min_a, loop.junction.gap_setpoint_a, rtol=0, atol=1e-6)


def test_drift_is_tracked_by_the_command():
    """A gap drift d0 = 0.5 Å/s is followed: w ramps at -d0'/(mech gain) V/s."""
    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.5, adc=Adc(bits=None))
    rec = simulate(loop, n_steps=25000)
    slope = np.polyfit(rec.t_s[10000:], rec.w[10000:], 1)[0]
    assert slope == pytest.approx(-0.5 / loop.mech_gain_a_per_v, rel=1e-3)


def test_default_ki_is_stable_with_margin():
    for make in (lyding, pyadkin, omicron):
        loop = StmLoop.from_model(make())
        assert np.abs(loop.closed_loop_poles()).max() < 1
        assert np.abs(loop.with_pi(ki=2 * loop.pi.ki, wc_rad_s=loop.pi.wc_rad_s).closed_loop_poles()).max() < 1
        assert np.sign(loop.pi.ki) == np.sign(make().dc_gain)
