"""The pruned PI-map search gives the values of the exhaustive one.

stmid locates only the -180 deg crossings whose bound on ``|G_lp|`` can set
``ki_stab`` (stmid.pimap.bounds) and stops its searches at a tolerance. The
truths here search exhaustively on stmid's own analysis grid, with other
algorithms: every crossing bracket is solved with scipy's ``brentq`` on the
exact phase (``ki_stab = min 1/|G_lp|``), and every local minimum of the
per-point ringing threshold that could be the smallest is polished with
scipy's bounded Brent minimiser, or by bisection to the frequency where the
threshold set ends when the minimum is there (the threshold jumps to inf). Values must agree to 1e-9 (relative).
The bounds themselves (on |G|, and on the ringing threshold that decides
which peaks are searched) are checked against dense sampling.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from stmid.model import ResonantModel
from stmid.pimap import model_grid, pi_map, plant_grid
from stmid.pimap.bounds import model_magnitude_bounds
from stmid.pimap.plant import model_phase_rad
from stmid.reference import lyding, omicron, pyadkin

TWO_PI = 2 * math.pi
BW_HZ = 200.0
GAMMA = 10 ** (5 / 20)
WC_RAD_S = np.array([3e2, 4e3, 3e4, 6e5])
RTOL = 1e-9


def _grid_w(model: ResonantModel) -> np.ndarray:
    """The grid pi_map analyses (automatic model grid plus the bandwidth point), rad/s."""
    g = plant_grid(model, extra_hz=(BW_HZ, WC_RAD_S[0] / TWO_PI, WC_RAD_S[-1] / TWO_PI)).with_point(BW_HZ)
    return g.w_rad_s


def _loop(model: ResonantModel, w, wc):
    """``G_lp = P G`` with the sign of C absorbed, and its continuous phase."""
    sign = 1.0 if model.dc_gain > 0 else -1.0
    p = 1.0 / (1j * w) + 1.0 / wc
    return sign * model.evaluate_s(1j * w) * p, model_phase_rad(model, w) + np.angle(p)


def exhaustive_ki_stab(model: ResonantModel, w: np.ndarray, wc: float) -> float:
    """min 1/|G_lp| over every -180 deg (mod 360) crossing, each solved by brentq."""
    _, ph = _loop(model, w, wc)
    n = np.floor((ph + np.pi) / TWO_PI)
    best = math.inf
    for k in np.flatnonzero(np.diff(n)):
        target = TWO_PI * max(n[k], n[k + 1]) - np.pi

        def f(lw, target=target):
            return float(_loop(model, np.array([math.exp(lw)]), wc)[1][0] - target)

        lw = brentq(f, math.log(w[k]), math.log(w[k + 1]), xtol=1e-15, rtol=1e-15, maxiter=200)
        best = min(best, 1.0 / abs(_loop(model, np.array([math.exp(lw)]), wc)[0][0]))
    return best


def _ring_lower(model: ResonantModel, w, wc):
    """Smallest ki > 0 with |C K / (1 + K G)| > gamma at each w (inf if none), by
    the quadratic in ki written out directly."""
    glp, _ = _loop(model, w, wc)
    cp2 = model.dc_gain**2 * np.abs(1.0 / (1j * w) + 1.0 / wc) ** 2
    g2 = GAMMA**2
    a = cp2 - g2 * np.abs(glp) ** 2
    b = -2.0 * g2 * glp.real
    disc = b * b + 4.0 * a * g2
    out = np.full(w.shape, math.inf)
    with np.errstate(invalid="ignore", divide="ignore"):
        sq = np.sqrt(disc)
        # root (-b + sq) / (2a): the positive one when a > 0, the smaller positive
        # one when a < 0 < b; written as 2 gamma^2 / (b + sq) where b > 0 (no cancellation)
        root = np.where(b > 0, 2.0 * g2 / (b + sq), (-b + sq) / (2.0 * a))
    out = np.where(a > 0, root, out)
    out = np.where((a < 0) & (b > 0) & (disc >= 0), root, out)
    return out


def exhaustive_ki_ring(model: ResonantModel, w: np.ndarray, wc: float) -> float:
    """min over w of the ringing threshold: grid, then every grid local minimum
    within 1e-3 of the best (densely sampled first) polished by bounded Brent."""
    r = _ring_lower(model, w, wc)
    best = float(np.min(r))
    loc = np.flatnonzero((r[1:-1] <= r[:-2]) & (r[1:-1] <= r[2:]) & np.isfinite(r[1:-1])) + 1
    for k in loc:
        lw = np.linspace(math.log(w[k - 1]), math.log(w[k + 1]), 401)
        rs = _ring_lower(model, np.exp(lw), wc)
        j = int(np.argmin(rs))
        if rs[j] > best * (1 + 1e-3):
            continue
        best = min(best, float(rs[j]), _polish(lambda x: float(_ring_lower(model, np.array([math.exp(x)]), wc)[0]), lw, rs, j))
    return best


def _polish(fun, x, fx, j):
    """Minimum of ``fun`` near sample ``j`` by scipy's bounded Brent; where the
    threshold set ends next to it (``fun`` jumps to inf), the end is first
    found by bisection and Brent searches up to it."""
    for nb in (j - 1, j + 1):
        if 0 <= nb < x.size and not math.isfinite(fx[nb]):
            a, b = x[j], x[nb]  # fun(a) finite, fun(b) inf
            for _ in range(200):
                m = 0.5 * (a + b)
                if m in (a, b):
                    break
                a, b = (m, b) if math.isfinite(fun(m)) else (a, m)
            # near the end the threshold has a square-root term, so the minimum
            # may sit just inside it: minimise between the far sample and the end
            far = x[j - 1] if nb == j + 1 else x[j + 1]
            return min(fun(a), _brent(fun, far, a))
    return _brent(fun, x[max(j - 1, 0)], x[min(j + 1, x.size - 1)])


def _brent(fun, a, b):
    """Bounded Brent on [a, b] in an offset variable: scipy's stopping test has a
    term sqrt(eps) |x|, so the search runs in x - a to resolve 1e-14."""
    lo, hi = sorted((a, b))
    res = minimize_scalar(lambda t: fun(lo + t), bounds=(0.0, hi - lo), method="bounded", options={"xatol": 1e-15})
    return float(res.fun)


@pytest.fixture(scope="module", params=[pyadkin, lyding, omicron], ids=lambda f: f.__name__)
def case(request):
    model = request.param()
    m = pi_map(model, wc_rad_s=WC_RAD_S, bandwidth_hz=BW_HZ, ringing_db=5.0).maps[0]
    return model, _grid_w(model), m


def test_ki_stab_equals_exhaustive_search(case):
    model, w, m = case
    want = [exhaustive_ki_stab(model, w, wc) for wc in WC_RAD_S]
    np.testing.assert_allclose(m.ki_stability, want, rtol=RTOL, atol=0)


def test_ki_ring_equals_exhaustive_search(case):
    model, w, m = case
    want = [exhaustive_ki_ring(model, w, wc) for wc in WC_RAD_S]
    np.testing.assert_allclose(m.ki_ringing, want, rtol=RTOL, atol=0)


@pytest.mark.parametrize("make", [pyadkin, lyding, omicron], ids=lambda f: f.__name__)
def test_magnitude_bounds_hold_on_dense_samples(make):
    model = make()
    rng = np.random.default_rng(7)
    f_lo = np.exp(rng.uniform(math.log(10.0), math.log(1e6), 300))
    f_hi = f_lo * np.exp(rng.uniform(0.0, 0.5, 300))
    # windows around every pair, where the modulus moves fastest
    for pair in model.pole_pairs + model.zero_pairs:
        f_lo = np.append(f_lo, pair.hz * np.array([0.97, 0.999, 1.0]))
        f_hi = np.append(f_hi, pair.hz * np.array([1.03, 1.001, 1.2]))
    lo, hi = model_magnitude_bounds(model, TWO_PI * f_lo, TWO_PI * f_hi)
    t = np.linspace(0.0, 1.0, 2001)
    for a, b, lo_k, hi_k in zip(f_lo, f_hi, lo, hi):
        mag = np.abs(model.evaluate_s(1j * TWO_PI * (a + t * (b - a))))
        assert lo_k <= mag.min() * (1 + 1e-12)
        assert mag.max() <= hi_k * (1 + 1e-12)
    # a point interval is exact
    lo, hi = model_magnitude_bounds(model, TWO_PI * f_lo, TWO_PI * f_lo)
    mag = np.abs(model.evaluate_s(1j * TWO_PI * f_lo))
    np.testing.assert_allclose(lo, mag, rtol=1e-12, atol=0)
    np.testing.assert_allclose(hi, mag, rtol=1e-12, atol=0)


@pytest.mark.parametrize("make", [pyadkin, lyding, omicron], ids=lambda f: f.__name__)
def test_ringing_bound_never_drops_a_peak_that_can_set_the_minimum(make):
    """A bracket is dropped from the peak search only when the ringing
    threshold (the quadratic written out directly) stays above the row's
    grid value everywhere in it, on 2001 samples per bracket; and the bound
    does drop brackets whose threshold is far above."""
    from stmid.pimap.controller import ControllerShape
    from stmid.pimap.curves import _peak_may_set_minimum

    model = make()
    g = plant_grid(model)
    shape = ControllerShape()
    rng = np.random.default_rng(11)
    n = 120
    f_lo = np.exp(rng.uniform(math.log(50.0), math.log(2e5), n))
    for pair in model.pole_pairs + model.zero_pairs:  # where the threshold dips
        f_lo = np.append(f_lo, pair.hz * np.array([0.98, 0.999, 1.0]))
    f_hi = f_lo * np.exp(rng.uniform(1e-4, 0.05, f_lo.size))
    wc = 10 ** rng.uniform(2.0, 6.0, f_lo.size)
    t = np.linspace(0.0, 1.0, 2001)
    dense_min = np.array([
        np.min(_ring_lower(model, TWO_PI * (a + t * (b - a)), k)) for a, b, k in zip(f_lo, f_hi, wc)
    ])
    ok = np.isfinite(dense_min)
    for factor in (1.0 + 1e-9, 2.0):  # the grid value is at or above the true minimum
        keep = _peak_may_set_minimum(g, shape, wc[ok], TWO_PI * f_lo[ok], TWO_PI * f_hi[ok], GAMMA, factor * dense_min[ok])
        assert keep.all()
    keep = _peak_may_set_minimum(g, shape, wc[ok], TWO_PI * f_lo[ok], TWO_PI * f_hi[ok], GAMMA, 0.3 * dense_min[ok])
    assert 0 < np.sum(~keep)  # a row minimum 3x lower rules such brackets out


@pytest.mark.parametrize("measured", [False, True], ids=["model", "frd"])
def test_curves_together_equal_curves_alone_in_any_chunking(measured, monkeypatch):
    """map_curves and the design compute P on the grid once for all curves
    (curves.map_rows); stability_curve / ringing_curve / bandwidth_curve, the
    library's single-curve functions, compute each curve on its own. Both, in
    one chunk or in chunks of 3 corner frequencies, give bitwise the same
    curves (so the exhaustive checks above hold for both)."""
    from stmid.pimap import curves, loopgrid
    from stmid.pimap.controller import ControllerShape

    model = lyding()
    plant = model.response(model_grid(model, f_min_hz=20.0, f_max_hz=3e5)) if measured else model
    g = plant_grid(plant, extra_hz=(BW_HZ,)).with_point(BW_HZ)
    shape = ControllerShape()
    wc = np.geomspace(1e2, 1e6, 8)
    gammas = (GAMMA, 10 ** (3 / 20))
    alone = (
        curves.stability_curve(g, shape, wc),
        [curves.ringing_curve(g, shape, wc, gm) for gm in gammas],
        curves.bandwidth_curve(g, shape, wc, BW_HZ),
    )
    one = curves.map_rows(g, shape, wc, gammas=gammas, bandwidth_hz=BW_HZ)
    monkeypatch.setattr(loopgrid, "CHUNK", 3 * g.f_hz.size)
    chunked = curves.map_rows(g, shape, wc, gammas=gammas, bandwidth_hz=BW_HZ)
    for st, rings, bw in (one, chunked):
        np.testing.assert_array_equal(st.ki, alone[0].ki)
        np.testing.assert_array_equal(st.f_crossing_hz, alone[0].f_crossing_hz)
        np.testing.assert_array_equal(st.unresolved_hz, alone[0].unresolved_hz)
        for r, r_alone in zip(rings, alone[1]):
            np.testing.assert_array_equal(r.ki, r_alone.ki)
            np.testing.assert_array_equal(r.f_peak_hz, r_alone.f_peak_hz)
        np.testing.assert_array_equal(bw, alone[2])
    assert np.isfinite(one[0].ki).sum() >= 6 and np.isfinite(one[2]).sum() >= 1  # curves that exist
    # without a bandwidth threshold (the design's start): the same curves, no third
    st, (ring,), bw = curves.map_rows(g, shape, wc, gammas=(GAMMA,))
    assert bw is None
    np.testing.assert_array_equal(st.ki, alone[0].ki)
    np.testing.assert_array_equal(ring.ki, alone[1][0].ki)
