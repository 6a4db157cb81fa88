"""Simulated raster scans: surfaces, images, and the seed's self-tuning demonstrations (Figs. 4.10-4.12)."""

import math

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.pimap import ControllerShape, ki_crit_vs_dc_gain
from stmid.reference import pyadkin
from stmid.sim.loop import StmLoop
from stmid.sim.scan import SERIES_COLUMNS, ScanSettings, ringing_ratio, run_scan
from stmid.sim.selftune import SelfTuning
from stmid.sim.surface import Surface, builtin_surface, read_surface

FS = 50_000.0
SIZE_NM = 20.0
#: Ringing threshold used here: rms current error over the patch at most 6 dB above the rest.
RINGING_THRESHOLD = 2.0


@pytest.fixture(scope="module")
def high_gain_loop():
    # PI gains near the stability margin: 0.9 x ki_stab at the surface's C (pimap,
    # sampled-data analysis); on the patch (C~ 50 % higher) 1.35 x that is beyond it.
    m = pyadkin()
    kc = ki_crit_vs_dc_gain(m, dc_gain_db=[20 * math.log10(m.dc_gain)], wc_rad_s=1e4,
                            controller=ControllerShape.make(analysis="sampled", fs_hz=FS))
    loop = StmLoop.from_model(m, ki=0.9 * float(kc.ki_stability[0]), fs_hz=FS)
    # the simulator's own linearisation agrees: stable on the surface, unstable on the patch
    from stmid.sim.junction import Junction

    assert np.max(np.abs(loop.closed_loop_poles())) < 1.0
    on_patch = StmLoop.from_model(m, ki=loop.pi.ki, fs_hz=FS, junction=Junction(phi_ev=9.0))
    assert np.max(np.abs(on_patch.closed_loop_poles())) > 1.0
    return loop


@pytest.fixture(scope="module")
def litho_scans(high_gain_loop):
    surf = builtin_surface("litho-lines", size_nm=SIZE_NM)
    out = {}
    for on in (False, True):
        st = ScanSettings(pixels=64, lines=4, tuning=SelfTuning(enabled=on))
        out[on] = run_scan(high_gain_loop, surf, settings=st, seed=1, on_crash="record")
    return out


def test_builtin_surfaces_have_the_stated_lbh_contrasts():
    litho = builtin_surface("litho-lines", size_nm=SIZE_NM)
    assert litho.phi_ev.max() == pytest.approx(4.0 * 2.25, rel=1e-3)  # C~ 1.5x: sqrt(2.25)
    assert litho.phi_ev.min() == pytest.approx(4.0, rel=1e-6)
    db = builtin_surface("dangling-bonds", size_nm=SIZE_NM)
    assert db.phi_ev.min() == pytest.approx(0.6 * 4.0, rel=0.05)
    assert db.phi_ev.max() == pytest.approx(4.0, rel=1e-9)
    assert db.height_a.max() == pytest.approx(1.0 + 0.3, abs=0.1)
    tip = builtin_surface("tip-change", tip_time_s=1.0, tip_ratio=0.5)
    _, phi = tip.sample(np.array([5.0, 5.0]), np.array([5.0, 5.0]), np.array([0.5, 1.5]))
    np.testing.assert_allclose(phi, [4.0, 2.0], rtol=1e-12)
    with pytest.raises(InputError, match="tip_time_s"):
        builtin_surface("tip-change")
    with pytest.raises(InputError, match="unknown surface"):
        builtin_surface("graphite")


def test_bilinear_sampling_reproduces_a_plane():
    ny, nx = 5, 7
    w, h = 14.0, 10.0
    xc = (np.arange(nx) + 0.5) * w / nx
    yc = (np.arange(ny) + 0.5) * h / ny
    plane = 0.1 * xc[None, :] - 0.2 * yc[:, None] + 1.0
    s = Surface(plane, np.full((ny, nx), 4.0), w, h)
    x = np.array([1.5, 3.3, 12.0])
    y = np.array([1.2, 4.4, 8.9])
    got, _ = s.sample(x, y)
    np.testing.assert_allclose(got, 0.1 * x - 0.2 * y + 1.0, rtol=1e-12)


def test_surface_file_round_trip_and_errors(tmp_path):
    p = tmp_path / "s.npz"
    h = np.zeros((4, 6))
    phi = np.full((4, 6), 3.0)
    np.savez(p, height_a=h, phi_ev=phi, size_nm=np.array([12.0, 8.0]), tip_change_s=0.5, tip_change_ratio=1.5)
    s = read_surface(p)
    assert (s.width_nm, s.height_nm, s.tip_change_s, s.tip_change_ratio) == (12.0, 8.0, 0.5, 1.5)
    np.testing.assert_array_equal(s.phi_ev, phi)
    bad = tmp_path / "bad.npz"
    np.savez(bad, height_a=h, size_nm=np.array([1.0, 1.0]))
    with pytest.raises(InputError, match="phi_ev") as ei:
        read_surface(bad)
    assert str(bad) in str(ei.value)
    neg = tmp_path / "neg.npz"
    np.savez(neg, height_a=h, phi_ev=-phi, size_nm=np.array([1.0, 1.0]))
    with pytest.raises(InputError, match="> 0 eV"):
        read_surface(neg)
    txt = tmp_path / "x.npz"
    txt.write_text("not an archive")
    with pytest.raises(InputError, match="npz"):
        read_surface(txt)


