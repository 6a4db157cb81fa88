"""PI map curves against independent truth (SPEC §5, seed §3.4).

Truths used here, none of which calls the closed forms of stmid.pimap.curves:

* brute force: bisection on ki with direct evaluation of
  ``G_img = C K / (1 + K G)`` on a 20 000-point grid (ringing, bandwidth) and
  the Nyquist winding number of ``1 + K G`` on the same grid (stability);
* exact 1/|C| scaling of every curve for fixed dynamics;
* python-control's stability_margins on a delay-free low-order model;
* a first-order plant with delay, whose gain margin is a scalar root.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from stmid import ResonantModel
from stmid.errors import InputError
from stmid.pimap import ControllerShape, PIMap, SparseGridWarning, pi_map, wc_grid
from stmid.reference import lyding, omicron, pyadkin

TWO_PI = 2 * math.pi
N_TRUTH = 20_000
RTOL = 1e-3
BW_HZ = 200.0


# --------------------------------------------------------------- brute force
def truth_grid(model: ResonantModel, *, f_min=0.01, f_max=1e6) -> np.ndarray:
    """20 000 points: 2 000 log-spaced plus uniform windows of f (1 +- 15 zeta)
    (at most +-30 %) around every complex pair, built here independently of
    stmid.pimap.model_grid (about 120 points per half-power bandwidth)."""
    pairs = list(model.pole_pairs) + list(model.zero_pairs)
    n_log = 2000 if pairs else N_TRUTH
    n_pair = (N_TRUTH - n_log) // len(pairs) if pairs else 0
    parts = [np.geomspace(f_min, f_max, n_log - 1), [BW_HZ]]
    for p in pairs:
        h = min(0.3, 15 * abs(p.damping))
        parts.append(np.linspace(p.hz * (1 - h), p.hz * (1 + h), n_pair))
    f = np.unique(np.concatenate(parts))
    k = 1
    while f.size < N_TRUTH:  # top up duplicates of overlapping windows
        extra = np.geomspace(f_min * (1 + 1e-4 * k), f_max / (1 + 1e-4 * k), N_TRUTH - f.size)
        f = np.unique(np.concatenate([f, extra]))
        k += 1
    return f


class Brute:
    """Direct evaluation of the loop on a fixed grid (G evaluated once)."""

    def __init__(self, model, f):
        self.f = f
        self.s = 1j * TWO_PI * f
        self.sign = float(np.sign(model.dc_gain))
        self.c = abs(model.dc_gain)
        self.g = self.sign * model.evaluate_s(self.s)

    def g_img(self, ki, wc, sel=slice(None)):
        k = ki * (1 / self.s[sel] + 1 / wc)
        return self.c * k / (1 + k * self.g[sel])

    def ring(self, wc, gamma):
        return first_true(lambda k: np.max(np.abs(self.g_img(k, wc))) > gamma)

    def bw(self, wc, f_bw):
        sel = self.f <= f_bw
        assert np.any(self.f == f_bw)
        return first_true(lambda k: np.all(np.abs(self.g_img(k, wc, sel)) >= 1 / math.sqrt(2)))

    def unstable(self, ki, wc):
        """Winding of 1 + L over the grid: the stable total arg change is in
        (0, pi/2); each unstable closed-loop pole pair subtracts 2 pi."""
        ang = np.unwrap(np.angle(1 + ki * (1 / self.s + 1 / wc) * self.g))
        return (ang[-1] - ang[0]) < -math.pi / 2

    def stab(self, wc):
        return first_true(lambda k: self.unstable(k, wc))


def first_true(pred, lo=1e-4, hi=1e4, n=160, iters=50):
    """Smallest ki on a log scan where pred turns True, refined by bisection."""
    prev = None
    for k in np.geomspace(lo, hi, n):
        if pred(k):
            if prev is None:
                return k
            a, b = prev, k
            for _ in range(iters):
                m = math.sqrt(a * b)
                a, b = (a, m) if pred(m) else (m, b)
            return math.sqrt(a * b)
        prev = k
    return math.nan


WC_CHECK = np.array([3e2, 3e3, 1e4, 3e4, 2e5, 1e6])


@pytest.fixture(scope="module")
def cases():
    return {
        "pyadkin53": pyadkin().with_dc_gain_db(53.1),
        "pyadkin59": pyadkin().with_dc_gain_db(59.1),
        "lyding": lyding(),
    }


@pytest.mark.parametrize("name", ["pyadkin53", "pyadkin59", "lyding"])
def test_curves_match_brute_force(cases, name):
    """Model on its automatic grid vs brute force on an independent 20 000-point
    grid, rtol 1e-3; the model sampled on that same grid as an FRD agrees to
    rtol 1e-7 for ringing and bandwidth (exact to the grid) and 1e-3 for
    stability (log-polar vs the winding number's chord interpolation)."""
    model = cases[name]
    f = truth_grid(model)
    assert f.size == N_TRUTH
    m_auto = pi_map(model, wc_rad_s=WC_CHECK).maps[0]
    # The same grid as measured data: exact to the grid (no off-grid refinement).
    m_grid = pi_map(model.response(f), wc_rad_s=WC_CHECK, frd_dc_gain=model.dc_gain).maps[0]
    gamma = 10 ** (5 / 20)
    brute = Brute(model, f)
    for i, wc in enumerate(WC_CHECK):
        ring = brute.ring(wc, gamma)
        bw = brute.bw(wc, BW_HZ)
        stab = brute.stab(wc)
        assert m_auto.ki_ringing[i] == pytest.approx(ring, rel=RTOL), (name, wc, "ring")
        assert m_auto.ki_bandwidth[i] == pytest.approx(bw, rel=RTOL), (name, wc, "bw")
        assert m_auto.ki_stability[i] == pytest.approx(stab, rel=RTOL), (name, wc, "stab")
        assert m_auto.ki_conventional[i] == pytest.approx(0.5 * ring, rel=RTOL)
        assert m_grid.ki_ringing[i] == pytest.approx(ring, rel=1e-7)
        assert m_grid.ki_bandwidth[i] == pytest.approx(bw, rel=1e-7)
        assert m_grid.ki_stability[i] == pytest.approx(stab, rel=RTOL)


def test_frd_path_matches_brute_force(cases):
    """A measured FRD (the model sampled on the 20 000 grid) gives the same curves."""
    model = cases["pyadkin53"]
    f = truth_grid(model)
    frd = model.response(f)
    m = pi_map(frd, wc_rad_s=WC_CHECK).maps[0]
    gamma = 10 ** (5 / 20)
    brute = Brute(model, f)
    for i, wc in enumerate(WC_CHECK):
        assert m.ki_ringing[i] == pytest.approx(brute.ring(wc, gamma), rel=1e-6)
        assert m.ki_stability[i] == pytest.approx(brute.stab(wc), rel=RTOL)


def test_one_over_c_scaling():
    """Curves scale exactly as 1/|C| for fixed dynamics (closed-form truth)."""
    base = pyadkin()
    wc = wc_grid(1e3, 1e6, 31)
    lo = pi_map(base.with_dc_gain_db(48.0), wc_rad_s=wc).maps[0]
    hi = pi_map(base.with_dc_gain_db(60.0), wc_rad_s=wc).maps[0]
    ratio = 10 ** (12 / 20)
    for key in ("ki_stability", "ki_ringing", "ki_bandwidth", "ki_conventional"):
        np.testing.assert_allclose(getattr(lo, key), ratio * getattr(hi, key), rtol=1e-9, err_msg=key)


def test_fig_3_9_shrinkage():
    """Fig. 3.9: 6 dB more DC gain shrinks the admissible region, and gains
    admissible at 53.1 dB ring or go unstable at 59.1 dB."""
    wc = wc_grid(1e3, 1e6, 61)
    pm = pi_map(pyadkin(), wc_rad_s=wc, dc_gain_db=[53.1, 59.1])
    a53, a59 = pm.region_area(0), pm.region_area(1)
    assert a53 > 0
    assert a59 < a53
    # With all curves scaling as 1/C the linear-ki area scales by 10^(-6/20) exactly.
    assert a59 == pytest.approx(a53 * 10 ** (-6 / 20), rel=1e-9)
    k = 20  # wc = 1e4 rad/s
    assert wc[k] == pytest.approx(1e4, rel=1e-12)
    ki = 0.9 * pm.upper(0)[k]
    assert pm.admissible(ki, wc[k], index=0)
    assert not pm.admissible(ki, wc[k], index=1)
    assert not pm.admissible(ki, wc[k])  # robust over both


def test_stability_vs_python_control():
    """Delay-free third-order loop: python-control's gain margin is exact."""
    control = pytest.importorskip("control")
    model = ResonantModel(300.0, 0.0, (800.0,), (), ((3000.0, 0.3),), ())
    wc_list = np.array([1e3, 1e4, 1e5])
    m = pi_map(model, wc_rad_s=wc_list).maps[0]
    g = model.to_control()
    s = control.tf("s")
    for i, wc in enumerate(wc_list):
        gm, _, _, _ = control.stability_margins((1 / s + 1 / wc) * g)[:4]
        assert m.ki_stability[i] == pytest.approx(gm, rel=1e-7)


def test_first_order_with_delay_closed_form():
    """G = C e^{-sT}/(1 + s/p): crossing solves -atan(wc/w) - wT - atan(w/p) = -pi."""
    c, t, p_hz = 400.0, 50e-6, 2000.0
    model = ResonantModel(c, t, (p_hz,))
    p = TWO_PI * p_hz
    wc_list = np.array([5e2, 5e3, 5e4, 5e5])
    m = pi_map(model, wc_rad_s=wc_list).maps[0]
    for i, wc in enumerate(wc_list):
        w = brentq(lambda w: math.atan(wc / w) + w * t + math.atan(w / p) - math.pi, 1.0, math.pi / t)
        glp = math.hypot(1 / w, 1 / wc) * c / math.hypot(1.0, w / p)
        assert m.ki_stability[i] == pytest.approx(1 / glp, rel=1e-9)
        assert m.f_crossing_hz[i] == pytest.approx(w / TWO_PI, rel=1e-9)


def test_negative_dc_gain_absorbed():
    """Omicron (C < 0): the map equals that of -G with the sign reported."""
    om = omicron()
    flipped = ResonantModel(-om.dc_gain, om.delay_s, om.real_poles_hz, om.real_zeros_hz, om.pole_pairs, om.zero_pairs)
    wc = wc_grid(1e3, 1e5, 9)
    a = pi_map(om, wc_rad_s=wc).maps[0]
    b = pi_map(flipped, wc_rad_s=wc).maps[0]
    assert a.sign_absorbed == -1 and b.sign_absorbed == 1
    np.testing.assert_allclose(a.ki_stability, b.ki_stability, rtol=1e-12)
    np.testing.assert_allclose(a.ki_ringing, b.ki_ringing, rtol=1e-12)
    # And against brute force (ringing) for the signed plant.
    brute = Brute(om, truth_grid(om, f_max=1e5))
    for i in (0, 4, 8):
        assert a.ki_ringing[i] == pytest.approx(brute.ring(wc[i], 10 ** 0.25), rel=RTOL)


def sampled_loop_brute(model, wc, fs):
    """``(s, kz, g)`` on a dense grid to just below Nyquist: python-control's
    discrete PI ``ts z/(z-1) + 1/wc`` (backward Euler) on the unit circle times
    the zero-order hold, and the plant -- the sampled loop per ki is ``ki kz g``."""
    control = pytest.importorskip("control")
    ts = 1 / fs
    f = np.geomspace(1.0, 0.4999 * fs, N_TRUTH)
    s = 1j * TWO_PI * f
    hold = (1 - np.exp(-s * ts)) / (s * ts)
    kd = control.tf([ts, 0], [1, -1], ts) + control.tf([1 / wc], [1], ts)
    return s, kd(np.exp(s * ts)) * hold, model.evaluate_s(s)


def sampled_ki_stability_brute(model, wc, fs):
    """The sampled loop's gain margin: its -180 deg crossings located by sign
    changes of Im L on the grid with Re L < 0 (chord interpolation), the smallest
    ``-1 / Re L`` there."""
    _, kz, g = sampled_loop_brute(model, wc, fs)
    lu = kz * g
    j = np.nonzero((np.sign(lu.imag[:-1]) != np.sign(lu.imag[1:])) & (lu.real[:-1] < 0))[0]
    t = lu.imag[j] / (lu.imag[j] - lu.imag[j + 1])
    x = lu.real[j] + t * (lu.real[j + 1] - lu.real[j])
    return float(np.min(-1 / x))


def test_sampled_matches_discrete_pi_brute_force():
    """Sampled analysis: ringing and stability ki vs brute force with python-control's
    discrete PI (backward Euler) evaluated on the unit circle, times the hold."""
    fs = 50_000.0
    model = pyadkin().with_dc_gain_db(53.1)
    wc_list = np.array([3e3, 3e4])
    m = pi_map(model, wc_rad_s=wc_list, controller=ControllerShape.make(analysis="sampled", fs_hz=fs)).maps[0]
    for i, wc in enumerate(wc_list):
        _, kz, g = sampled_loop_brute(model, wc, fs)

        def rings(ki):
            gi = model.dc_gain * ki * kz / (1 + ki * kz * g)
            return np.max(np.abs(gi)) > 10 ** 0.25

        assert m.ki_ringing[i] == pytest.approx(first_true(rings), rel=2e-3)
        assert m.ki_stability[i] == pytest.approx(sampled_ki_stability_brute(model, wc, fs), rel=1e-4)
    # Nearly continuous at a very high fs.
    fast = pi_map(model, wc_rad_s=wc_list, controller=ControllerShape.make(analysis="sampled", fs_hz=5e7)).maps[0]
    cont = pi_map(model, wc_rad_s=wc_list).maps[0]
    np.testing.assert_allclose(fast.ki_stability, cont.ki_stability, rtol=2e-3)
    np.testing.assert_allclose(fast.ki_ringing, cont.ki_ringing, rtol=2e-3)


def test_missing_values_are_nan_and_null():
    """Values that do not exist are NaN (null in JSON), confirmed by brute force."""
    # A delay-free first-order plant never reaches -180 deg: no ki_stability.
    model = ResonantModel(100.0, 0.0, (500.0,))
    pm = pi_map(model, wc_rad_s=wc_grid(1e3, 1e5, 5))
    assert np.all(np.isnan(pm.maps[0].ki_stability))
    assert pm.to_dict()["maps"][0]["ki_stability"] == [None] * 5
    # A 100 Hz resonance 34 dB above DC: G_img cannot stay above -3 dB up to 200 Hz.
    res = ResonantModel(300.0, 20e-6, (), (), ((100.0, 0.01),), ())
    wc = np.array([1e3, 1e4, 1e5])
    m = pi_map(res, wc_rad_s=wc).maps[0]
    assert np.all(np.isnan(m.ki_bandwidth))
    f = np.unique(np.concatenate([np.geomspace(0.01, 1e6, 19_999), [BW_HZ]]))
    brute = Brute(res, f)
    for k in wc:
        assert math.isnan(brute.bw(k, BW_HZ))
    assert pi_map(res, wc_rad_s=wc).to_dict()["maps"][0]["ki_bandwidth"] == [None] * 3


def test_json_contract_roundtrip(tmp_path):
    pm = pi_map(pyadkin(), wc_rad_s=wc_grid(1e3, 1e6, 7), dc_gain_db=[53.1, 59.1])
    d = pm.to_dict()
    for key in ("stmid_pimap", "bandwidth_hz", "ringing_db", "wc_rad_s", "maps"):
        assert key in d
    assert d["stmid_pimap"] == 1
    assert set(d["maps"][0]) >= {"dc_gain_db", "ki_stability", "ki_bandwidth", "ki_ringing", "ki_conventional"}
    import json

    back = PIMap.from_dict(json.loads(json.dumps(d, allow_nan=False)))
    for a, b in zip(pm.maps, back.maps):
        np.testing.assert_array_equal(a.ki_stability, b.ki_stability)
        np.testing.assert_array_equal(a.ki_ringing, b.ki_ringing)
    assert back.wc_rad_s.tolist() == pm.wc_rad_s.tolist()
    with pytest.raises(InputError, match="stmid_pimap"):
        PIMap.from_dict({"maps": []})


def test_bad_input():
    model = pyadkin()
    with pytest.raises(InputError, match="inverted"):
        wc_grid(1e5, 1e3, 10)
    with pytest.raises(InputError, match="strictly increasing"):
        pi_map(model, wc_rad_s=[1e4, 1e3])
    with pytest.raises(InputError, match="ringing_db"):
        pi_map(model, ringing_db=0.0)
    with pytest.raises(InputError, match="bandwidth_hz"):
        pi_map(model, bandwidth_hz=-1.0)
    with pytest.raises(InputError, match="Nyquist"):
        pi_map(model, controller=ControllerShape.make(analysis="sampled", fs_hz=300.0))
    frd = model.response(np.geomspace(10, 150, 50))
    with pytest.raises(InputError, match="data range"):
        pi_map(frd)
    unstable = ResonantModel(100.0, 0.0, (-500.0,))
    with pytest.raises(InputError, match="unstable for every small ki"):
        pi_map(unstable)
    unstable_pair = ResonantModel(100.0, pole_pairs=((8000.0, -0.01),))
    with pytest.raises(InputError, match="right-half-plane pole\\(s\\) at 8000 Hz"):
        pi_map(unstable_pair)
    # an integrator in G: its -90 deg were left out of the phase and ki_stability
    # came out 1e4 times too high (pyadkin, integrators=1: unstable from ki = 0.015)
    with pytest.raises(InputError, match="1 integrator\\(s\\): the PI maps of SPEC §5 are for a plant with a finite"):
        pi_map(replace(model, integrators=1))


def test_sparse_frd_warns_with_frequency():
    """An FRD that steps over the crossing in large phase steps warns, naming it."""
    model = pyadkin().with_dc_gain_db(53.1)
    frd = model.response(np.geomspace(20, 40_000, 60))
    with pytest.warns(SparseGridWarning) as rec:
        m = pi_map(frd, wc_rad_s=[1e4]).maps[0]
    msgs = [str(w.message) for w in rec]
    assert any("crossing near 1.346e+04 Hz" in t for t in msgs)
    # and the resonances the grid steps over: the warned intervals hold the model's 8.25 kHz and
    # 12.2 kHz pole pairs (the 9.11 kHz one sits between its two zero pairs, which keep the phase)
    feature = [t for t in msgs if "phase turns by more than 45 deg" in t]
    assert len(feature) == 1
    for pair in (model.pole_pairs[0], model.pole_pairs[2]):
        assert any(lo < pair.hz < hi for lo, hi in _warned_intervals_hz(feature[0]))
    assert all(w.filename == __file__ for w in rec)  # stacklevel points at the caller
    # one crossing per wc row, a hair apart: each printed frequency once, in order (a
    # sampled map of a measured G1 listed "1.244e+04 Hz, 1.244e+04 Hz, 1.245e+04 Hz, ...")
    from stmid.pimap.stability import warn_unresolved

    with pytest.warns(SparseGridWarning, match=r"crossing near 1\.244e\+04 Hz, 1\.245e\+04 Hz \(phase step"):
        warn_unresolved("G1", np.array([12451.0, 12440.1, 12440.3, 12449.9]), stacklevel=1)
    # The true crossing (model) is at 13.21 kHz; the sparse data interpolate it elsewhere. By
    # hand: the loop (1/s + 1/wc) G sign(C) on the 60 points, its unwrapped phase and ln|L|
    # linear in log f between the two points around each -180 deg (mod 360) crossing; the
    # smallest 1/|L| there is ki_stab, at 13.46 kHz
    f, wc = frd.f_hz, 1e4
    s = 2j * np.pi * f
    loop = np.sign(model.dc_gain) * (1 / s + 1 / wc) * frd.h
    phase, ln_mag = np.unwrap(np.angle(loop)), np.log(np.abs(loop))
    turns = np.floor((phase + np.pi) / (2 * np.pi))
    crossings = []
    for k in np.flatnonzero(np.diff(turns)):
        t = (2 * np.pi * max(turns[k], turns[k + 1]) - np.pi - phase[k]) / (phase[k + 1] - phase[k])
        f_x = np.exp(np.log(f[k]) + t * (np.log(f[k + 1]) - np.log(f[k])))
        crossings.append((np.exp(-(ln_mag[k] + t * (ln_mag[k + 1] - ln_mag[k]))), f_x))
    ki_stab, f_x = min(crossings)
    assert m.ki_stability[0] == pytest.approx(ki_stab, rel=1e-9)
    assert m.f_crossing_hz[0] == pytest.approx(f_x, rel=1e-9)
    assert f_x == pytest.approx(13460, rel=1e-3)


def _warned_intervals_hz(message):
    """The ``f1-f2 Hz`` intervals a sparse-grid warning names."""
    import re

    return [(float(a), float(b)) for a, b in re.findall(r"([0-9.e+]+)-([0-9.e+]+) Hz", message)]


def test_admissible_semantics():
    pm = pi_map(pyadkin().with_dc_gain_db(53.1), wc_rad_s=wc_grid(1e3, 1e6, 31))
    c = pm.maps[0]
    k = 15
    wc = pm.wc_rad_s[k]
    lo, up = c.ki_bandwidth[k], min(c.ki_stability[k], c.ki_ringing[k])
    assert lo < up
    assert pm.admissible(math.sqrt(lo * up), wc)
    assert not pm.admissible(0.99 * lo, wc)
    assert not pm.admissible(1.01 * up, wc)
    assert not pm.admissible(math.sqrt(lo * up), 10.0)  # outside the wc grid
    # Between grid points: log-log interpolation of the curves.
    wc_mid = math.sqrt(pm.wc_rad_s[k] * pm.wc_rad_s[k + 1])
    up_mid = math.sqrt(pm.upper()[k] * pm.upper()[k + 1])
    assert pm.admissible(0.999 * up_mid, wc_mid) and not pm.admissible(1.001 * up_mid, wc_mid)


@pytest.mark.parametrize("model", [lyding(), pyadkin().with_dc_gain_db(59.1)], ids=["lyding", "pyadkin59"])
def test_model_curves_are_exact_off_grid(model):
    """With a model, crossings and peaks are refined off the grid: at
    (ki_stab, f_crossing) the loop passes through -1 (|1 + L| ~ 0), and at
    (ki_ring, f_peak) |G_img| equals the threshold while no frequency of the
    independent 20 000-point grid exceeds it."""
    wc = np.array([1e3, 1e4, 1e5])
    m = pi_map(model, wc_rad_s=wc).maps[0]
    f = truth_grid(model)
    brute = Brute(model, f)
    gamma = 10 ** 0.25
    for i, k in enumerate(wc):
        s = 1j * TWO_PI * m.f_crossing_hz[i]
        lp = np.sign(model.dc_gain) * m.ki_stability[i] * (1 / s + 1 / k) * model.evaluate_s(s)
        assert abs(1 + lp) < 1e-9
        sp = np.array([1j * TWO_PI * m.f_peak_hz[i]])
        kk = m.ki_ringing[i] * (1 / sp + 1 / k)
        peak = abs(model.dc_gain * kk / (1 + np.sign(model.dc_gain) * kk * model.evaluate_s(sp)))[0]
        assert peak == pytest.approx(gamma, rel=1e-9)
        assert np.max(np.abs(brute.g_img(m.ki_ringing[i], k))) <= gamma * (1 + 1e-9)


def test_controller_shapes_closed_forms():
    """Notch: unit gain at DC and far above, depth_db attenuation at its centre;
    Tustin digital PI equals python-control's tustin-discretised PI on the unit circle."""
    control = pytest.importorskip("control")
    from stmid.pimap import ControllerShape, Notch

    n = Notch(8250.0, damping=0.1, depth_db=20.0)
    w = TWO_PI * np.array([1e-3, 8250.0, 1e8])
    h, ph = n.response(w)
    np.testing.assert_allclose(np.abs(h), [1.0, 0.1, 1.0], rtol=1e-6)
    np.testing.assert_allclose(ph, np.angle(h), atol=1e-12)
    fs, wc = 50_000.0, 2e4
    f = np.geomspace(10.0, 0.49 * fs, 50)
    wgrid = TWO_PI * f
    for method, name in (("tustin", "tustin"), ("backward_euler", "backward_diff")):
        shape = ControllerShape("sampled", fs, method)
        p, php = shape.response(wgrid, wc)
        kd = control.c2d(control.tf([1.0, wc], [wc, 0.0]), 1 / fs, method=name)
        zoh = np.sinc(f / fs) * np.exp(-1j * wgrid / (2 * fs))
        ref = kd(np.exp(1j * wgrid / fs)) * zoh
        np.testing.assert_allclose(p, ref, rtol=1e-9)
        np.testing.assert_allclose(np.exp(1j * php), ref / np.abs(ref), atol=1e-9)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(
    cp=st.floats(1e-3, 1e3),
    re=st.floats(-1e3, 1e3),
    im=st.floats(-1e3, 1e3),
    gamma=st.floats(0.2, 10.0),
)
@example(cp=1.0, re=5e-324, im=1.0, gamma=1.0)  # A = 0 with a subnormal B: no overflow warning
def test_threshold_sets_against_direct_evaluation(cp, re, im, gamma):
    """The per-frequency set {ki > 0 : |C ki P| > gamma |1 + ki G_lp|} from the
    quadratic equals the set found by evaluating the inequality directly."""
    from stmid.pimap.curves import threshold_sets

    glp = complex(re, im)
    lo, hi = threshold_sets(np.array([cp * cp]), np.array([glp]), gamma)
    lo, hi = float(lo[0]), float(hi[0])
    ks = np.geomspace(1e-6, 1e6, 2001)
    inside = ks * cp > gamma * np.abs(1 + ks * glp)
    claimed = (ks > lo) & (ks < hi)
    # Points within 1e-7 (relative) of an end can go either way in floating point.
    near = np.isclose(ks, lo, rtol=1e-7) | np.isclose(ks, hi, rtol=1e-7)
    assert np.array_equal(inside[~near], claimed[~near])


def test_frd_low_frequency_phase_warns_and_override_silences():
    """An FRD starting where the phase has already turned 60 deg: its DC gain
    is not its first point; the user is warned and can pass it."""
    model = ResonantModel(300.0, 0.0, (5.0,), (), ((3000.0, 0.2),))
    f = np.geomspace(8.66, 5e4, 2000)  # atan(8.66/5) = 60 deg at the first point
    frd = model.response(f)
    with pytest.warns(UserWarning, match="60 deg from the real axis") as rec:
        pi_map(frd, wc_rad_s=[1e3, 1e4])
    assert rec[0].filename == __file__
    a = pi_map(frd, wc_rad_s=[1e3, 1e4], frd_dc_gain=300.0).maps[0]
    b = pi_map(model, wc_rad_s=[1e3, 1e4]).maps[0]
    # (Ringing differs: this plant's G_img peaks near 5 Hz, below the data.)
    np.testing.assert_allclose(a.ki_stability, b.ki_stability, rtol=1e-4)
    np.testing.assert_allclose(a.ki_bandwidth, b.ki_bandwidth, rtol=1e-6)


def test_resonance_between_points_warns_and_the_map_is_optimistic():
    # Lyding on 300 log-spaced points (5 Hz-40 kHz): its damping-0.001 pairs fall between points,
    # the phase jumps there, and ki_stability from these data is 1.49x the model's (measured):
    # unsafe. Only this warning tells (no -180 deg crossing is stepped over here).
    from stmid.pimap.plant import model_grid

    model = lyding()
    truth = pi_map(model, wc_rad_s=[1e4]).maps[0]
    coarse = model.response(np.geomspace(5.0, 40_000.0, 300))
    with pytest.warns(SparseGridWarning) as rec:
        m = pi_map(coarse, wc_rad_s=[1e4]).maps[0]
    msgs = [str(w.message) for w in rec]
    assert len(msgs) == 1 and "phase turns by more than 45 deg" in msgs[0] and "may be higher than measured" in msgs[0]
    assert m.ki_stability[0] / truth.ki_stability[0] > 1.3
    # the model's own dense grid, also with 1 % noise and its variance: resolved, no warning, exact map
    f = model_grid(model)
    dense = model.response(f)
    rng = np.random.default_rng(3)
    var = (0.01 * np.abs(dense.h)) ** 2
    noisy = dense.with_(h=dense.h + np.sqrt(var / 2) * (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size)),
                        variance=var)
    exact = pi_map(dense, wc_rad_s=[1e4]).maps[0]  # warnings are errors in the suite: none may come
    pi_map(noisy, wc_rad_s=[1e4])
    assert exact.ki_stability[0] == pytest.approx(truth.ki_stability[0], rel=1e-4)


