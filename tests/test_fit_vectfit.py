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
    with pytest.raises(InputError, match="finite"):
        vector_fit(f, h, initial_poles_rad_s=[complex(np.nan, 1.0), complex(np.nan, -1.0)])
    with pytest.raises(InputError, match="at least one starting pole"):
        vector_fit(f, h, initial_poles_rad_s=[])
    with pytest.raises(InputError, match="asymptote"):
        vector_fit(f, h, n_poles=1, asymptote="quadratic")


# --- robustness: noise-free data at and above the true order ---

_MODELS = {"lyding": lyding, "pyadkin": pyadkin, "omicron": omicron}


def _exact(name):
    m = _MODELS[name]()
    f = log_grid(400)
    return m, f, m.response(f).h, _true_poles(m).size


@pytest.mark.parametrize("relaxed", [True, False])
@pytest.mark.parametrize("weighted", [True, False])
@pytest.mark.parametrize("extra", [0, 1, 2, 3, 4])
@pytest.mark.parametrize("name", sorted(_MODELS))
def test_noise_free_data_at_true_order_plus_k_fits_and_ranks_follow_theory(name, extra, weighted, relaxed):
    m, f, h, n_true = _exact(name)
    n = n_true + extra
    vf = vector_fit(f, h, n_poles=n, weights=1 / np.abs(h) if weighted else None, delay_s=m.delay_s, relaxed=relaxed)
    assert vf.n_poles == n
    assert np.all(vf.poles_rad_s.real < 0)
    np.testing.assert_allclose(vf.response_h(f), h, rtol=1e-6, atol=0)
    # Exact data h = P/Q (deg Q = n_true): sigma h = f holds exactly for
    # sigma = Q T / prod(s - a), T any polynomial of degree n - n_true, so the
    # sigma block R22 (n + 1 unknowns) has rank n_true; the relaxation row adds
    # one. The starting poles are generic, so the first step shows exactly that.
    assert vf.full_rank == (n + 1 if relaxed else n)
    assert vf.ranks[0] == (n_true + 1 if relaxed else n_true)
    assert vf.rank_deficient == (extra > 0)
    assert len(vf.ranks) == len(vf.condition_numbers) == vf.iterations


def _brute_force_singular_values(f, h, w, poles_rad_s):
    """Singular values of the column-scaled relaxed small system, computed
    without QR: the f-part is projected out with an SVD least squares on the
    dense complex-stacked matrix, and ``[P A_sigma; beta row]`` has the same
    singular values as ``[R22; beta row]``."""
    w_ref = TWO_PI * f.max()
    s = 1j * TWO_PI * f / w_ref
    cols = []
    for a in poles_rad_s / w_ref:
        if a.imag > 0:
            cols += [1 / (s - a) + 1 / (s - np.conj(a)), 1j / (s - a) - 1j / (s - np.conj(a))]
        elif a.imag == 0:
            cols.append(1 / (s - a.real))
    phi = np.column_stack(cols + [np.ones_like(s)])
    a_f = w[:, None] * phi
    a_sigma = -(w * h)[:, None] * phi
    a_f, a_sigma = (np.vstack([z.real, z.imag]) for z in (a_f, a_sigma))
    scale = np.linalg.norm(a_sigma, axis=0)
    projected = a_sigma - a_f @ np.linalg.lstsq(a_f, a_sigma, rcond=None)[0]
    beta = np.linalg.norm(w * h) / f.size
    row = beta * phi.real.sum(axis=0)
    return np.linalg.svd(np.vstack([projected, row]) / scale, compute_uv=False)


@pytest.mark.parametrize("name,extra", [("omicron", 0), ("pyadkin", 0), ("omicron", 2), ("pyadkin", 3)])
def test_recorded_condition_number_and_rank_match_a_brute_force_computation(name, extra):
    m, f, h, n_true = _exact(name)
    n = n_true + extra
    w = 1 / np.abs(h)
    vf = vector_fit(f, h, n_poles=n, weights=w, delay_s=m.delay_s, max_iterations=1)
    hd = h * np.exp(1j * TWO_PI * f * m.delay_s)
    sv = _brute_force_singular_values(f, hd, w, starting_poles(n, f.min(), f.max()))
    assert vf.ranks == (int(np.count_nonzero(sv > 1e-9 * sv[0])),)
    if extra == 0:
        np.testing.assert_allclose(vf.condition_numbers[0], sv[0] / sv[-1], rtol=1e-6)
    else:
        # the null directions sit at rounding level in both computations
        assert vf.condition_numbers[0] > 1e12 and sv[0] / sv[-1] > 1e12


def test_zero_response_is_a_degenerate_relocation_that_keeps_the_starting_poles():
    f = log_grid(100)
    vf = vector_fit(f, np.zeros(f.size, complex), n_poles=4)
    np.testing.assert_array_equal(vf.poles_rad_s, starting_poles(4, f.min(), f.max()))
    assert vf.ranks == (0,) and not vf.converged
    np.testing.assert_array_equal(vf.response_h(f), 0.0)


