"""The Nanonis ``.dat`` reader on the five real files in tests/data/real/nanonis/ (MANIFEST.md).

Truth comes from the raw file text: header lines and table rows split here with
plain ``str.split("\\t")`` and converted with ``float``; the reader must give the
same header values, column names, tags and cells.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from stmid import FormatError
from stmid.io.nanonis import is_nanonis, parse_channel_name, parse_header_value, read_nanonis

DATA = Path(__file__).parent / "data" / "real" / "nanonis"
FILES = {  # name: (Experiment, rows, columns, line of [DATA])
    "z.dat": ("Z spectroscopy", 200, 73, 134),
    "i_v.dat": ("bias spectroscopy", 201, 15, 120),
    "df_v.dat": ("bias spectroscopy", 201, 11, 128),
    "filtered.dat": ("bias spectroscopy", 200, 27, 132),
    "a.dat": ("Sweep", 201, 9, 125),
}


def _raw_lines(name: str) -> list[str]:
    return (DATA / name).read_text(encoding="latin-1").splitlines()


@pytest.mark.parametrize("name", sorted(FILES))
def test_real_files_shape_and_cells(name):
    experiment, rows, ncols, mark = FILES[name]
    d = read_nanonis(DATA / name)
    raw = _raw_lines(name)
    assert raw[mark - 1] == "[DATA]"
    assert d.experiment == experiment
    assert d.values.shape == (rows, ncols)
    assert d.columns_line == mark + 1
    assert [c.name for c in d.channels] == raw[mark].split("\t")
    # first, middle and last row against the text, every cell
    for k in (0, rows // 2, rows - 1):
        line = int(d.lines[k])
        cells = [float(c) for c in raw[line - 1].split("\t")]
        np.testing.assert_allclose(d.values[k], cells, rtol=0, atol=0)
    assert int(d.lines[-1]) == len(raw)


@pytest.mark.parametrize("name", sorted(FILES))
def test_real_header_every_value(name):
    d = read_nanonis(DATA / name)
    raw = _raw_lines(name)
    mark = FILES[name][3]
    seen: set[str] = set()
    for lineno, line in enumerate(raw[: mark - 1], start=1):
        if not line.strip():
            continue
        key, value = line.split("\t")[:2]
        if key in seen:
            got = d.header_repeats[key][0]
        else:
            seen.add(key)
            assert d.header_lines[key] == lineno
            got = d.header[key]
        if value in ("TRUE", "FALSE"):
            assert got is (value == "TRUE")
            continue
        try:
            expect = float(value)
        except ValueError:
            assert got == value
        else:
            assert got == expect or (math.isinf(expect) and got == expect)
    assert len(seen) == len(d.header)


def test_real_header_selected_values():
    z = read_nanonis(DATA / "z.dat")
    assert z.header["Bias>Bias (V)"] == pytest.approx(-20e-3, rel=0, abs=0)
    assert z.number("Z Spectroscopy>Sweep distance (m)") == 700e-12
    assert z.module("Z Spectroscopy")["Number of sweeps"] == 3.0
    assert z.module("Z Spectroscopy")["backward sweep"] is True
    assert z.header["Bias Spectroscopy>Max Slew rate (V/s)"] == math.inf
    assert z.header["Z-Controller>Controller name"] == "log I + df SafeTip"
    assert z.header["User"] == ""
    df = read_nanonis(DATA / "df_v.dat")
    assert df.header["Ext. VI 1>Microscope temperature (K)"] == 4.369  # written "+04.369"
    assert df.number("Lock-in>Amplitude") == 400e-6
    # "Z (m)" is written on line 6 and again with the final values on line 120
    assert df.header["Z (m)"] == -65.4894e-9 and df.header_lines["Z (m)"] == 6
    assert df.header_repeats["Z (m)"] == (-65.4962e-9,)


def test_channel_tags_of_real_files():
    z = read_nanonis(DATA / "z.dat")
    c = z.channels[46]
    assert (c.name, c.quantity, c.unit, c.sweep, c.backward) == (
        "Current [00001] [bwd] (A)", "Current", "A", 1, True)
    avg = z.find("Current", sweep="avg")
    assert avg is not None and avg.index == 1 and not avg.backward
    assert z.find("LIX 1 omega", sweep=3, backward=True).index == 71
    assert z.find("Z rel").unit == "m"
    f = read_nanonis(DATA / "filtered.dat")
    filt = f.find("Current", filtered=True)
    assert filt is not None and filt.name == "Current (A) [filt]" and filt.unit == "A"
    np.testing.assert_array_equal(f.column(filt)[:1], [1.02819e-9])


@pytest.mark.parametrize(
    "text, quantity, unit, sweep, bwd, filt",
    [
        ("Bias calc (V)", "Bias calc", "V", None, False, False),
        ("LIY 1 omega [AVG] [bwd] (A)", "LIY 1 omega", "A", "avg", True, False),
        ("ZI R1 (Vrms) [filt]", "ZI R1", "Vrms", None, False, True),
        ("Counter", "Counter", "", None, False, False),
    ],
)
def test_parse_channel_name(text, quantity, unit, sweep, bwd, filt):
    c = parse_channel_name(0, text)
    assert (c.quantity, c.unit, c.sweep, c.backward, c.filtered) == (quantity, unit, sweep, bwd, filt)


@pytest.mark.parametrize("text, value", [("-20E-3", -0.02), ("Inf", math.inf), ("TRUE", True),
                                         ("1E+0,1E+0,100E-6", "1E+0,1E+0,100E-6"), ("", "")])
def test_parse_header_value(text, value):
    assert parse_header_value(text) == value


def test_other_exports_are_not_nanonis():
    assert is_nanonis((DATA / "z.dat").read_text(encoding="latin-1"))
    assert not is_nanonis("Frequency (Hz),Gain (dB),Phase (deg)\n1,2,3\n")
    assert not is_nanonis("f\tg\n[DATA]x\n")


def _write(tmp_path, body: str) -> Path:
    p = tmp_path / "bad.dat"
    p.write_text(body)
    return p


@pytest.mark.parametrize(
    "body, line, match",
    [
        ("Experiment\tZ spectroscopy\t\nno tab here\n\n[DATA]\nZ (m)\tCurrent (A)\n1\t2\n", 2, "has no tab"),
        ("Experiment\tZ\t\n\n[DATA]\n", 3, "no column names after"),
        ("Experiment\tZ\t\n\n[DATA]\nZ (m)\tCurrent (A)\n", 4, "no data rows"),
        ("Experiment\tZ\t\n\n[DATA]\nZ (m)\tCurrent (A)\n1\t2\n3\n", 6, "found 1 cell"),
        ("Experiment\tZ\t\n\n[DATA]\nZ (m)\tCurrent (A)\n1\tabc\n", 5, "non-numeric cell 'abc' in column 2"),
        ("Experiment\tZ\t\n\n[DATA]\nZ (m)\tZ (m)\n1\t2\n", 4, "appears twice"),
        ("Experiment\tZ\t\nZ (m)\tCurrent (A)\n1\t2\n", 3, "no \\[DATA\\] line"),
    ],
)
def test_bad_files_name_line(tmp_path, body, line, match):
    p = _write(tmp_path, body)
    with pytest.raises(FormatError, match=match) as err:
        read_nanonis(p)
    assert err.value.line == line and err.value.path == str(p)


def test_crlf_and_trailing_tabs_read_the_same(tmp_path):
    raw = (DATA / "i_v.dat").read_bytes()
    lines = raw.decode("latin-1").split("\n")
    k = lines.index("[DATA]")
    # Windows line ends, and a trailing tab after the column names and after every row
    body = lines[: k + 1] + [x + "\t" if x else x for x in lines[k + 1:]]
    p = tmp_path / "crlf.dat"
    p.write_bytes("\r\n".join(body).encode("latin-1"))
    a, b = read_nanonis(DATA / "i_v.dat"), read_nanonis(p)
    np.testing.assert_array_equal(b.values, a.values)
    np.testing.assert_array_equal(b.lines, a.lines)
    assert b.header == a.header and [c.name for c in b.channels] == [c.name for c in a.channels]
