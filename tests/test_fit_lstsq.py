"""Levy / Sanathanan-Koerner least squares (stmid.fit.lstsq)."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.fit.lstsq import levy_sk_fit
from stmid.reference import omicron, pyadkin

from _fit_data import log_grid, noisy_response


def test_exact_omicron_coefficients_eq_3_15():
    m = omicron()
    f = log_grid(300)
    r = levy_sk_fit(f, m.response(f).h, n_num=2, n_den=4)
    # eq. (3.15): num = -7.57e8 (s^2 - 64550 s + 1.35e9), den monic in the seed,
    # normalised here to den(0) = 1.
    den_seed = np.polymul(np.polymul([1, 13270.0], [1, 3135.0]), [1, 2853.0, 2.418e7])
    num_seed = -7.57e8 * np.array([1, -64550.0, 1.35e9])
    np.testing.assert_allclose(r.den, den_seed / den_seed[-1], rtol=1e-7)
    np.testing.assert_allclose(r.num, num_seed / den_seed[-1], rtol=1e-7)
    assert r.rms_rel < 1e-10


def test_delay_removed_first():
    m = pyadkin()
    f = log_grid(400)
    r = levy_sk_fit(f, m.response(f).h, n_num=5, n_den=7, delay_s=m.delay_s)
    rm = r.to_resonant()
    for p, q in zip(rm.pole_pairs, m.pole_pairs):
        assert p.hz == pytest.approx(q.hz, rel=1e-7)
        assert p.damping == pytest.approx(q.damping, rel=1e-5)


def test_sk_iterations_reduce_output_error_on_noisy_data():
    m = omicron()
    g = noisy_response(m, seed=5, rel_hi=0.02, rel_lo=0.05)
    w = 1 / np.sqrt(g.variance)
    levy = levy_sk_fit(g.f_hz, g.h, n_num=2, n_den=4, weights=w, sk_iterations=0)
    sk = levy_sk_fit(g.f_hz, g.h, n_num=2, n_den=4, weights=w, sk_iterations=30)
    err = lambda r: np.sum((w * np.abs(r.response_h(g.f_hz) - g.h)) ** 2)  # noqa: E731
    assert sk.converged
    assert err(sk) <= err(levy)
    # Output-error optimal within noise: chi2/dof near 1.
    assert 0.8 < 2 * err(sk) / (2 * len(g) - 7) < 1.25
    rm = sk.to_resonant()
    assert rm.pole_pairs[0].hz == pytest.approx(m.pole_pairs[0].hz, rel=5e-3)
    assert rm.zero_pairs[0].damping < 0  # right-half-plane pair kept


def test_bad_input():
    f = log_grid(3)
    with pytest.raises(InputError, match="too few"):
        levy_sk_fit(f, np.ones(3, complex), n_num=2, n_den=4)
    with pytest.raises(InputError, match="n_den"):
        levy_sk_fit(f, np.ones(3, complex), n_num=0, n_den=0)
