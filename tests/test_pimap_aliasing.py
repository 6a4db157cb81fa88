"""The sampled maps' no-aliasing check (stmid.pimap.aliasing) against the exact
zero-order-hold discretisation of the plant (scipy's cont2discrete)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy import signal

from stmid.model import ResonantModel
from stmid.pimap import ControllerShape, pi_map, wc_grid
from stmid.pimap.aliasing import ALIAS_WARN, AliasingWarning, alias_ratio
from stmid.reference import pyadkin
from stmid.units import TWO_PI


def test_alias_ratio_is_the_hold_equivalents_departure_from_the_baseband_term():
    """G_d(e^{jwT}) of the ZOH discretisation is the sum of the held images
    (Franklin-Powell-Workman, ch. 4): |G_d - G z| / |G z| is the ratio.
    A 3 kHz pair (damping 0.01) and a 500 Hz real pole at fs = 10 kHz: the
    image of the pair reaches the baseband near 7 kHz - fs = -3 kHz."""
    fs = 10_000.0
    m = ResonantModel(2.0, real_poles_hz=(500.0,), pole_pairs=((3000.0, 0.01),))
    wp, wn = TWO_PI * 500.0, TWO_PI * 3000.0
    num = [2.0 * wp * wn**2]
    den = np.polymul([1.0, wp], [1.0, 2 * 0.01 * wn, wn**2])
    bd, ad, _ = signal.cont2discrete((num, den), 1.0 / fs, method="zoh")
    f = np.array([50.0, 400.0, 1500.0, 2900.0, 4000.0, 4900.0])
    _, gd = signal.freqz(bd.ravel(), ad, worN=f, fs=fs)
    x = np.pi * f / fs
    held = m.evaluate_s(1j * TWO_PI * f) * np.sinc(x / np.pi) * np.exp(-1j * x)
    truth = np.abs(gd - held) / np.abs(held)
    # the sum is cut at |k| <= 50: its terms fall as 1/k^3 here, the tail is < 1e-5 of the baseband
    np.testing.assert_allclose(alias_ratio(m, fs, f), truth, rtol=1e-3, atol=1e-6)
    assert truth[0] < 1e-3 and truth[-1] > 0.5  # negligible at low frequency, large near Nyquist


def test_sampled_map_warns_where_the_images_set_the_curves():
    """Pyadkin at fs = 10 kHz: its 8.25 kHz resonance's image falls on 1.75 kHz,
    inside the band that sets the curves; at the seed's 50 kHz it has rolled
    off (the images stay under ALIAS_WARN at every crossing and peak)."""
    wc = wc_grid(1e3, 1e5, 5)
    with pytest.warns(AliasingWarning, match=r"fs = 10000 Hz: the images of .* above Nyquist reach \d+ %"):
        pi_map(pyadkin(), wc_rad_s=wc, controller=ControllerShape.make(analysis="sampled", fs_hz=10_000.0))
    with warnings.catch_warnings():
        warnings.simplefilter("error", AliasingWarning)
        m = pi_map(pyadkin(), wc_rad_s=wc, controller=ControllerShape.make(analysis="sampled", fs_hz=50_000.0))
    f = np.concatenate([m.maps[0].f_crossing_hz, m.maps[0].f_peak_hz])
    f = f[np.isfinite(f)]
    assert f.size and alias_ratio(pyadkin(), 50_000.0, f).max() < ALIAS_WARN


def test_a_biproper_plants_feedthrough_is_counted():
    """As many zeros as poles: G(inf) = D != 0 jumps at the sampling instants,
    and the image sum converges to the jumps' midpoints; with D j sin(x) e^{-jx}
    added it is scipy's ZOH discretisation again (to the sum's 1/k tail, 1e-2).
    Without that term the ratio at 1 kHz was 0.03 against the true 0.13, under
    ALIAS_WARN."""
    from stmid.pimap.aliasing import feedthrough

    fs = 10_000.0
    m = ResonantModel(2.0, real_poles_hz=(500.0,), real_zeros_hz=(2000.0,))
    assert feedthrough(m) == pytest.approx(2.0 * 500.0 / 2000.0, rel=1e-15)
    assert feedthrough(pyadkin()) == 0.0
    wp, wz = TWO_PI * 500.0, TWO_PI * 2000.0
    bd, ad, _ = signal.cont2discrete(([2.0 * wp / wz, 2.0 * wp], [1.0, wp]), 1.0 / fs, method="zoh")
    f = np.array([50.0, 1000.0, 3000.0, 4900.0])
    _, gd = signal.freqz(bd.ravel(), ad, worN=f, fs=fs)
    x = np.pi * f / fs
    held = m.evaluate_s(1j * TWO_PI * f) * np.sinc(x / np.pi) * np.exp(-1j * x)
    truth = np.abs(gd - held) / np.abs(held)
    np.testing.assert_allclose(alias_ratio(m, fs, f), truth, rtol=1e-2, atol=1e-5)
    assert truth[1] > ALIAS_WARN
