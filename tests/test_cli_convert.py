"""``stmid convert``: exit codes, one-line errors, no output on failure, input untouched."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stmid import read_frf
from stmid.cli import main

REAL = Path(__file__).resolve().parent / "data" / "real"  # copies, MANIFEST.md there

GOOD = "Frequency (Hz),Magnitude (dB),Phase (deg),Coherence\n10,0,90,0.9\n20,-6,45,0.8\n"


def _one_error_line(capsys, *fragments):
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("stmid: error: "), err
    assert "Traceback" not in err
    for frag in fragments:
        assert frag in err, err


def test_convert_writes_stmid_csv_equal_to_read(tmp_path, capsys):
    src = tmp_path / "in.csv"
    src.write_text(GOOD)
    out = tmp_path / "sub" / "out.csv"
    assert main(["convert", str(src), "--out", str(out)]) == 0
    assert out.read_text().startswith("# stmid-frf 1\n")
    a, b = read_frf(src), read_frf(out)
    assert np.array_equal(a.f_hz, b.f_hz) and np.array_equal(a.h, b.h)
    assert np.array_equal(a.coherence, b.coherence) and b.name == "in"
    np.testing.assert_allclose(b.mag_db, [0.0, -6.0], atol=1e-12)
    np.testing.assert_allclose(b.phase_deg, [90.0, 45.0], atol=1e-12)
    assert f"wrote {out}: 2 points, 10-20 Hz" in capsys.readouterr().out
    assert src.read_text() == GOOD


def test_convert_with_columns_and_channel(tmp_path):
    dat = tmp_path / "sweep.dat"
    dat.write_text("+1.0e+001 +0.0e+000 +9.0e+001\n+2.0e+001 -6.0e+000 +4.5e+001\n")
    out = tmp_path / "a.csv"
    assert main(["convert", str(dat), "--out", str(out),
                 "--columns", "freq_hz", "mag_db", "phase_deg"]) == 0
    np.testing.assert_allclose(read_frf(out).phase_deg, [90.0, 45.0], atol=1e-12)
    out2 = tmp_path / "b.csv"
    assert main(["convert", str(dat), "--out", str(out2),
                 "--columns", "freq_hz,mag_db,phase_deg"]) == 0
    assert out2.read_text() != "" and np.array_equal(read_frf(out2).h, read_frf(out).h)


def test_convert_real_moku_needs_channel(tmp_path, capsys):
    src = REAL / "mokugo_fra_47R_100R_shunt.csv"
    out = tmp_path / "moku.csv"
    assert main(["convert", str(src), "--out", str(out)]) == 2
    _one_error_line(capsys, f"{src}:7:", "3 traces qualify")
    assert not out.exists()
    assert main(["convert", str(src), "--out", str(out), "--channel", "Math"]) == 0
    assert len(read_frf(out)) == 512


@pytest.mark.parametrize(
    ("text", "fragments"),
    [
        ("", [":1: file is empty"]),
        ("Frequency (Hz),Magnitude (dB),Phase (deg)\n", [":1: header but no data rows"]),
        ("10 1 2\n20 1 2\n", [":1: no header line", "one of: freq_hz mag_db phase_deg; freq_hz mag_lin phase_deg"]),
        ("f_hz,re,im\n10,1,0\n10,1,0\n", [":3: duplicate frequency 10 Hz"]),
        ("f_hz,re,im\n10,1,0\n20,nan,0\n", [":3: 're' (column 2) is nan"]),
        ("f_hz,mag_db\n10,1\n20,1\n", [":1: column 'mag_db' has a magnitude but no phase"]),
    ],
)
def test_convert_bad_input_exit_2_no_output(tmp_path, capsys, text, fragments):
    src = tmp_path / "bad.txt"
    src.write_text(text)
    out = tmp_path / "out.csv"
    assert main(["convert", str(src), "--out", str(out)]) == 2
    _one_error_line(capsys, str(src), *fragments)
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.txt"]


def test_convert_refuses_to_overwrite_input(tmp_path, capsys):
    src = tmp_path / "in.csv"
    src.write_text(GOOD)
    assert main(["convert", str(src), "--out", str(tmp_path / "." / "in.csv")]) == 2
    _one_error_line(capsys, "refusing to overwrite the input file")
    assert src.read_text() == GOOD


def test_convert_refuses_a_directory_as_output(tmp_path, capsys):
    src = tmp_path / "in.csv"
    src.write_text(GOOD)
    assert main(["convert", str(src), "--out", str(tmp_path)]) == 2
    _one_error_line(capsys, "output is a directory")


def test_convert_unwritable_output_is_one_line_error(tmp_path, capsys):
    src = tmp_path / "in.csv"
    src.write_text(GOOD)
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert main(["convert", str(src), "--out", str(blocker / "out.csv")]) == 2
    _one_error_line(capsys, "cannot write")


def test_convert_existing_output_untouched_on_error(tmp_path, capsys):
    src = tmp_path / "in.csv"
    src.write_text("")
    out = tmp_path / "out.csv"
    out.write_text("previous\n")
    assert main(["convert", str(src), "--out", str(out)]) == 2
    _one_error_line(capsys, "file is empty")
    assert out.read_text() == "previous\n"


def test_convert_bad_hint_name_and_missing_file(tmp_path, capsys):
    src = tmp_path / "in.dat"
    src.write_text("10 1 2\n20 1 2\n")
    assert main(["convert", str(src), "--out", str(tmp_path / "o.csv"),
                 "--columns", "freq", "mag_db", "phase_deg"]) == 2
    _one_error_line(capsys, "unknown column name 'freq'", "freq_hz")
    assert main(["convert", str(tmp_path / "missing.csv"), "--out", str(tmp_path / "o.csv")]) == 2
    _one_error_line(capsys, "missing.csv: file not found")
    assert not (tmp_path / "o.csv").exists()
