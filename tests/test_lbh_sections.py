"""The band-pass's closed forms (stmid.lbh.sections) against scipy.signal, and
against what each quantity means: the primed state filters a constant into a
constant, and the gain at DC and at the edges is known."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from stmid import InputError
from stmid.lbh.sections import butterworth_bandpass, gain_at, steady_state

#: (fs, f_lo, f_hi) in Hz: the seed's 300 Hz band at 1 kHz, the scan's 400 Hz
#: at 4 kHz, a band hugging 0 Hz, one hugging Nyquist, a wide one
BANDS = [
    (50_000.0, 860.0, 1160.0),
    (50_000.0, 3812.0, 4212.0),
    (1_000.0, 0.05, 3.0),
    (1_000.0, 440.0, 499.9),
    (2.0e6, 1_000.0, 900_000.0),
]


@pytest.mark.parametrize(("fs", "lo", "hi"), BANDS)
def test_bandpass_is_scipys_butterworth(fs, lo, hi):
    b, a = butterworth_bandpass(fs, lo, hi)
    b_ref, a_ref = signal.butter(1, (lo, hi), btype="bandpass", fs=fs)
    np.testing.assert_allclose(a, a_ref, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(b, b_ref, rtol=1e-11, atol=0)
    # the edges are exact in the digital domain: -3 dB, and 0 at DC and Nyquist
    assert gain_at(b, a, lo, fs) == pytest.approx(1 / math.sqrt(2), rel=1e-9)
    assert gain_at(b, a, hi, fs) == pytest.approx(1 / math.sqrt(2), rel=1e-9)


@pytest.mark.parametrize(("lo", "hi"), [(1000.0, 1000.0001), (3812.123, 3812.1231), (0.07, 0.07000001), (24_000.0, 24_000.01)])
def test_a_narrow_band_keeps_the_numerators_digits(lo, hi):
    # bands 3e-8 to 4e-7 of their edge wide: the numerator b0 = B K / a0, with the width
    # from sin(x_hi - x_lo) / (cos cos), against the same design in 50-digit arithmetic
    # (decimal; the pre-warped edges' tangents from Taylor series). The difference of
    # the two tangents in floats is off by 1e-10 to 2e-9 relative on these bands
    import decimal

    fs = 50_000.0
    b, a = butterworth_bandpass(fs, lo, hi)
    decimal.getcontext().prec = 50
    d = decimal.Decimal

    def tan(x):  # Taylor series of sin and cos to 50 digits (x < 1.51)
        s, c, term, k = d(0), d(0), d(1), 0
        while k < 3 or abs(term) > d(10) ** -60:
            term = x ** k / math.factorial(k)
            if k % 2:
                s += (-1) ** (k // 2) * term
            else:
                c += (-1) ** (k // 2) * term
            k += 1
        return s / c

    pi = d("3.14159265358979323846264338327950288419716939937510")
    k2 = d(2) * d(fs)
    w_lo, w_hi = k2 * tan(pi * d(lo) / d(fs)), k2 * tan(pi * d(hi) / d(fs))
    bk = (w_hi - w_lo) * k2
    b0 = bk / (k2 * k2 + bk + w_lo * w_hi)
    assert abs(b[0] / float(b0) - 1.0) < 1e-12  # b0 is 6e-13 to 6e-7: no absolute slack


@pytest.mark.parametrize(("fs", "lo", "hi"), [(1000.0, 100.0, 600.0), (1000.0, 0.0, 10.0), (1000.0, 20.0, 10.0),
                                              (float("nan"), 1.0, 2.0)])
def test_edges_outside_zero_to_nyquist_are_refused(fs, lo, hi):
    with pytest.raises(InputError, match="0 < f_lo < f_hi < fs / 2"):
        butterworth_bandpass(fs, lo, hi)


FILTERS = [
    butterworth_bandpass(50_000.0, 860.0, 1160.0),
    signal.butter(1, 400.0, btype="highpass", fs=50_000.0),
    signal.butter(4, 100.0, btype="lowpass", fs=50_000.0),
    signal.butter(3, 0.3),
    (np.array([0.5, 0.25]), np.array([2.0, -0.6, 0.1])),  # b shorter than a, a[0] != 1
    (np.array([1.0, -0.2, 0.3, 0.1]), np.array([1.0, 0.4])),  # a shorter than b (FIR tail)
]


def _tols(b, a):
    """(rtol, atol): rounding bounds of anything computed from H(1) = sum(b) / sum(a).
    The denominator's sum cancels by ``kappa = sum|a| / |sum a|`` (6e8 for the
    4th-order low-pass at fs / 500, whose poles crowd z = 1; 1-40 for the others),
    the numerator's is 0 for a band-pass or high-pass, hence the absolute part."""
    eps = np.finfo(float).eps
    kappa = np.abs(a).sum() / abs(np.sum(a))
    return 8 * eps * kappa, 8 * eps * kappa * np.abs(b).sum() / abs(a[0])


@pytest.mark.parametrize("ba", FILTERS, ids=["bandpass", "highpass1", "lowpass4", "lowpass3", "short b", "short a"])
def test_steady_state_is_lfilter_zi_and_holds_a_constant(ba):
    b, a = ba
    zi = steady_state(b, a)
    rtol, atol = _tols(b, a)
    np.testing.assert_allclose(zi, signal.lfilter_zi(b, a), rtol=rtol, atol=atol)
    # what it means: started there, a constant input x0 comes out as H(1) x0 from the first sample
    x0 = -0.37
    y, _ = signal.lfilter(b, a, np.full(50, x0), zi=zi * x0)
    np.testing.assert_allclose(y, np.sum(b) / np.sum(a) * x0, rtol=rtol, atol=atol)


@pytest.mark.parametrize("ba", FILTERS[:4], ids=["bandpass", "highpass1", "lowpass4", "lowpass3"])
def test_gain_at_is_freqz(ba):
    b, a = ba
    fs = 50_000.0
    f = np.array([0.0, 3.0, 400.0, 1000.0, 12_345.0, 24_999.0])
    _, h = signal.freqz(b, a, worN=f, fs=fs)
    rtol, atol = _tols(b, a)
    np.testing.assert_allclose([gain_at(b, a, x, fs) for x in f], np.abs(h), rtol=rtol, atol=atol)
    assert gain_at(b, a, 0.0, fs) == pytest.approx(abs(np.sum(b) / np.sum(a)), rel=rtol, abs=atol)
