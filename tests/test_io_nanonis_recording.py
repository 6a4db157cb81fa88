"""Recordings from Nanonis time series: the real a.dat and a dithered loop written in Nanonis layout.

Truths: the cells of a.dat as text (``str.split``) with the mapping the reader
states (t = Timestamp/1000, y = ln|I|, w = Z / (Calib. Z x HV Gain Z)); for the
dithered loop the same loop read from stmid's CSV recording.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from stmid.cli import main
from stmid.errors import FormatError, InputError
from stmid.io.recording import read_recording, write_columns

sys.path.insert(0, str(Path(__file__).parent))
from _nanonis_files import real_header, write_nanonis  # noqa: E402
from test_lbh_estimate import dithered_loop  # noqa: E402

A_DAT = Path(__file__).parent / "data" / "real" / "nanonis" / "a.dat"


def test_real_sweep_file_as_recording():
    rec = read_recording(A_DAT)
    lines = A_DAT.read_text(encoding="latin-1").splitlines()
    k = lines.index("[DATA]")
    names = lines[k + 1].split("\t")
    rows = np.array([[float(c) for c in x.split("\t")] for x in lines[k + 2:]])
    t = rows[:, names.index("Timestamp (ms)")] / 1000.0
    np.testing.assert_allclose(rec.t_s, t, rtol=1e-15, atol=0)
    np.testing.assert_allclose(rec.y, np.log(np.abs(rows[:, names.index("Current (A)")])), rtol=1e-15, atol=0)
    np.testing.assert_allclose(rec.w, rows[:, names.index("Z (m)")] / (1.26e-9 * 15), rtol=1e-15, atol=0)
    assert rec.fs_hz == pytest.approx(5.0, rel=1e-9)  # 200 ms steps, as printed
    assert "w = Z / (1.26e-09 m/V x HV gain 15)" in rec.mapping
    alt = read_recording(A_DAT, z_m_per_v=2.0)
    assert alt.w[0] == pytest.approx(-76.0061e-9 / 2.0, rel=1e-15) and "(given)" in alt.mapping
    for bad in (0.0, -1e-9, float("inf")):  # as the header's calibration, a given one must be > 0
        with pytest.raises(InputError, match=r"a.dat: z_m_per_v = .* m/V \(expected --z-m-per-v > 0"):
            read_recording(A_DAT, z_m_per_v=bad)
    with pytest.raises(FormatError, match=r"a.dat:126: the current column 'Amplitude Setpoint \(m\)' is in m"):
        read_recording(A_DAT, current_column="Amplitude Setpoint")


def _nanonis_recording(tmp_path, t, y, w, *, calib=1.27e-9, gain=15.0):
    head = real_header(replace={"Experiment": "Oscilloscope"})
    return write_nanonis(tmp_path / "rec.dat", head, {
        "Time (s)": t, "Current (A)": -np.exp(y) * 1e-10, "Z (m)": w * calib * gain, "Bias (V)": 0 * t + 0.1})


def test_lbh_on_a_nanonis_recording_matches_the_csv(tmp_path, capsys):
    t, y, w, g_abs, *_ = dithered_loop(1.5, snr_db=30.0, seconds=0.5, seed=11)
    csv = tmp_path / "rec.csv"
    write_columns(csv, {"t_s": t, "y": y + math.log(1e-10), "w": w})
    dat = _nanonis_recording(tmp_path, t, y, w)
    out_c, out_n = tmp_path / "c", tmp_path / "n"
    assert main(["lbh", str(csv), "--dither-hz", "1000", "--out", str(out_c)]) == 0
    assert main(["lbh", str(dat), "--dither-hz", "1000", "--out", str(out_n)]) == 0
    assert "y = ln|Current (A)|; w = Z / (1.27e-09 m/V x HV gain 15)" in capsys.readouterr().out
    a = np.loadtxt(out_c / "lbh.csv", delimiter=",", comments="#", skiprows=3)
    b = np.loadtxt(out_n / "lbh.csv", delimiter=",", comments="#", skiprows=3)
    np.testing.assert_array_equal(b[:, 0], a[:, 0])
    # the same estimates (C~ = RY/RW is ill-conditioned at t = 0, where both are ~0)
    np.testing.assert_allclose(b[1:], a[1:], rtol=1e-8, atol=1e-15)
    late = a[:, 0] > 0.2
    assert np.mean(b[late, 3]) == pytest.approx(g_abs, rel=0.02)


def test_litho_analyze_reads_a_nanonis_recording(tmp_path, capsys):
    # the same loop written as stmid's CSV recording is the truth: the same summary
    t, y, w, *_ = dithered_loop(1.5, snr_db=30.0, seconds=0.2, seed=3)
    dat = _nanonis_recording(tmp_path, t, y, w)
    csv = tmp_path / "rec.csv"
    write_columns(csv, {"t_s": t, "y": y + math.log(1e-10), "w": w})
    assert main(["litho", "analyze", str(dat), "--out", str(tmp_path / "n")]) == 0
    assert "t_s from 'Time (s)'" in capsys.readouterr().out
    assert main(["litho", "analyze", str(csv), "--out", str(tmp_path / "c")]) == 0
    a = json.loads((tmp_path / "n" / "summary.json").read_text())
    b = json.loads((tmp_path / "c" / "summary.json").read_text())
    assert a.keys() == b.keys()
    numbers = [k for k, v in b.items() if isinstance(v, float)]
    assert len(numbers) >= 3
    for k in numbers:
        assert a[k] == pytest.approx(b[k], rel=1e-9, abs=1e-15), k
    assert a["count"] == b["count"]


def test_mapping_errors_name_the_option(tmp_path, capsys):
    t = np.arange(10) / 1e3
    dat = _nanonis_recording(tmp_path, t, 0 * t, 0 * t)
    with pytest.raises(FormatError, match="no 'Height' column for the Z command.*--z-column naming one of"):
        read_recording(dat, z_column="Height")
    with pytest.raises(FormatError, match="the current column 'Bias \\(V\\)' is in V"):
        read_recording(dat, current_column="Bias")
    assert main(["lbh", str(dat), "--dither-hz", "100", "--z-column", "Height", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "rec.dat" in err[0] and "--z-column" in err[0]