@pytest.mark.parametrize("scale", [1e-300, 1e300])
def test_extreme_magnitudes_fit_like_unit_data(scale):
    # The problem is homogeneous in h and in the weights: scaling both by huge
    # or tiny factors must give the unit-scale model scaled (rtol 1e-9).
    m = pyadkin()
    f = log_grid(200)
    h = m.response(f).h
    ref = vector_fit(f, h, n_poles=7, delay_s=m.delay_s)
    vf = vector_fit(f, h * scale, n_poles=7, weights=np.full(f.size, 1 / scale), delay_s=m.delay_s)
    np.testing.assert_allclose(vf.poles_rad_s, ref.poles_rad_s, rtol=1e-9)
    np.testing.assert_allclose(vf.residues / scale, ref.residues, rtol=1e-9)
    assert vf.rms_rel < 1e-12 and ref.rms_rel < 1e-12  # both at rounding level


@pytest.mark.parametrize("n", [1, 2, 3])
def test_integrator_data_put_a_pole_at_the_origin_without_warnings(n):
    # h = 1/s: the relocation lands on (or within rounding of) s = 0. The fit
    # must still match (rtol 1e-9) and the DC gain be "infinite" (|C| > 1e9,
    # the data are 1/(2 pi 10 Hz) = 0.016 at the lowest point), with no
    # divide-by-zero warning (warnings are errors here).
    f = log_grid(300)
    h = 1 / (1j * TWO_PI * f)
    vf = vector_fit(f, h, n_poles=n)
    assert np.all(vf.poles_rad_s.real <= 0)
    np.testing.assert_allclose(vf.response_h(f), h, rtol=1e-9, atol=0)
    assert abs(vf.dc_gain()) > 1e9
    if not np.isfinite(vf.dc_gain()):  # pole exactly at 0: refused with a message
        with pytest.raises(InputError, match="DC gain"):
            vf.to_resonant()


def test_inputs_are_not_modified():
    m = pyadkin()
    f = log_grid(150)
    h = m.response(f).h
    w = 1 / np.abs(h)
    p0 = starting_poles(7, f.min(), f.max())
    copies = [a.copy() for a in (f, h, w, p0)]
    vector_fit(f, h, weights=w, initial_poles_rad_s=p0, delay_s=m.delay_s)
    for a, b in zip((f, h, w, p0), copies):
        np.testing.assert_array_equal(a, b)


def test_improper_data_take_the_fixed_d_tilde_path_and_fit_with_a_linear_asymptote():
    # h = s^2 G (Lyding: 11 poles, 10 zeros) has one zero more than poles.
    # With a constant asymptote sigma h can be proper only if sigma(inf) = d~
    # = 0, so the relaxed solve gives d~ ~ 0 and d~ is fixed at 1e-8
    # (Gustavsen 2006); the recorded rank is then that of R22 without its d~
    # column, which by the rank argument above is the true order, 11. The
    # model class cannot represent the data, but no exception and stable
    # poles. With the linear asymptote the same data fit exactly (rtol 1e-6).
    m = lyding()
    f = log_grid(400)
    h = m.response(f).h * (1j * TWO_PI * f) ** 2
    w = 1 / np.abs(h)
    vf = vector_fit(f, h, n_poles=12, weights=w, delay_s=m.delay_s, asymptote="constant", max_iterations=3)
    assert vf.full_rank == 13 and vf.ranks[0] == 11
    assert np.all(vf.poles_rad_s.real < 0) and np.isfinite(vf.rms)
    vf = vector_fit(f, h, n_poles=12, weights=w, delay_s=m.delay_s, asymptote="linear")
    assert vf.ranks[0] == 12  # true order + 1
    np.testing.assert_allclose(vf.response_h(f), h, rtol=1e-6, atol=0)


@pytest.mark.parametrize("n", [1, 2, 5, 9, 16])
def test_pencil_eigenvalues_are_scipys_bit_for_bit_and_the_zeros_are_cached_copies(n):
    """The direct LAPACK call behind zeros_rad_s gives scipy.linalg.eigvals'
    finite values exactly (same dggev), with a singular and a regular B."""
    import scipy.linalg

    from stmid.fit.vectfit import _finite_eigvals

    rng = np.random.default_rng(n)
    for e in (0.0, 0.3):
        a = rng.normal(size=(n + 1, n + 1))
        b = np.zeros((n + 1, n + 1))
        b[:n, :n] = np.eye(n)
        b[n, n] = -e
        ref = scipy.linalg.eigvals(a, b)
        np.testing.assert_array_equal(_finite_eigvals(a, b), ref[np.isfinite(ref)])
    with pytest.raises(ValueError, match="infs or NaNs"):
        _finite_eigvals(np.full((2, 2), np.nan), np.eye(2))
    f = log_grid(150)
    vf = vector_fit(f, pyadkin().response(f).h, n_poles=6)
    z1 = vf.zeros_rad_s()
    z1[:] = 0.0  # a caller's edit must not reach the cached zeros
    assert np.all(vf.zeros_rad_s() != 0.0)
