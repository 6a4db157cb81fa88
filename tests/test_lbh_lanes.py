"""The lane-vectorised tracker equals the scalar band-pass + Lyapunov chain lane by lane."""

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.lbh import AmplitudeTracker
from stmid.lbh.lanes import LaneTracker


def test_lane_tracker_matches_scalar_tracker_per_lane():
    fs, om = 50_000.0, 4000.0
    rng = np.random.default_rng(3)
    n, lanes = 3000, 3
    t = np.arange(n) / fs
    amp = np.array([0.5, 1.0, 2.0])
    x = amp * np.sin(2 * np.pi * om * t[:, None] + np.array([0.0, 1.0, 2.0])) + 0.3 + 0.05 * rng.standard_normal((n, lanes))
    lt = LaneTracker(n_lanes=lanes, fs_hz=fs, dither_hz=om, gamma=1000.0, bandpass_width_hz=400.0)
    got = np.vstack([lt.process(x[:1500]), lt.process(x[1500:])])
    for j in range(lanes):
        ref = AmplitudeTracker(fs_hz=fs, dither_hz=om, gamma=1000.0, bandpass_width_hz=400.0).process(x[:, j])
        np.testing.assert_allclose(got[:, j], ref, rtol=1e-10, atol=1e-13)
    # and it tracks the amplitudes (settled: 10/gamma + band-pass), within 5 %
    np.testing.assert_allclose(got[-500:].mean(axis=0), amp, rtol=0.05)


def test_lane_tracker_refuses_a_dither_outside_the_band():
    # 4900 +- 200 Hz against fs / 2 = 5000 Hz
    with pytest.raises(InputError, match="band-pass 4700-5100 Hz .* Nyquist frequency 5000 Hz"):
        LaneTracker(n_lanes=2, fs_hz=10_000.0, dither_hz=4900.0, bandpass_width_hz=400.0)
    with pytest.raises(InputError, match=r"gamma must be > 0, got -1\.0"):
        LaneTracker(n_lanes=2, fs_hz=50_000.0, dither_hz=4000.0, gamma=-1.0)


def test_held_lanes_keep_their_estimate_and_leave_the_others_alone():
    # lane 1 is held over samples 2000-2600 while its input is replaced by a flat top (a clipped
    # reading): its estimate must stay exactly at its value before the hold; lane 0, never held,
    # must equal a tracker that never saw a hold mask (to rounding).
    fs, om, n = 50_000.0, 4000.0, 3000
    t = np.arange(n) / fs
    x = np.sin(2 * np.pi * om * t)[:, None] * np.array([1.0, 2.0])
    x[2000:2600, 1] = 5.0
    held = LaneTracker(n_lanes=2, fs_hz=fs, dither_hz=om, gamma=1000.0, bandpass_width_hz=400.0)
    free = LaneTracker(n_lanes=2, fs_hz=fs, dither_hz=om, gamma=1000.0, bandpass_width_hz=400.0)
    got = np.stack([held.step(row, np.array([False, 2000 <= i < 2600])) for i, row in enumerate(x)])
    ref = free.process(x)
    assert np.all(got[2000:2600, 1] == got[1999, 1])
    assert got[1999, 1] == pytest.approx(2.0, rel=0.05)
    np.testing.assert_allclose(got[:, 0], ref[:, 0], rtol=1e-12, atol=0.0)
    # the unheld tracker swallowed the flat top: its estimate left the true amplitude by > 20 %
    assert np.max(np.abs(ref[2000:2600, 1] / 2.0 - 1.0)) > 0.2
