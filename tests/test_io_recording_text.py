"""stmid's column CSV (stmid.io.column_csv.format_columns / write_columns, re-exported by
stmid.io.recording; plant_frf.csv and stmid FRF CSV are written with it).

Truths: Python's ``repr`` of each value as a float (the shortest text that
reads back to the same double), and the values themselves after reading the
text back with ``float``.
"""

from __future__ import annotations

import os
import threading
from pathlib import Path

import numpy as np
import pytest

from stmid.io.recording import format_columns, read_recording, write_columns


def test_format_columns_writes_each_value_as_its_shortest_round_trip_text():
    rng = np.random.default_rng(5)
    a = rng.standard_normal(200) * 10.0 ** rng.integers(-300, 300, 200)
    b = np.concatenate([[np.nan, np.inf, -np.inf, -0.0, 0.1, 5e-324], rng.random(194)])
    text = format_columns({"a": a, "b": b}, comments=("made by a test", "second line"))
    lines = text.splitlines()
    assert lines[:3] == ["# made by a test", "# second line", "a,b"]
    assert len(lines) == 203 and text.endswith("\n")
    for i, line in enumerate(lines[3:]):
        assert line == f"{float(a[i])!r},{float(b[i])!r}"
    back = np.array([[float(x) for x in line.split(",")] for line in lines[3:]])
    np.testing.assert_array_equal(back, np.column_stack([a, b]))  # nan == nan here
    assert np.signbit(back[3, 1])


def test_columns_of_unequal_length_or_not_1d_are_refused():
    with pytest.raises(ValueError, match="unequal length"):
        format_columns({"t_s": np.arange(3.0), "y": np.arange(4.0)})
    with pytest.raises(ValueError, match="1-D"):
        format_columns({"a": np.zeros((2, 2)), "b": np.ones((2, 2))})


def test_a_written_recording_reads_back_to_the_same_doubles(tmp_path):
    t = np.arange(500) / 1000.0
    y = np.sin(2 * np.pi * 7.3 * t) / 3.0
    w = np.cos(2 * np.pi * 1.1 * t) * 1e-9
    path = tmp_path / "rec.csv"
    write_columns(path, {"t_s": t, "y": y, "w": w})
    rec = read_recording(path)
    np.testing.assert_array_equal(rec.t_s, t)
    np.testing.assert_array_equal(rec.y, y)
    np.testing.assert_array_equal(rec.w, w)


def test_plant_table_traces_must_have_distinct_names():
    from stmid.frd import FrequencyResponse
    from stmid.io.plantfile import format_traces

    f = np.geomspace(10.0, 1e3, 5)
    g = FrequencyResponse(f, np.exp(1j * f / 1e3), name="G")
    text = format_traces([g], ["one trace"])
    assert text.splitlines()[:4] == [
        "# stmid plant_frf 1", "# one trace",
        "# phase unwrapped, deg; *_std first-order standard deviations, only where known", "f_hz,G_mag_db,G_phase_deg"]
    np.testing.assert_allclose([float(r.split(",")[2]) for r in text.splitlines()[4:]], np.degrees(f / 1e3),
                               rtol=1e-12, atol=0)
    with pytest.raises(ValueError, match="two traces named 'G'"):
        format_traces([g, g], [])


def test_the_nanonis_first_line_rule_says_what_the_full_test_says(tmp_path):
    # read_recording decodes a CSV once, as UTF-8, when the first line has no tab.
    # Truth: is_nanonis on the whole text, for the real Nanonis files, a CSV, and
    # the look-alikes (CRLF, a tab on line 2, [DATA] in a CSV)
    from stmid.io.nanonis import is_nanonis, nanonis_first_line

    real = sorted((Path(__file__).parent / "data" / "real" / "nanonis").glob("*.dat"))
    crlf = tmp_path / "crlf.dat"
    crlf.write_bytes(real[0].read_bytes().replace(b"\n", b"\r\n"))
    cases = {crlf: True, **{p: True for p in real}}
    for name, text in (("plain.csv", "t_s,y,w\n0,1,2\n"), ("tab2.csv", "t_s,y,w\nEx\tperiment\n[DATA]\n"),
                       ("data.csv", "# [DATA]\nt_s,y,w\n[DATA]\n0,1,2\n")):
        (tmp_path / name).write_text(text)
        cases[tmp_path / name] = False
    for path, expected in cases.items():
        text = path.read_bytes().decode("latin-1")
        assert is_nanonis(text) is expected, path.name
        # what the reader needs: no Nanonis file without the first-line rule, and a CSV without a tab passes it by
        assert nanonis_first_line(text[:200]) or not is_nanonis(text), path.name
        if path.suffix == ".csv" and "\t" not in text.split("\n")[0]:
            assert not nanonis_first_line(text[:200]), path.name


