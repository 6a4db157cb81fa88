"""C~ = RY/RW (4.14), LBH (4.15) and the gap-modulation estimate (3.3) against closed forms."""

import math

import numpy as np
import pytest

from stmid import InputError
from stmid.lbh import (
    AmplitudeTracker,
    ctilde,
    estimate_dither,
    g0_magnitude,
    gap_modulation_lbh,
    lbh_from_ctilde,
)
from stmid.loop import PIController
from stmid.reference import pyadkin

FS = 50_000.0
OMEGA_HZ = 1000.0


def dithered_loop(ki, *, r0=0.05, seconds=1.0, snr_db=10.0, seed=0, model=None):
    """y and w of the closed loop with a setpoint dither r0 sin(Omega t), eqs. (4.12)-(4.13),
    plus slow topography, an off-band tone and white noise at the given SNR in 300 Hz."""
    m = model or pyadkin()
    g = m.evaluate_s(np.array([2j * math.pi * OMEGA_HZ]))[0]
    k = PIController(math.copysign(ki, m.dc_gain), 1e4).response([OMEGA_HZ])[0]
    Y = k * g / (1 + k * g) * r0
    W = k / (1 + k * g) * r0
    rng = np.random.default_rng(seed)
    t = np.arange(int(FS * seconds)) / FS
    ph = 2 * math.pi * OMEGA_HZ * t
    topo = 0.3 * np.sin(2 * math.pi * 7 * t)
    y = -2.0 + np.abs(Y) * np.sin(ph + np.angle(Y)) + 0.02 * np.sin(2 * math.pi * 5000 * t)
    w = 0.5 + topo / abs(m.dc_gain) + np.abs(W) * np.sin(ph + np.angle(W))
    # noise: per-sample std so that the sine's power / noise power in 300 Hz = snr
    for arr, amp in ((y, abs(Y)), (w, abs(W))):
        p_noise_300 = amp**2 / 2 / 10 ** (snr_db / 10)
        arr += rng.normal(size=t.size) * math.sqrt(p_noise_300 * (FS / 2) / 300.0)
    return t, y, w, abs(g), abs(Y), abs(W)


@pytest.mark.parametrize("method", ["lyapunov", "lockin"])
def test_ctilde_equals_plant_gain_independent_of_controller(method):
    res = {}
    for ki in (1.0, 2.0):
        t, y, w, g_abs, ry_true, rw_true = dithered_loop(ki, snr_db=30.0)
        est = estimate_dither(t, y, w, fs_hz=FS, dither_hz=OMEGA_HZ, method=method, gamma=100.0, lockin_bw_hz=20.0)
        ok = est.settled()
        res[ki] = (np.mean(est.ry[ok]), np.mean(est.rw[ok]), np.mean(est.ctilde[ok]))
        assert res[ki][0] == pytest.approx(ry_true, rel=0.01)
        assert res[ki][1] == pytest.approx(rw_true, rel=0.01)
        assert res[ki][2] == pytest.approx(g_abs, rel=0.01)
    # doubling ki moves RY and RW by more than 20 % each, C~ by less than 2 % (Fig. 4.4)
    (ry1, rw1, c1), (ry2, rw2, c2) = res[1.0], res[2.0]
    assert abs(ry2 / ry1 - 1) > 0.2 and abs(rw2 / rw1 - 1) > 0.2
    assert abs(c2 / c1 - 1) < 0.02


def test_ctilde_at_table_4_1_snr():
    """10 dB SNR at Omega (Table 4.1): the time-averaged C~ is still within 2 %
    (its standard error over 5 s is about 0.6 %)."""
    t, y, w, g_abs, _, _ = dithered_loop(1.5, snr_db=10.0, seconds=5.0, seed=4)
    est = estimate_dither(t, y, w, fs_hz=FS, dither_hz=OMEGA_HZ, gamma=30.0)
    assert np.mean(est.ctilde[est.settled()]) == pytest.approx(g_abs, rel=0.02)


def test_tracker_step_equals_process():
    t, y, *_ = dithered_loop(1.0, seconds=0.05)
    a = AmplitudeTracker(fs_hz=FS, dither_hz=OMEGA_HZ)
    b = AmplitudeTracker(fs_hz=FS, dither_hz=OMEGA_HZ)
    np.testing.assert_allclose(a.process(y), [b.step(v) for v in y], rtol=1e-10, atol=1e-14)


def test_lbh_round_trip_closed_form():
    m = pyadkin()
    piezo, a_h, phi = 25.0, 13.5, 4.2
    c = 1.025 * math.sqrt(phi) * a_h * piezo  # eq. 3.16 (magnitude)
    g0 = g0_magnitude(m, OMEGA_HZ)
    assert g0 == pytest.approx(abs(m.evaluate_s(np.array([2j * math.pi * OMEGA_HZ]))[0]) / abs(m.dc_gain), rel=1e-12)
    lbh = lbh_from_ctilde([c * g0, 2 * c * g0], piezo_a_per_v=piezo, g0_abs=g0, a_h=a_h)
    np.testing.assert_allclose(lbh, [phi, 4 * phi], rtol=1e-12)
    with pytest.raises(InputError):
        lbh_from_ctilde([1.0], piezo_a_per_v=0.0, g0_abs=g0)


def test_gap_modulation_closed_form():
    # i ~ exp(-1.025 sqrt(phi) delta): a gap oscillation of d_amp gives ln i amplitude 1.025 sqrt(phi) d_amp
    phi, d_amp = 3.6, 0.02
    ry = 1.025 * math.sqrt(phi) * d_amp
    assert gap_modulation_lbh([ry], gap_amplitude_a=d_amp)[0] == pytest.approx(phi, rel=1e-12)
    # (3.3)'s 0.952 is 1 / 1.025^2 = 0.9518 to three digits


def test_ctilde_nan_before_signal():
    np.testing.assert_array_equal(np.isnan(ctilde([1.0, 2.0], [0.0, 1.0])), [True, False])


def test_lbh_needs_model_and_piezo_together():
    t, y, w, *_ = dithered_loop(1.0, seconds=0.05)
    with pytest.raises(InputError, match="both"):
        estimate_dither(t, y, w, fs_hz=FS, dither_hz=OMEGA_HZ, model=pyadkin())
