"""Vector fitting (stmid.fit.vectfit) against exact rational data."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.fit.vectfit import starting_poles, vector_fit
from stmid.reference import lyding, omicron, pyadkin
from stmid.units import TWO_PI

from _fit_data import log_grid, noisy_response


def _true_poles(model):
    _, p, _ = model.zpk()
    return np.sort_complex(p)


def _match(a, b):
    """Largest relative distance between two root sets (each root matched to its nearest)."""
    a, b = np.asarray(a), np.asarray(b)
    assert a.size == b.size
    return max(np.min(np.abs(b - x)) / abs(x) for x in a)


@pytest.mark.parametrize("factory,n", [(omicron, 4), (pyadkin, 7), (lyding, 11)])
def test_exact_data_recovers_poles_and_zeros(factory, n):
    m = factory()
    f = log_grid(400)
    h = m.response(f).h
    vf = vector_fit(f, h, n_poles=n, weights=1 / np.abs(h), delay_s=m.delay_s)
    assert vf.converged
    assert vf.rms_rel < 1e-8
    assert _match(vf.poles_rad_s, _true_poles(m)) < 1e-7
    z_true, _, _ = m.zpk()
    z = vf.zeros_rad_s()
    # The constant term makes one extra zero where the model has relative degree
    # > 0; it must lie far out of band. Every true zero must be found.
    assert all(np.min(np.abs(z - zt)) / abs(zt) < 1e-6 for zt in z_true)
    extra = [zz for zz in z if np.min(np.abs(z_true - zz)) / abs(zz) > 1e-6] if z_true.size else list(z)
    assert all(abs(zz) / TWO_PI > 1e5 for zz in extra)
    np.testing.assert_allclose(vf.dc_gain(), m.dc_gain, rtol=1e-8)


def test_residues_are_conjugate_and_real_arithmetic_gives_hermitian_response():
    m = pyadkin()
    f = log_grid(300)
    h = m.response(f).h
    vf = vector_fit(f, h, n_poles=7, delay_s=m.delay_s)
    for a, c in zip(vf.poles_rad_s, vf.residues):
        k = np.argmin(np.abs(vf.poles_rad_s - np.conj(a)))
        assert vf.residues[k] == pytest.approx(np.conj(c), rel=1e-12, abs=1e-12 * abs(c))
    s = 1j * TWO_PI * np.array([123.0, 4567.0])
    np.testing.assert_allclose(vf.rational_s(-s), np.conj(vf.rational_s(s)), rtol=1e-12)


def test_unstable_starting_poles_are_flipped_and_converge():
    m = omicron()
    f = log_grid(300)
    h = m.response(f).h
    start = -starting_poles(4, 10.0, 20000.0).real + 1j * starting_poles(4, 10.0, 20000.0).imag
    assert np.all(start.real > 0)
    vf = vector_fit(f, h, initial_poles_rad_s=start)
    assert np.all(vf.poles_rad_s.real < 0)
    assert _match(vf.poles_rad_s, _true_poles(m)) < 1e-7


def test_unstable_plant_is_fitted_by_its_stable_reflection_only():
    # G = 1/(1 - s/a): the fitter keeps poles stable (flipping), so it cannot
    # reproduce the phase, but the magnitude it gets right is that of the mirror.
    f = log_grid(200, 10, 1e4)
    s = 1j * TWO_PI * f
    a = TWO_PI * 300.0
    h = 1 / (1 - s / a)
    vf = vector_fit(f, h, n_poles=1)
    assert np.all(vf.poles_rad_s.real < 0)
    assert abs(vf.poles_rad_s[0] + a) / a < 0.05


def test_zero_weights_ignore_corrupted_points():
    m = pyadkin()
    f = log_grid(400)
    h = m.response(f).h.copy()
    w = 1 / np.abs(h)
    bad = slice(100, 140)
    h[bad] *= 3.0 * np.exp(1j)
    w[bad] = 0.0
    vf = vector_fit(f, h, n_poles=7, weights=w, delay_s=m.delay_s)
    assert _match(vf.poles_rad_s, _true_poles(m)) < 1e-7


@pytest.mark.parametrize("relaxed", [True, False])
def test_noisy_data_pole_accuracy(relaxed):
    m = pyadkin()
    g = noisy_response(m, seed=3)
    vf = vector_fit(g.f_hz, g.h, n_poles=7, weights=1 / np.sqrt(g.variance), delay_s=m.delay_s, relaxed=relaxed)
    rm = vf.to_resonant(f_keep_max_hz=40000)
    for p, q in zip(rm.pole_pairs, m.pole_pairs):
        assert p.hz == pytest.approx(q.hz, rel=5e-4)
        assert p.damping == pytest.approx(q.damping, rel=0.1)


def test_linear_asymptote_fits_improper_data():
    # Loudspeaker-like impedance: R + s L + resonance; degree(num) = degree(den) + 1.
    f = log_grid(300, 10, 20000)
    s = 1j * TWO_PI * f
    wr = TWO_PI * 45.0
    h = 6.0 + s * 5e-4 + 20.0 * (s * wr / 3) / (s * s + s * wr / 3 + wr * wr)
    vf = vector_fit(f, h, n_poles=2, asymptote="linear")
    assert vf.rms_rel < 1e-9
    assert vf.e == pytest.approx(5e-4, rel=1e-8)


def test_bad_input():
    f = log_grid(10)
    h = np.ones(10, complex)
    with pytest.raises(InputError, match="too few"):
        vector_fit(f, h, n_poles=10)
    with pytest.raises(InputError, match="finite"):
        vector_fit(f, np.where(f > 100, np.nan, h), n_poles=1)
    with pytest.raises(InputError, match="weights"):
        vector_fit(f, h, n_poles=1, weights=-np.ones(10))
    with pytest.raises(InputError, match="at least one pole"):
        vector_fit(f, h, n_poles=0)