def test_measured_frd_ending_before_the_crossing_gives_an_unknown_limit_not_none():
    # Pyadkin measured only to 2 kHz: the -180 deg crossing that sets
    # ki_stability lies above the band (the model's map has a finite limit
    # there), so the measured map must not call the region unbounded.
    import json

    wc = wc_grid(1e3, 1e5, 5)
    model_map = pi_map(pyadkin(), wc_rad_s=wc, bandwidth_hz=50.0).maps[0]
    assert np.all(np.isfinite(model_map.ki_stability))
    measured = pyadkin().response(np.geomspace(1.0, 2000.0, 400))
    with pytest.warns(SparseGridWarning, match="ki_stability cannot be determined within the measured band"):
        pm = pi_map(measured, wc_rad_s=wc, bandwidth_hz=50.0)
    m = pm.maps[0]
    unknown = m.stability_unknown
    # unknown exactly where the model's limiting crossing lies above the
    # measured band; where it lies inside, the measured limit is the model's
    above = model_map.f_crossing_hz > 2000.0
    assert above.any() and not above.all()
    np.testing.assert_array_equal(unknown, above)
    np.testing.assert_allclose(m.ki_stability[~above], model_map.ki_stability[~above], rtol=1e-3)
    assert np.all(np.isnan(m.ki_stability[unknown])) and np.all(np.isnan(m.upper[unknown]))
    # nothing admissible there, not even far below the model's true limit
    ki = 0.01 * model_map.ki_stability
    assert not pm.admissible(ki[above], wc[above]).any()
    # the flag survives JSON
    d = json.loads(json.dumps(pm.to_dict(), allow_nan=False))
    assert d["maps"][0]["ki_stability_unknown"] == above.tolist()
    np.testing.assert_array_equal(PIMap.from_dict(d).maps[0].stability_unknown, unknown)
    # a model without a crossing still sets no limit (the case above)
    first_order = pi_map(ResonantModel(100.0, 0.0, (500.0,)), wc_rad_s=wc)
    fo = first_order.maps[0]
    assert fo.stability_unknown is None and np.all(np.isnan(fo.ki_stability))
    np.testing.assert_array_equal(fo.upper, fo.ki_ringing)  # only ringing limits it


def test_best_is_the_largest_admissible_ki_on_the_grid():
    # against a plain loop over the grid points of the robust region
    wc = wc_grid(1e3, 1e6, 13)
    pm = pi_map(pyadkin(), wc_rad_s=wc, dc_gain_db=[53.1, 59.1])
    up, lo = pm.upper(), pm.lower()
    best_k, best_ki = None, -np.inf
    for k in range(wc.size):
        if np.isfinite(lo[k]) and lo[k] < up[k] and np.isfinite(up[k]) and up[k] > best_ki:
            best_k, best_ki = k, up[k]
    b = pm.best()
    assert b is not None and b.ki == best_ki and b.wc_rad_s == wc[best_k] and b.ki_bandwidth == lo[best_k]
    ok = [k for k in range(wc.size) if np.isfinite(lo[k]) and lo[k] < up[k]]
    assert (b.wc_min_rad_s, b.wc_max_rad_s) == (wc[ok[0]], wc[ok[-1]])
    # per map, the map's own limit is at least the robust one
    assert pm.best(0).ki >= b.ki and pm.best(1).ki >= b.ki
