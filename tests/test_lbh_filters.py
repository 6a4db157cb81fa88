"""Amplitude estimators of seed §4.3 against closed forms."""

import math

import numpy as np
import pytest
from scipy import signal

from stmid import InputError
from stmid.lbh import BandPass, LockIn, LyapunovFilter

FS = 50_000.0


def sine(n, f_hz, amp, phase=0.0, fs=FS):
    t = np.arange(n) / fs
    return amp * np.sin(2 * np.pi * f_hz * t + phase)


def test_bandpass_edges_and_centre():
    bp = BandPass(FS, 1000.0, 300.0)
    lo, hi = bp.edges_hz
    assert hi - lo == pytest.approx(300.0, rel=1e-12)
    assert lo * hi == pytest.approx(1000.0**2, rel=1e-12)
    b, a = bp.ba
    assert len(a) == 3  # second order
    _, h = signal.freqz(b, a, worN=[lo, hi, 1000.0], fs=FS)
    np.testing.assert_allclose(np.abs(h[:2]), 1 / np.sqrt(2), rtol=1e-9)
    assert abs(h[2]) == pytest.approx(1.0, abs=1e-3)
    # bilinear transform of the analog prototype B s / (s^2 + B s + w0^2) with
    # pre-warped edges: closed form at any frequency
    warp = lambda f: 2 * FS * np.tan(np.pi * f / FS)  # noqa: E731
    w1, w2 = warp(lo), warp(hi)
    f = np.array([50.0, 700.0, 1400.0, 10_000.0])
    wa = warp(f)
    truth = (w2 - w1) * wa / np.sqrt((w1 * w2 - wa**2) ** 2 + ((w2 - w1) * wa) ** 2)
    _, hf = signal.freqz(b, a, worN=f, fs=FS)
    np.testing.assert_allclose(np.abs(hf), truth, rtol=1e-9)
    assert bp.gain_at_center == pytest.approx(abs(h[2]), rel=1e-12)


@pytest.mark.parametrize("make", [
    lambda: BandPass(FS, 1000.0),
    lambda: LyapunovFilter(FS, 1000.0, 300.0),
    lambda: LockIn(FS, 1000.0, 100.0),
])
def test_step_equals_process(make):
    rng = np.random.default_rng(0)
    x = sine(3000, 1000.0, 0.3, 0.4) + 0.05 * rng.normal(size=3000) + 0.2
    a, b = make(), make()
    whole = a.process(x[:1700])
    whole = np.concatenate([whole, a.process(x[1700:])])  # continues the state
    one = np.array([b.step(v) for v in x])
    np.testing.assert_allclose(whole, one, rtol=1e-10, atol=1e-13)


def test_lyapunov_converges_with_time_constant_two_over_gamma():
    gamma, amp, psi = 200.0, 0.7, 0.9
    f = LyapunovFilter(FS, 1000.0, gamma)
    n = int(FS * 30 / gamma)
    est = f.process(sine(n, 1000.0, amp, psi))
    t = np.arange(1, n + 1) / FS
    # averaged error dynamics: X_hat = X (1 - exp(-gamma t / 2))
    k = int(FS * 2 / gamma)
    assert est[k - 1] == pytest.approx(amp * (1 - math.exp(-gamma * t[k - 1] / 2)), rel=0.02)
    assert est[-1] == pytest.approx(amp, rel=1e-4)
    # phase of X sin(Omega t + psi), eq. (4.9)
    assert f.phase_rad == pytest.approx(psi, abs=1e-3)


def test_lyapunov_tracks_amplitude_step():
    gamma = 500.0
    f = LyapunovFilter(FS, 4000.0, gamma)
    x = np.concatenate([sine(20000, 4000.0, 1.0), sine(20000, 4000.0, 1.5)[::1]])
    # second half continues the phase: build it from one time axis
    t = np.arange(40000) / FS
    x = np.where(t < 0.4, 1.0, 1.5) * np.sin(2 * np.pi * 4000 * t)
    est = f.process(x)
    assert est[19999] == pytest.approx(1.0, rel=1e-3)
    assert est[-1] == pytest.approx(1.5, rel=1e-3)


def test_lockin_amplitude_with_offset_and_harmonic():
    x = 0.8 + sine(50_000, 1000.0, 0.25, 1.1) + sine(50_000, 3000.0, 0.5)
    li = LockIn(FS, 1000.0, 50.0)
    est = li.process(x)
    assert np.median(est[-5000:]) == pytest.approx(0.25, rel=2e-3)
    assert np.ptp(est[-5000:]) < 0.01 * 0.25


def test_lockin_and_lyapunov_agree_in_noise():
    rng = np.random.default_rng(3)
    x = sine(100_000, 1000.0, 0.1) + 0.03 * rng.normal(size=100_000)  # SNR ~ 10 dB at Omega per 300 Hz
    lya = LyapunovFilter(FS, 1000.0, 100.0).process(BandPass(FS, 1000.0).process(x))
    li = LockIn(FS, 1000.0, 20.0).process(x)
    assert np.mean(lya[50_000:]) == pytest.approx(0.1, rel=0.03)
    assert np.mean(li[50_000:]) == pytest.approx(0.1, rel=0.03)


@pytest.mark.parametrize("make, match", [
    (lambda: BandPass(FS, 25_000.0), "Nyquist"),
    (lambda: BandPass(FS, 100.0, 300.0), "does not fit"),
    (lambda: LyapunovFilter(FS, 1000.0, 0.0), "gamma"),
    (lambda: LyapunovFilter(FS, 1000.0, -3.0), "gamma"),
    (lambda: LockIn(FS, 1000.0, 2000.0), "bandwidth"),
    (lambda: LyapunovFilter(FS, 30_000.0), "Nyquist"),
])
def test_bad_settings(make, match):
    with pytest.raises(InputError, match=match):
        make()


def test_a_band_whose_geometric_top_edge_passes_nyquist_is_refused():
    # centre 400 Hz, 199 Hz wide at fs = 1 kHz: the arithmetic edges 300.5-499.5 Hz fit,
    # the geometric ones (f_lo f_hi = 400^2, the filter's) are 312.69-511.69 Hz and do not
    with pytest.raises(InputError, match=r"band-pass 312\.69-511\.69 Hz around the dither does not fit between 0 "
                                         r"and the Nyquist frequency 500 Hz"):
        BandPass(1000.0, 400.0, 199.0)
    lo, hi = BandPass(1000.0, 400.0, 150.0).edges_hz  # 331.6-481.6 Hz: accepted
    assert hi < 500.0 and lo * hi == pytest.approx(400.0**2, rel=1e-12)
