"""Small-signal linearisation of the time-domain loop.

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


def _step_error(loop, n=40000):
    """|y - ln set-point| of the noise-free nonlinear loop after a 0.05 A smooth step of the command."""
    u = _smooth_step(n, 1000, 20, 0.05 / loop.mech_gain_a_per_v)
    return np.abs(simulate(loop, u=u).y - loop.log_setpoint)


def test_default_ki_is_stable_with_margin():
    # the linearised closed-loop poles against the nonlinear loop itself: a small command
    # step dies out (below 1 % of its peak over the last fifth of the run) at the default
    # ki and at twice it, for every scanner; Lyding at 4x is unstable, and its step does
    # not. Lyding's slowest mode at 2x (|z| = 0.99994, e-fold 16 000 samples) carries a
    # small share of the step (0.3 % of the peak at sample 20 000): the last fifth of a
    # 12 000-sample run is at 0.55 % of the peak, of 40 000 at 0.13 %, a margin under the
    # 1 %. So this checks the decay of the bulk of the step; a slow mode of so small a
    # share is seen through the poles' modulus above, not through the step
    for make, n in ((lyding, 40000), (pyadkin, 12000), (omicron, 12000)):
        base = StmLoop.from_model(make(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0, adc=Adc(bits=None))
        assert np.sign(base.pi.ki) == np.sign(make().dc_gain)
        for factor in (1.0, 2.0):
            loop = base.with_pi(ki=factor * base.pi.ki, wc_rad_s=base.pi.wc_rad_s)
            assert np.abs(loop.closed_loop_poles()).max() < 1
            e = _step_error(loop, n)
            assert e[-n // 5 :].max() < 1e-2 * e.max(), (make.__name__, factor)
    base = StmLoop.from_model(lyding(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0, adc=Adc(bits=None))
    loop = base.with_pi(ki=4 * base.pi.ki, wc_rad_s=base.pi.wc_rad_s)
    assert np.abs(loop.closed_loop_poles()).max() > 1
    e = _step_error(loop)
    assert e[-8000:].max() > 0.5 * e.max()


def _smooth_step(n, start, ramp, height):
    u = np.zeros(n)
    u[start:start + ramp] = 0.5 * (1 - np.cos(np.pi * np.arange(ramp) / ramp))
    u[start + ramp:] = 1.0
    return u * height


def test_preamp_saturation_limits_the_integrator_rate():
    """A 3 Å approach saturates the pre-amplifier (10 V = 50 x the 0.2 V
    set-point): y sticks at ln(10 V) and the PI integrates the clipped error,
    so the command ramps at exactly ki (ln V_set - ln V_sat); recovery is
    slower than with an unsaturated amplifier."""
    import math

    out = {}
    for sat in (10.0, 1e4):
        loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0,
                                  preamp_saturation_v=sat, adc=Adc(bits=None, full_scale_v=1.024 * sat))
        u = _smooth_step(20000, 1000, 20, 3.0 / loop.mech_gain_a_per_v)
        out[sat] = (loop, simulate(loop, u=u))
    loop, rec = out[10.0]
    pinned = np.isclose(rec.y, math.log(10.0), rtol=0, atol=1e-12)
    assert pinned.sum() >= 10
    idx = np.flatnonzero(pinned)
    sl = slice(idx[0] + 3, idx[-1] - 3)
    slope = np.polyfit(rec.t_s[sl], rec.w[sl], 1)[0]
    assert slope == pytest.approx(loop.pi.ki * (loop.log_setpoint - math.log(10.0)), rel=1e-6)
    last = {s: np.flatnonzero(np.abs(r.y - lp.log_setpoint) > 0.5)[-1] for s, (lp, r) in out.items()}
    assert last[10.0] > last[1e4]
    assert out[1e4][1].y.max() > math.log(10.0) + 0.5  # without saturation the current overshoots


def test_harmonics_grow_as_volterra_orders():
    """Large gap excursions at 2 kHz (above the pre-amplifier pole, where ln of
    the filtered exponential is not linear): the 2nd harmonic of y grows as
    the amplitude, the 3rd as its square."""
    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0, adc=Adc(bits=None))
    n_blk, settle = 1000, 20000
    t = np.arange(settle + n_blk)
    ratios = []
    for a in (0.1, 0.2):
        u = a * 3.0 / abs(loop.model.dc_gain) * np.sin(2 * np.pi * 40 * t / n_blk)  # 2 kHz, 40 periods
        spec = np.fft.rfft(simulate(loop, u=u).y[settle:])
        ratios.append((abs(spec[80]) / abs(spec[40]), abs(spec[120]) / abs(spec[40])))
    (h2a, h3a), (h2b, h3b) = ratios
    assert h2a > 0.02  # harmonics do appear
    assert h2b / h2a == pytest.approx(2.0, rel=0.05)
    assert h3b / h3a == pytest.approx(4.0, rel=0.1)


def test_crash_is_reported_with_time_and_gap():
    """Pushing the tip 6 Å toward the sample (gap 7 Å, floor 2 Å) is a crash."""
    from stmid.errors import TipCrash

    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0)
    u = _smooth_step(4000, 1000, 5, 6.0 / loop.mech_gain_a_per_v)
    with pytest.raises(TipCrash) as info:
        simulate(loop, u=u)
    err = info.value
    assert err.exit_code == 3
    assert err.gap_a < err.floor_a == 2.0
    assert 1000 / 50e3 < err.t_s < 1100 / 50e3
    assert "\n" not in str(err)


def test_a_ki_of_the_wrong_sign_is_refused():
    """SPEC §1: K's sign matches G(0)'s. Pyadkin (C > 0) with ki = -1 ran as
    positive feedback (the tip retracted by 100 A, exit 0); Omicron's C < 0
    needs ki < 0. Both directions, from_model and with_pi."""
    from stmid.errors import InputError
    from stmid.reference import omicron, pyadkin
    from stmid.sim.loop import StmLoop

    with pytest.raises(InputError, match=r"ki = -1 1/s has the opposite sign of the plant's DC gain C = 699\.8"):
        StmLoop.from_model(pyadkin(), ki=-1.0)
    with pytest.raises(InputError, match=r"expected ki < 0 \(the sign of C"):
        StmLoop.from_model(omicron(), ki=1.0)
    loop = StmLoop.from_model(omicron())
    assert loop.pi.ki < 0  # the default follows C's sign
    with pytest.raises(InputError, match="opposite sign"):
        loop.with_pi(ki=-loop.pi.ki, wc_rad_s=1e4)


@pytest.mark.parametrize("kwargs, needle", [
    ({"n_steps": 0}, "n_steps must be an integer >= 1, got 0"),
    ({"n_steps": -5}, "n_steps must be an integer >= 1, got -5"),
    ({"r": np.zeros(10), "u": np.zeros(7)}, r"r and u have shapes \(10,\) and \(7,\)"),
    ({"u": np.full(10, np.nan)}, r"u must be finite: sample 0 is not \(10 such samples\)"),
])
def test_simulate_refuses_what_it_cannot_run(kwargs, needle):
    """IndexError, ValueError, or (NaN) a tip crash at gap -inf, exit 3, before."""
    from stmid.errors import InputError

    with pytest.raises(InputError, match=needle):
        simulate(StmLoop.from_model(pyadkin()), **kwargs)


def test_a_model_dict_is_no_model():
    from stmid.errors import InputError

    with pytest.raises(InputError, match="the simulator needs a ResonantModel, got dict"):
        StmLoop.from_model(pyadkin().to_dict())