def test_scan_settings_are_validated():
    with pytest.raises(InputError, match="pixels must be a positive integer, got 0"):
        ScanSettings(pixels=0)
    with pytest.raises(InputError, match=r"rastering speed must be finite and > 0 nm/s, got -60\.0"):
        ScanSettings(speed_nm_s=-60.0)


def _entry_growth(res, x_entry_nm):
    """rms y_err 10-30 ms after entering the patch over rms in the 20 ms before."""
    i = res.n_settle + int(np.searchsorted(res.x_nm[res.n_settle:], x_entry_nm))
    n10 = int(0.01 * FS)
    e = res.y_err
    after = np.sqrt(np.nanmean(e[i + n10: i + 3 * n10] ** 2))
    before = np.sqrt(np.nanmean(e[i - 2 * n10: i] ** 2))
    return after / before


def test_fixed_gains_ring_over_the_patch_self_tuning_does_not(litho_scans):
    fixed, tuned = litho_scans[False], litho_scans[True]
    patch = fixed.phi_ev > 8.0
    r_fixed, r_tuned = ringing_ratio(fixed, patch), ringing_ratio(tuned, patch)
    assert r_fixed > RINGING_THRESHOLD, r_fixed
    assert r_tuned < RINGING_THRESHOLD, r_tuned
    # growing oscillation on entering the wide line (x = 0.3 * 20 nm) with fixed gains only
    assert _entry_growth(fixed, 0.3 * SIZE_NM) > 2.0
    assert _entry_growth(tuned, 0.3 * SIZE_NM) < 1.5
    assert np.all(tuned.crash_index < 0)
    # the factor follows 1/1.5 over the patch interior and 1 elsewhere (within 5 %)
    inner = tuned.phi_ev > 8.95
    assert np.mean(tuned.factor[inner]) == pytest.approx(1 / 1.5, rel=0.05)
    assert np.mean(tuned.factor[(tuned.phi_ev < 4.001) & (tuned.x_nm[:, None] > 2.0)]) == pytest.approx(1.0, rel=0.05)


def test_lbh_image_recovers_the_patch_ratio():
    # normal imaging gains (~200 Hz), self-tuning on, Table 4.1 estimator settings; 16 lines
    # because C~ at 10 dB SNR is noisy (the ratio's spread over noise seeds is about +-2 %)
    loop = StmLoop.from_model(pyadkin(), fs_hz=FS)
    res = run_scan(loop, builtin_surface("litho-lines", size_nm=SIZE_NM), settings=ScanSettings(lines=16), seed=1)
    img = res.images
    truth = img["phi_true_ev"]
    inside = np.zeros(truth.shape, bool)
    inside[:, 25:30] = True  # wide line (6-10 nm) from 1.8 nm past its entry (estimator lag) to its far edge
    assert np.all(truth[inside] > 8.9)
    bg = truth < 4.001
    ratio = np.mean(img["lbh_ev"][inside]) / np.mean(img["lbh_ev"][bg])
    assert ratio == pytest.approx(np.mean(truth[inside]) / 4.0, rel=0.05)
    assert np.mean(img["lbh_ev"][bg]) == pytest.approx(4.0, rel=0.05)


@pytest.mark.parametrize("ratio", [1.5, 0.5])
def test_self_tuned_loop_settles_after_a_tip_change(high_gain_loop, ratio):
    st = ScanSettings(pixels=64, lines=1)
    n_settle = int(round(st.settle_s * FS))
    n_trace = int(math.ceil(SIZE_NM / st.speed_nm_s * FS))
    i0 = n_settle + n_trace // 3
    surf = builtin_surface("tip-change", size_nm=SIZE_NM, tip_ratio=ratio, tip_time_s=i0 / FS)
    res = run_scan(high_gain_loop, surf, settings=st, seed=0)  # raises TipCrash on a crash
    e = res.y_err[:, 0]
    pre = np.sqrt(np.mean(e[i0 - 5000: i0] ** 2))
    late = np.sqrt(np.mean(e[-2500:] ** 2))
    assert late < 1.5 * pre
    # mean over the last 0.15 s; its spread over noise seeds is +-4 % (1 sigma ~3 %)
    assert np.mean(res.factor[-7500:, 0]) == pytest.approx(1 / math.sqrt(ratio), rel=0.06)
    assert np.min(res.gap_min_a) > high_gain_loop.junction.crash_gap_a + 4.0


def test_topography_image_shows_the_surface_and_series_has_the_columns():
    loop = StmLoop.from_model(pyadkin(), fs_hz=FS)
    surf = builtin_surface("litho-lines", size_nm=SIZE_NM)
    res = run_scan(loop, surf, settings=ScanSettings(pixels=64, lines=2, tuning=SelfTuning(enabled=False)))
    topo = res.images["topography_a"]
    # the 0.5 Å lithography step: interior of the wide line minus clean pixels far from it
    step = topo[:, 23:31].mean() - topo[:, 2:12].mean()
    assert step == pytest.approx(0.5, abs=0.1)
    ser = res.series()
    assert tuple(ser) == SERIES_COLUMNS
    n = res.x_nm[:: res.settings.series_every].size
    assert all(v.shape == (2 * n,) for v in ser.values())
    assert ser["y_line"][n] == 1.0 and ser["x_nm"].max() == pytest.approx(SIZE_NM, abs=0.01)
    assert res.instrument_time_s > 2 * res.trace_time_s
