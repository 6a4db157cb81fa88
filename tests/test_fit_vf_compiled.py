"""The compiled parts of vector fitting (stmid.fit.vf_lapack, vf_kernel,
vf_linalg, vf_relocation) against independent computations: SciPy's own LAPACK
wrappers, the rows built densely with numpy, numpy's least squares and SVD,
and the singular-value inequalities the rank proof rests on."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import lapack

from stmid.fit import vectfit
from stmid.fit.vf_native import numba_code

numba_code()
from stmid.fit import vf_kernel, vf_lapack, vf_linalg, vf_relocation  # noqa: E402


def _dense_rows(om, w, wh, poles, n_extra, sigma):
    """The weighted real rows of the vector-fitting systems, straight from
    their definition (Gustavsen & Semlyen 1999 real basis), real parts on top."""
    s = 1j * om
    cols = []
    for a in poles:
        if a.imag > 0:
            cols += [1 / (s - a) + 1 / (s - np.conj(a)), 1j / (s - a) - 1j / (s - np.conj(a))]
        elif a.imag == 0:
            cols.append(1 / (s - a.real))
    phi = np.column_stack(cols)
    extra = [np.ones_like(s), s][:n_extra]
    left = w[:, None] * np.column_stack([phi] + extra) if extra else w[:, None] * phi
    right = -wh[:, None] * np.column_stack([phi, np.ones_like(s)]) if sigma else wh[:, None]
    m = np.column_stack([left, right])
    return np.vstack([m.real, m.imag]), phi.real.sum(axis=0)


_POLES = np.array([-0.01 + 0.3j, -0.01 - 0.3j, -0.02 + 0.7j, -0.02 - 0.7j, -0.1, -0.6], complex)


def _data(n_freqs=120, seed=3):
    rng = np.random.default_rng(seed)
    om = np.geomspace(1e-3, 1.0, n_freqs)
    w = 0.5 + rng.random(n_freqs)
    wh = w * (rng.standard_normal(n_freqs) + 1j * rng.standard_normal(n_freqs))
    return om, w, wh


@pytest.mark.parametrize("sigma", [True, False])
@pytest.mark.parametrize("n_extra", [0, 1, 2])
def test_fill_rows_writes_the_dense_rows_into_a_block_of_a_larger_matrix(n_extra, sigma):
    om, w, wh = _data()
    up, real = vf_relocation.split_poles(_POLES)
    dense, _ = _dense_rows(om, w, wh, _POLES, n_extra, sigma)
    k0, k1, top = 20, 70, 5  # frequencies 20..69 written from row 5 of a 2*50+5 row matrix
    rows = top + 2 * (k1 - k0)
    n_cols = dense.shape[1]
    buf = np.full(rows * n_cols, 7.0)
    re_phi = np.zeros(_POLES.size)
    vf_kernel.fill_rows(om, w, wh.real.copy(), wh.imag.copy(), up, real, n_extra, sigma, k0, k1, buf, rows, top,
                        re_phi, np.empty(2 * (k1 - k0)))
    block = buf.reshape(n_cols, rows).T
    expected = np.vstack([dense[k0:k1], dense[om.size + k0 : om.size + k1]])
    np.testing.assert_allclose(block[top:], expected, rtol=1e-13, atol=1e-13 * np.abs(expected).max())
    np.testing.assert_array_equal(block[:top], 7.0)  # rows above the block untouched
    # re_phi accumulates sum_k Re phi(s_k) over the block's frequencies only
    phi_re = _dense_rows(om[k0:k1], w[k0:k1], wh[k0:k1], _POLES, 0, False)[1]
    np.testing.assert_allclose(re_phi, phi_re, rtol=1e-13)


@pytest.mark.parametrize("factor", ["householder", "gram"])
@pytest.mark.parametrize("block_freqs", [1024, 16])
def test_r_factor_is_the_triangular_factor_of_the_dense_matrix(block_freqs, factor):
    # R^T R = M^T M, and |R| = |R_numpy| row by row (Householder signs may
    # differ), whether the rows come as one block or are folded 16 at a time;
    # the Gram factor (R = R_s D) is moreover numpy's Cholesky factor of M^T M
    om, w, wh = _data(n_freqs=90)
    up, real = vf_relocation.split_poles(_POLES)
    dense, re_phi_sum = _dense_rows(om, w, wh, _POLES, 1, True)
    work = np.empty(vf_linalg.work_size(om.size, dense.shape[1], block_freqs))
    re_phi = np.zeros(_POLES.size)
    whr, whi = wh.real.copy(), wh.imag.copy()
    if factor == "gram":
        r, accepted = vf_linalg.gram_r_factor(om, w, whr, whi, up, real, 1, re_phi, work, block_freqs, 1e300)
        assert accepted
    else:
        r = vf_linalg.r_factor(om, w, whr, whi, up, real, 1, True, re_phi, work, block_freqs)
    np.testing.assert_array_equal(np.tril(r, -1), 0.0)
    gram = dense.T @ dense
    np.testing.assert_allclose(r.T @ r, gram, rtol=0, atol=1e-12 * np.abs(gram).max())
    r_np = np.linalg.qr(dense, mode="r")
    # the Gram factor's error is eps kappa^2 where the Householder factor's is eps kappa
    rtol, atol = (1e-9, 1e-12) if factor == "householder" else (1e-9, 1e-11)
    np.testing.assert_allclose(np.abs(r), np.abs(r_np), rtol=rtol, atol=atol * np.abs(r_np).max())
    if factor == "gram":
        np.testing.assert_allclose(r, np.linalg.cholesky(gram).T, rtol=1e-9, atol=1e-11 * np.abs(r).max())
    np.testing.assert_allclose(re_phi, re_phi_sum, rtol=1e-13)


def test_gram_factor_is_refused_above_its_condition_bound():
    # the bound it tests is ||R_s||_F ||R_s^-1||_F of the column-scaled matrix,
    # computed here from numpy's QR: accepted just above it, refused just below
    om, w, wh = _data(n_freqs=90)
    up, real = vf_relocation.split_poles(_POLES)
    dense, _ = _dense_rows(om, w, wh, _POLES, 1, True)
    r_s = np.linalg.qr(dense / np.linalg.norm(dense, axis=0), mode="r")
    bound = np.linalg.norm(r_s) * np.linalg.norm(np.linalg.inv(r_s))
    work = np.empty(vf_linalg.work_size(om.size, dense.shape[1], 1024))
    args = (om, w, wh.real.copy(), wh.imag.copy(), up, real, 1, np.zeros(_POLES.size), work, 1024)
    assert vf_linalg.gram_r_factor(*args, 1.001 * bound)[1]
    assert not vf_linalg.gram_r_factor(*args, 0.999 * bound)[1]
    # a zero column (all weights zero) is refused, not divided by
    zero = (om, np.zeros_like(w), np.zeros_like(om), np.zeros_like(om)) + args[4:]
    assert not vf_linalg.gram_r_factor(*zero, 1e300)[1]


def test_gram_factor_relocation_moves_poles_as_the_householder_factor_does():
    # one relocation step with the Gram factor and one with the QR factor on
    # the same data: poles equal to about eps kappa^2 (the column-scaled
    # matrix's kappa is 12 here: 3e-14; measured 1.5e-14)
    om, w, wh = _data(n_freqs=200)
    n, n_extra = _POLES.size, 1
    work = np.empty(vf_linalg.work_size(om.size, 2 * n + n_extra + 1, 1024))
    beta = np.linalg.norm(wh) / om.size
    out = {}
    for try_gram in (True, False):
        out[try_gram] = vf_relocation._relocate(
            om, w, wh.real.copy(), wh.imag.copy(), beta, _POLES.copy(), n_extra, True, work, 1024, try_gram
        )
    gram, qr = out[True], out[False]
    assert gram[1] and qr[1] and gram[5] and not qr[5]
    np.testing.assert_allclose(gram[0], qr[0], rtol=1e-12, atol=0)
    assert not np.array_equal(gram[0], qr[0])  # really the two factorisations


def test_a_refused_gram_factor_falls_back_to_householder_for_the_rest_of_the_fit():
    # close starting pairs: the first step's scaled matrix has a condition bound
    # of 2.8e4 (> GRAM_KAPPA_MAX), the relocated poles' bound is 71. A refused step
    # is the Householder step bit for bit (re_phi summed once); relocate_poles then
    # stays on Householder: its 3 steps are 3 Householder steps bit for bit, and
    # not what Gram factors from step 2 on would give
    poles = vf_relocation.order_paired_poles(
        np.array([-0.001 + 0.3j, -0.001 - 0.3j, -0.001 + 0.3003j, -0.001 - 0.3003j, -0.1, -0.1001], complex)
    )
    om, w, wh = _data(n_freqs=3000)  # 3 blocks of 1024 frequencies
    n, n_extra = poles.size, 1
    work = np.empty(vf_linalg.work_size(om.size, 2 * n + n_extra + 1, 1024))
    beta = np.linalg.norm(wh) / om.size
    whr, whi = wh.real.copy(), wh.imag.copy()

    def step(p, try_gram):
        return vf_relocation._relocate(om, w, whr, whi, beta, p.copy(), n_extra, True, work, 1024, try_gram)

    refused, householder = step(poles, True), step(poles, False)
    assert not refused[5]
    np.testing.assert_array_equal(refused[0], householder[0])
    assert refused[3] == householder[3]
    chain = [householder[0]]
    for _ in range(2):
        chain.append(step(chain[-1], False)[0])
    second = step(chain[0], True)
    assert second[5]  # the second step alone would take the Gram factor
    assert not np.array_equal(second[0], chain[1])
    steps = 3
    got, done, _ = vf_relocation.relocate_poles(
        om, w, wh, beta, poles.copy(), n_extra, True, steps, 0.0, 1024,
        np.empty(steps), np.empty(steps, np.int64), np.empty((steps, n + 1, n + 1)),
    )
    assert done == steps
    np.testing.assert_array_equal(got, chain[-1])


def test_lapack_bridge_gives_what_scipys_wrappers_give():
    rng = np.random.default_rng(0)
    a = rng.standard_normal((40, 9))
    q = np.asfortranarray(a)
    assert vf_lapack.geqrt(q, 4, np.empty(36), np.empty(36)) == 0
    np.testing.assert_allclose(np.triu(q[:9]), np.triu(lapack.dgeqrt(4, a)[0][:9]), rtol=1e-14, atol=1e-14)
    sv = np.empty(9)
    assert vf_lapack.singular_values(np.asfortranarray(a), sv) == 0
    np.testing.assert_allclose(sv, lapack.dgesdd(a, compute_uv=0)[1], rtol=1e-14)
    u, vt = np.empty((9, 40)).T, np.empty((9, 9)).T
    assert vf_lapack.svd(np.asfortranarray(a), sv, u, vt) == 0
    np.testing.assert_allclose(u @ np.diag(sv) @ vt, a, rtol=0, atol=1e-13)
    h = rng.standard_normal((7, 7))
    wr, wi = np.empty(7), np.empty(7)
    assert vf_lapack.eigenvalues(np.asfortranarray(h), wr, wi) == 0
    wr2, wi2, *_ = lapack.dgeev(h, compute_vl=0, compute_vr=0)
    np.testing.assert_allclose(wr + 1j * wi, wr2 + 1j * wi2, rtol=1e-14)
    # a row-major 2-D array is refused, not misread
    assert vf_lapack.geqrt(np.ascontiguousarray(a), 4, np.empty(36), np.empty(36)) == -100
    # Gram matrix (upper triangle; with accumulate added to what is there), Cholesky, inverse
    c = np.zeros((9, 9)).T
    assert vf_lapack.gram_upper(np.asfortranarray(a[:25]), c, False) == 0
    assert vf_lapack.gram_upper(np.asfortranarray(a[25:]), c, True) == 0
    np.testing.assert_allclose(np.triu(c), np.triu(a.T @ a), rtol=1e-13, atol=1e-13)
    np.testing.assert_array_equal(np.tril(c, -1), 0.0)
    assert vf_lapack.cholesky_upper(c) == 0
    np.testing.assert_allclose(np.triu(c), np.linalg.cholesky(a.T @ a).T, rtol=1e-11, atol=1e-13)
    inv = np.asfortranarray(np.triu(c))
    assert vf_lapack.invert_upper(inv) == 0
    np.testing.assert_allclose(np.triu(inv) @ np.triu(c), np.eye(9), rtol=0, atol=1e-12)
    # not positive definite / singular: LAPACK's info > 0
    assert vf_lapack.cholesky_upper(np.asfortranarray(-np.eye(3))) > 0
    assert vf_lapack.invert_upper(np.asfortranarray(np.diag([1.0, 0.0, 2.0]))) > 0
    assert vf_lapack.gram_upper(np.ascontiguousarray(a), np.zeros((9, 9)).T, False) == -100


def _nearly_triangular(k, seed):
    """A k+1 x k system like the relaxed one: an upper triangle plus one dense row."""
    rng = np.random.default_rng(seed)
    a = np.vstack([np.triu(rng.standard_normal((k, k))) + 3 * np.eye(k), rng.standard_normal(k)])
    return a, rng.standard_normal(k + 1), 0.5 + rng.random(k)


@pytest.mark.parametrize("prove_rank", [True, False])
def test_full_rank_least_squares_matches_numpy(prove_rank):
    a, b, scale = _nearly_triangular(12, 1)
    x, cond, rank, tri = vf_linalg.lstsq_truncated(np.asfortranarray(a), b, scale, 1e-12, prove_rank)
    np.testing.assert_allclose(x, np.linalg.lstsq(a, b, rcond=None)[0], rtol=1e-11)
    assert rank == 12
    expected_cond = np.linalg.cond(a / scale)
    if prove_rank:  # the condition number is left for later, with the triangle it belongs to
        assert np.isnan(cond) and tri.shape == (12, 12)
        np.testing.assert_allclose(np.linalg.cond(tri), expected_cond, rtol=1e-10)
    else:
        np.testing.assert_allclose(cond, expected_cond, rtol=1e-10)
        assert tri.shape == (0, 0)


def test_rank_deficient_least_squares_is_the_truncated_minimum_norm_solution():
    a, b, scale = _nearly_triangular(8, 2)
    a[:, 5] = a[:, 2] * (scale[5] / scale[2])  # scaled columns 2 and 5 equal: rank 7
    x, cond, rank, tri = vf_linalg.lstsq_truncated(np.asfortranarray(a), b, scale, 1e-12, True)
    assert rank == 7 and cond > 1e12 and tri.shape == (0, 0)
    expected = np.linalg.pinv(a / scale, rcond=1e-12) @ b / scale
    np.testing.assert_allclose(x, expected, rtol=1e-9, atol=1e-12)


def test_degenerate_small_systems_give_zero_rank():
    a = np.zeros((4, 3), order="F")
    x, cond, rank, _ = vf_linalg.lstsq_truncated(a, np.ones(4), np.ones(3), 1e-12, True)
    assert rank == 0 and np.isinf(cond)
    np.testing.assert_array_equal(x, 0.0)
    a[1, 1] = np.inf
    x, cond, rank, _ = vf_linalg.lstsq_truncated(a, np.ones(4), np.ones(3), 1e-12, True)
    assert rank == 0 and np.all(np.isnan(x))


@pytest.mark.parametrize("seed", range(4))
def test_condition_bound_lies_between_the_condition_number_and_k_times_it(seed):
    # ||T||_F <= sqrt(k) s_max and ||T^-1||_F <= sqrt(k) / s_min (and each is at
    # least the 2-norm): cond <= ||T||_F ||T^-1||_F <= k cond.
    rng = np.random.default_rng(seed)
    k = 10
    t = np.asfortranarray(np.triu(rng.standard_normal((k, k))) * np.geomspace(1, 1e3, k))
    cond = np.linalg.cond(t)
    bound = vf_linalg.condition_bound(t)
    assert cond * (1 - 1e-12) <= bound <= k * cond * (1 + 1e-12)
    t[4, 4] = 0.0
    assert vf_linalg.condition_bound(t) == np.inf


def _reference_order(p):
    """Pole order of vector_fit written with numpy: pairs (upper, Re -> -|Re|)
    by |a| (stable), then real poles -|Re| by |a|."""
    near = np.abs(p.imag) <= 1e-7 * np.maximum(np.abs(p), 1e-300)
    up = p[~near & (p.imag > 0)]
    up = up[np.argsort(np.abs(up), kind="stable")]
    up = -np.abs(up.real) + 1j * up.imag
    real = -np.sort(np.abs(p[near].real))
    return np.concatenate([np.ravel(np.column_stack([up, np.conj(up)])), real + 0j])


@pytest.mark.parametrize("seed", range(5))
def test_conjugate_closed_poles_are_ordered_like_the_reference(seed):
    rng = np.random.default_rng(seed)
    up = (rng.choice([-1, 1], 4) * rng.random(4) + 1j * rng.random(4)) * 10.0 ** rng.integers(-2, 3, 4)
    real = rng.choice([-1, 1], 3) * rng.random(3)
    p = rng.permutation(np.concatenate([up, np.conj(up), real + 0j]))
    out = vf_relocation.order_paired_poles(p)
    np.testing.assert_array_equal(out, _reference_order(p))
    assert np.all(out.real <= 0)


def test_poles_not_closed_under_conjugation_are_left_to_the_caller():
    p = np.array([-1 + 2j, -1 - 2.1j, -3 + 0j])
    assert vf_relocation.order_paired_poles(p).size == 0
    # vector_fit's own ordering pairs them (mid-point of the near-conjugates)
    np.testing.assert_allclose(vectfit._order_poles(p), [-1 + 2.05j, -1 - 2.05j, -3], rtol=1e-12)


def test_numba_cache_is_keyed_by_the_sources_of_the_group(tmp_path, monkeypatch):
    import numba.core.config as numba_config

    from stmid.cache import numba_cache_keyed_by

    monkeypatch.setattr(numba_config, "CACHE_DIR", str(tmp_path / "cache"))
    a, b = tmp_path / "a.py", tmp_path / "b.py"
    a.write_text("x = 1\n")
    b.write_text("y = 2\n")
    with numba_cache_keyed_by([a, b]) as first:
        assert numba_config.CACHE_DIR == first
    assert numba_config.CACHE_DIR == str(tmp_path / "cache")  # restored
    with numba_cache_keyed_by([a, b]) as again:
        pass
    b.write_text("y = 3\n")  # an edit of either file moves the group to a new directory
    with numba_cache_keyed_by([a, b]) as edited:
        pass
    assert first == again != edited
    assert first.startswith(str(tmp_path / "cache"))


def test_a_keyed_block_inside_another_keeps_its_group_where_it_is_kept_alone(tmp_path, monkeypatch):
    # the vector fit's numba modules are keyed by their own sources whether they
    # are imported inside a kernel's build (keyed by more files) or alone
    import numba.core.config as numba_config

    from stmid.cache import keyed_cache_dir, numba_cache_keyed_by

    base = tmp_path / "cache"
    monkeypatch.setattr(numba_config, "CACHE_DIR", str(base))
    outer_src, inner_src = tmp_path / "outer.py", tmp_path / "inner.py"
    outer_src.write_text("a = 1\n")
    inner_src.write_text("b = 2\n")
    with numba_cache_keyed_by([inner_src]) as alone:
        pass
    with numba_cache_keyed_by([outer_src, inner_src]) as outer:
        with numba_cache_keyed_by([inner_src]) as nested:
            assert numba_config.CACHE_DIR == nested
        assert numba_config.CACHE_DIR == outer  # restored to the outer block's
    assert numba_config.CACHE_DIR == str(base)
    assert nested == alone == str(keyed_cache_dir([inner_src], str(base))) != outer
