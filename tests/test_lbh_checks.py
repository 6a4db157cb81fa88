"""C~ is never NaN, infinite or absurd in silence (stmid/lbh/checks.py); JSON outputs never hold a bare NaN.

Truths: recordings built here with a known content (no dither, a constant
command, one 1e308 sample, noise only), the closed-loop dither of
tests/test_lbh_estimate.py as the good case, and ``json.loads`` refusing NaN.
"""

from __future__ import annotations

import json
import math
import warnings

import numpy as np
import pytest

from stmid.cli import main
from stmid.errors import InputError
from stmid.io.jsontext import json_text
from stmid.io.recording import write_columns
from stmid.lbh import estimate_dither
from stmid.lbh.checks import LINE_RATIO_MIN, DitherWarning, dither_line_ratio

from test_lbh_estimate import FS, OMEGA_HZ, dithered_loop

SECONDS = 0.5


def _noise(seed: int, n: int) -> np.ndarray:
    return np.random.default_rng(seed).normal(size=n)


def _estimate(t, y, w):
    return estimate_dither(t, y, w, fs_hz=FS, dither_hz=OMEGA_HZ)


def test_the_good_recording_passes_and_its_line_stands_out():
    t, y, w, g_abs, _, _ = dithered_loop(1.0, seconds=SECONDS, snr_db=30.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        est = _estimate(t, y, w)
    assert np.mean(est.ctilde[est.settled()]) == pytest.approx(g_abs, rel=0.02)
    assert dither_line_ratio(w, fs_hz=FS, dither_hz=OMEGA_HZ) > 10 * LINE_RATIO_MIN


def test_one_overflowing_sample_is_named():
    t, y, w, *_ = dithered_loop(1.0, seconds=SECONDS)
    w = w.copy()
    w[1234] = 1e308
    with pytest.raises(InputError, match=rf"sample w = 1e\+308 at t = {t[1234]:.6g} s lies .* robust spreads"):
        _estimate(t, y, w)


@pytest.mark.parametrize("which", ["w", "both"])
def test_a_constant_signal_without_dither_is_an_error_not_nan_or_1e16(which):
    t = np.arange(int(FS * SECONDS)) / FS
    y = np.full(t.size, -2.0) if which == "both" else dithered_loop(1.0, seconds=SECONDS)[1]
    w = np.full(t.size, 0.5)
    with pytest.raises(InputError, match=r"no dither at 1000 Hz in w: its amplitude RW = .* rounding level"):
        _estimate(t, y, w)


def test_noise_without_a_dither_line_warns():
    t = np.arange(int(FS * SECONDS)) / FS
    y, w = -2.0 + 0.01 * _noise(1, t.size), 0.5 + 0.01 * _noise(2, t.size)
    assert dither_line_ratio(w, fs_hz=FS, dither_hz=OMEGA_HZ) < LINE_RATIO_MIN
    with pytest.warns(DitherWarning, match=r"no clear dither line at 1000 Hz in [yw] \(only") as rec:
        _estimate(t, y, w)
    assert sorted(str(r.message).split(" in ")[1][0] for r in rec) == ["w", "y"]


def test_the_cli_reports_a_missing_dither_in_one_line(tmp_path, capsys):
    t = np.arange(int(FS * SECONDS)) / FS
    p = tmp_path / "flat.csv"
    write_columns(p, {"t_s": t, "y": np.full(t.size, -2.0), "w": np.full(t.size, 0.5)})
    code = main(["lbh", str(p), "--dither-hz", "1000", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith(f"stmid: error: {p}: no dither at 1000 Hz in w")
    assert not (tmp_path / "out").exists()


def test_json_text_writes_null_with_a_reason_and_is_strict_json():
    doc = {"count": 0, "spacing_nm_mean": float("nan"), "nested": [{"x": float("inf")}, np.float64(-np.inf)],
           "ok": np.float64(1.5)}
    text = json_text(doc)

    def no_constants(name):
        raise ValueError(f"bare {name} in JSON")

    back = json.loads(text, parse_constant=no_constants)
    assert back == {"count": 0, "spacing_nm_mean": None, "spacing_nm_mean_null_reason": "not a finite number (nan)",
                    "nested": [{"x": None, "x_null_reason": "not a finite number (inf)"}, None], "ok": 1.5}
    assert math.isnan(doc["spacing_nm_mean"])  # the input is not modified


def test_the_time_base_must_be_the_sampling_frequency():
    """The estimators run at fs_hz: a 50 kHz recording given fs_hz = 10 kHz
    returned C~ = 846 for a true 700, without a word. Now refused, naming the
    step; the right fs gives back 700; unequal lengths and empty input are
    refused too (they were numpy's broadcast and argmax errors)."""
    from stmid.lbh.estimate import estimate_dither

    fs = 50_000.0
    t = np.arange(25_000) / fs
    w = 1e-4 * np.sin(2 * np.pi * 1000.0 * t)
    y = 700.0 * w
    with pytest.raises(InputError, match=r"t_s steps by 2e-05 s, but fs_hz = 10000 Hz means 0\.0001 s"):
        estimate_dither(t, y, w, fs_hz=10_000.0, dither_hz=1000.0)
    assert estimate_dither(t, y, w, fs_hz=fs, dither_hz=1000.0).ctilde[-1] == pytest.approx(700.0, rel=1e-6)
    with pytest.raises(InputError, match=r"y has shape \(10,\), expected \(25000,\)"):
        estimate_dither(t, y[:10], w, fs_hz=fs, dither_hz=1000.0)
    with pytest.raises(InputError, match="at least two samples"):
        estimate_dither([], [], [], fs_hz=fs, dither_hz=1000.0)


def test_a_negative_ctilde_is_no_barrier_height():
    """C~ is a magnitude; squared, a negative one gave a positive LBH."""
    from stmid.lbh.estimate import lbh_from_ctilde

    with pytest.raises(InputError, match=r"C~ is a magnitude .*, got -700"):
        lbh_from_ctilde([700.0, -700.0], piezo_a_per_v=1.0, g0_abs=1.0)


def test_ctilde_of_unequal_lengths_is_refused():
    from stmid.lbh.estimate import ctilde

    with pytest.raises(InputError, match=r"RY and RW have shapes \(2,\) and \(1,\)"):
        ctilde([1.0, 2.0], [1.0])
