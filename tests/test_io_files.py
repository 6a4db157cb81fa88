"""Shared small-file readers: text, TOML with its line, headered numeric CSV."""

import numpy as np
import pytest

from stmid import CampaignError, FormatError, InputError
from stmid.io import files
from stmid.io.files import parse_toml, read_csv_columns, read_text_file
from stmid.io.program import read_program


def test_missing_and_toml_line(tmp_path):
    with pytest.raises(CampaignError, match="no such file"):
        read_text_file(tmp_path / "x.toml", what="manifest", error=CampaignError)
    with pytest.raises(InputError, match=r"p.toml:3: invalid TOML") as exc:
        parse_toml("a = 1\nb = 2\nc = = 3\n", path=tmp_path / "p.toml")
    assert exc.value.line == 3 and "(at line" not in str(exc.value)


def test_csv_columns_values_and_lines(tmp_path):
    p = tmp_path / "r.csv"
    p.write_text("# comment\nt_s,extra,y\n0.0,9,1.5\n# mid\n0.5,9,-2.25\n")
    csv = read_csv_columns(p, required=("t_s", "y"), optional=("w",), what="recording")
    np.testing.assert_array_equal(csv["t_s"], [0.0, 0.5])
    np.testing.assert_array_equal(csv["y"], [1.5, -2.25])
    assert csv.get("w") is None and csv.lines == [3, 5] and csv.header_line == 2


@pytest.mark.parametrize("text, line, match", [
    ("", None, "is empty"),
    ("t_s,z\n0,1\n1,2\n", 1, r"lacks column\(s\) y"),
    ("t_s,y\n0,1\n1,abc\n", 3, "non-numeric cell 'abc' in column y"),
    ("t_s,y\n0,1\n1,nan\n", 3, "NaN or infinite"),
    ("t_s,y\n0,1\n1\n", 3, "row has 1 cells"),
    ("t_s,y\n0,1\n", 1, "at least two rows"),
])
def test_csv_columns_errors(tmp_path, text, line, match):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(FormatError, match=match) as exc:
        read_csv_columns(p, required=("t_s", "y"), what="recording")
    assert exc.value.line == line and "bad.csv" in str(exc.value)


def test_read_program_names_file(tmp_path):
    p = tmp_path / "prog.csv"
    t = np.arange(10) / 1000.0
    p.write_text("t_s,setpoint_factor\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(t, np.where(t < 0.005, 0.1, 1.0))))
    with pytest.raises(InputError, match=r"prog.csv: program steps the setpoint up by 0.9 at t = 0.005 s"):
        read_program(p)
    good = tmp_path / "ok.csv"
    good.write_text("t_s,setpoint_factor\n" + "".join(f"{float(a)!r},{1.0 - 0.01 * k!r}\n" for k, a in enumerate(t)))
    np.testing.assert_allclose(read_program(good).factor, 1.0 - 0.01 * np.arange(10), rtol=0, atol=1e-15)


def test_csv_columns_numpy_path_and_checking_loop_read_the_same_bits(tmp_path, monkeypatch):
    # the fast path (numpy's C reader) must give float()'s values bit for bit;
    # cells numpy refuses but float() takes (digit separators) go through the
    # checking loop, and give float()'s value too
    rng = np.random.default_rng(5)
    vals = rng.normal(size=(400, 2)) * 10.0 ** rng.integers(-300, 300, size=(400, 2))
    cells = [[repr(float(a)), f" {float(b)!r}\t"] for a, b in vals]
    p = tmp_path / "r.csv"
    p.write_text("t_s,y\n" + "".join(f"{a},{b},extra\n" for a, b in cells))

    def no_loop(*args):
        raise AssertionError("the checking loop ran: the fast path refused a clean file")

    monkeypatch.setattr(files, "_parse_checked", no_loop)
    csv = read_csv_columns(p, required=("t_s", "y"), what="recording")
    monkeypatch.undo()
    truth = np.array([[float(a), float(b)] for a, b in cells])
    assert csv["t_s"].tobytes() == truth[:, 0].tobytes() and csv["y"].tobytes() == truth[:, 1].tobytes()
    q = tmp_path / "sep.csv"
    q.write_text("t_s,y\n0,1_000\n1,2.5\n")
    np.testing.assert_array_equal(read_csv_columns(q, required=("t_s", "y"), what="recording")["y"], [1000.0, 2.5])


def test_csv_columns_report_the_first_bad_line_whatever_its_fault(tmp_path):
    # a NaN on line 3 comes before a non-numeric cell on line 5 and a short row on line 6
    p = tmp_path / "bad.csv"
    p.write_text("t_s,y\n0,1\n1,nan\n2,3\n3,abc\n4\n")
    with pytest.raises(FormatError, match="NaN or infinite") as exc:
        read_csv_columns(p, required=("t_s", "y"), what="recording")
    assert exc.value.line == 3
    p.write_text("t_s,y\n0,1\n1,2\n2,3\n3,abc\n4,inf\n")
    with pytest.raises(FormatError, match="non-numeric cell 'abc'") as exc:
        read_csv_columns(p, required=("t_s", "y"), what="recording")
    assert exc.value.line == 5


@pytest.mark.parametrize("sep", ["\x1f", "\x1f\x1f"])
def test_a_unit_separator_beside_a_number_is_refused_as_float_refuses_it(tmp_path, sep):
    # numpy's reader takes "1\x1f" as 1 (white space to it); float() does not, nor does stmid
    p = tmp_path / "us.csv"
    p.write_text(f"t_s,y,w\n0,1{sep},2\n0.001,1,2\n0.002,1,2\n")
    with pytest.raises(FormatError, match="non-numeric cell") as exc:
        read_csv_columns(p, required=("t_s", "y", "w"), what="recording")
    assert exc.value.line == 2


@pytest.mark.parametrize("end", ["\n", "\r\n", "\r"])
def test_a_bad_byte_is_reported_on_its_line_whatever_the_line_ends(tmp_path, end):
    from stmid.io.files import decode_text

    raw = end.join(["t_s,y", "0,1", "1,2", "2,\xff3"]).encode("latin-1")
    with pytest.raises(FormatError, match="byte .* is not UTF-8") as exc:
        decode_text(raw, tmp_path / "x.csv", what="recording", error=FormatError)
    assert exc.value.line == 4
