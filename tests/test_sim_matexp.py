"""Matrix exponential (stmid.sim.matexp) against closed forms and scipy.linalg.expm."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stmid.sim.matexp import expm


@pytest.mark.parametrize("t", [1e-6, 0.3, 2.0, 40.0])  # 40: scaled by 2^-s and squared back
def test_rotation_generator_gives_cos_and_sin(t):
    w = 3.0
    got = expm(np.array([[0.0, w], [-w, 0.0]]) * t)
    c, s = math.cos(w * t), math.sin(w * t)
    np.testing.assert_allclose(got, [[c, s], [-s, c]], rtol=0, atol=1e-13 * max(1.0, w * t))


def test_diagonal_and_damped_mode():
    d = np.array([-50.0, -0.1, 0.0, 3.0])
    np.testing.assert_allclose(expm(np.diag(d)), np.diag(np.exp(d)), rtol=1e-14, atol=1e-300)
    # damped oscillator [[s, w], [-w, s]]: exp(s t) times a rotation
    s, w = -2.0, 7.0
    c, sn = math.cos(w), math.sin(w)
    np.testing.assert_allclose(expm(np.array([[s, w], [-w, s]])), math.exp(s) * np.array([[c, sn], [-sn, c]]),
                               rtol=1e-13, atol=1e-16)


def test_nilpotent_block_is_a_finite_series():
    n = np.diag([1.0, 2.0, 3.0], k=1)  # N^4 = 0
    truth = np.eye(4) + n + n @ n / 2 + n @ n @ n / 6
    np.testing.assert_allclose(expm(n), truth, rtol=1e-15, atol=1e-15)


def test_random_matrices_match_scipy():
    from scipy.linalg import expm as scipy_expm

    rng = np.random.default_rng(11)
    for size, scale in ((1, 1.0), (3, 0.5), (7, 4.0), (12, 30.0)):
        a = rng.standard_normal((size, size)) * scale / math.sqrt(size)
        ref = scipy_expm(a)
        np.testing.assert_allclose(expm(a), ref, rtol=0, atol=1e-13 * np.max(np.abs(ref)))


def test_bad_shapes_and_values():
    with pytest.raises(ValueError, match="square"):
        expm(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="finite"):
        expm(np.array([[np.inf]]))
    assert expm(np.zeros((0, 0))).shape == (0, 0)