def _feed(fifo, data):
    """Write ``data`` into the named pipe ``fifo`` from a thread (a reader that
    stops early closes its end: the writer's BrokenPipeError is expected)."""
    def write():
        try:
            fifo.write_bytes(data)
        except BrokenPipeError:
            pass

    threading.Thread(target=write, daemon=True).start()


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes")
@pytest.mark.parametrize("kind", ["csv", "nanonis"])
def test_a_recording_through_a_pipe_is_read(tmp_path, kind):
    # `stmid lbh <(zcat rec.gz)`: a pipe gives its bytes once, so the reader reads once
    # (the same values as from the file; at db317a6 both kinds waited for a second writer)
    src = Path(__file__).parent / "data" / "real" / "nanonis" / "a.dat"
    if kind == "csv":
        src = tmp_path / "rec.csv"
        t = np.arange(200) / 1000.0
        write_columns(src, {"t_s": t, "y": np.sin(t), "w": np.cos(t)})
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    kw = {} if kind == "csv" else {"z_m_per_v": 1e-9}
    _feed(fifo, src.read_bytes())
    out: list = []
    reader = threading.Thread(target=lambda: out.append(read_recording(fifo, **kw)), daemon=True)
    reader.start()
    reader.join(timeout=30)  # a second open of the pipe would wait for a writer that is gone
    assert not reader.is_alive(), "the reader waited on the pipe"
    assert len(out) == 1, "the reader raised"
    got, want = out[0], read_recording(src, **kw)
    assert len(got) > 100
    for name in ("t_s", "y", "w"):
        assert getattr(got, name).tobytes() == getattr(want, name).tobytes(), name


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes")
def test_a_pipe_longer_than_the_limit_is_refused(tmp_path, monkeypatch):
    # a pipe has no size to check before reading: the reader stops at the limit
    from stmid import FormatError
    from stmid.io import limits

    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 1000)
    src = tmp_path / "rec.csv"
    t = np.arange(400) / 1000.0
    write_columns(src, {"t_s": t, "y": np.sin(t), "w": np.cos(t)})
    assert src.stat().st_size > 1000
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    _feed(fifo, src.read_bytes())
    with pytest.raises(FormatError, match=r"pipe: input is longer than the 0 MB stmid reads"):
        read_recording(fifo)


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes")
def test_an_frf_through_a_pipe_longer_than_the_limit_is_refused(tmp_path, monkeypatch):
    # the analyzer readers read a pipe up to the limit too (stmid.io.text.read_text)
    from stmid import InputError
    from stmid.io import limits
    from stmid.io.read import read_frf

    src = Path(__file__).parent / "data" / "real" / "bode100_lc_filter_gain.csv"
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 1000)
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    _feed(fifo, src.read_bytes())
    with pytest.raises(InputError, match=r"pipe: input is longer than the 0 MB stmid reads"):
        read_frf(fifo)


def test_a_time_going_back_is_named_with_its_line_and_plain_numbers(tmp_path):
    """It printed numpy's repr, "t_s = np.float64(0.09996)"."""
    from stmid.errors import FormatError

    rec = tmp_path / "rec.csv"
    rec.write_text("t_s,y,w\n0.0,1,0\n0.5,1,0\n0.25,1,0\n")
    with pytest.raises(FormatError, match=r"rec.csv:4: time must increase: t_s = 0\.25 after 0\.5$"):
        read_recording(rec)
