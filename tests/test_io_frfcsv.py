"""stmid FRF CSV: bit-exact round trip of f_hz, h, variance, coherence and name."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stmid import FormatError, FrequencyResponse, read_frf, write_frf
from stmid.io.frfcsv import format_frfcsv

finite = st.floats(allow_nan=False, allow_infinity=False, width=64)
positive = st.floats(min_value=5e-324, max_value=1e300, allow_nan=False, width=64)


@st.composite
def responses(draw):
    n = draw(st.integers(min_value=1, max_value=30))
    f = sorted(set(draw(st.lists(positive, min_size=n, max_size=n))))
    n = len(f)
    re = draw(st.lists(finite, min_size=n, max_size=n))
    im = draw(st.lists(finite, min_size=n, max_size=n))
    h = np.empty(n, complex)
    h.real, h.imag = re, im
    var = draw(st.none() | st.lists(st.floats(min_value=0, max_value=1e300, width=64),
                                    min_size=n, max_size=n))
    coh = draw(st.none() | st.lists(st.floats(min_value=0, max_value=1, width=64),
                                    min_size=n, max_size=n))
    name = draw(st.text(max_size=20))
    return FrequencyResponse(np.array(f), h, var, coh, name=name, meta={"note": name, "n": n})


def _bits(a):
    return np.asarray(a).view(np.uint64)


@settings(max_examples=60, deadline=None)
@given(fr=responses())
def test_round_trip_is_bit_exact(tmp_path_factory, fr):
    path = tmp_path_factory.mktemp("rt") / "out.csv"
    write_frf(fr, path)
    back = read_frf(path)
    assert np.array_equal(_bits(back.f_hz), _bits(fr.f_hz))
    assert np.array_equal(_bits(back.h.real), _bits(fr.h.real))
    assert np.array_equal(_bits(back.h.imag), _bits(fr.h.imag))
    for attr in ("variance", "coherence"):
        a, b = getattr(fr, attr), getattr(back, attr)
        assert (a is None) == (b is None)
        if a is not None:
            assert np.array_equal(_bits(a), _bits(b))
    assert back.name == fr.name
    assert back.meta["note"] == fr.name and back.meta["n"] == len(fr)


def test_layout_is_documented_header():
    fr = FrequencyResponse([1.0, 2.5], [1 + 2j, -0.0 - 3e-300j], [0.1, 0.2], None, name="u2y")
    text = format_frfcsv(fr)
    assert text.splitlines()[:4] == [
        "# stmid-frf 1",
        '# name: "u2y"',
        "# meta: {}",
        "f_hz,re,im,variance",
    ]
    assert text.splitlines()[4:] == ["1.0,1.0,2.0,0.1", "2.5,-0.0,-3e-300,0.2"]


def test_write_is_atomic_and_leaves_no_partial_file(tmp_path, monkeypatch):
    path = tmp_path / "out.csv"
    path.write_text("old content\n")
    real_write = Path.write_text

    def half_then_fail(self, data, *args, **kwargs):
        real_write(self, data[: len(data) // 2], *args, **kwargs)
        raise OSError("disk full")

    monkeypatch.setattr(Path, "write_text", half_then_fail)
    with pytest.raises(OSError, match="disk full"):
        write_frf(FrequencyResponse([1.0, 2.0], [1.0, 2.0j], name="x"), path)
    monkeypatch.undo()
    assert path.read_text() == "old content\n"
    assert [p.name for p in tmp_path.iterdir()] == ["out.csv"]


def test_frfcsv_errors(tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("# stmid-frf 2\nf_hz,re,im\n1,1,0\n")
    with pytest.raises(FormatError, match=r"x.csv:1: unsupported stmid FRF CSV version"):
        read_frf(p)
    p.write_text("# stmid-frf 1\n# name: {bad\nf_hz,re,im\n1,1,0\n")
    with pytest.raises(FormatError, match=r"x.csv:2: bad JSON after '# name:'"):
        read_frf(p)
    p.write_text("# stmid-frf 1\nf_hz,re,im,phase\n1,1,0,0\n")
    with pytest.raises(FormatError, match=r"x.csv:2: unexpected header"):
        read_frf(p)
    p.write_text("# stmid-frf 1\nf_hz,re,im\n1,1,0\n2,x,0\n")
    with pytest.raises(FormatError, match=r"x.csv:4: non-numeric cell 'x'"):
        read_frf(p)
    p.write_text("# stmid-frf 1\nf_hz,re,im\n2,1,0\n1,1,0\n")
    with pytest.raises(FormatError, match=r"x.csv:4: frequency 1 Hz is below 2 Hz on line 3"):
        read_frf(p)
    p.write_text("# stmid-frf 1\nf_hz,re,im,variance\n1,1,0,-1\n")
    with pytest.raises(FormatError, match=r"x.csv:3: variance value -1 is out of range"):
        read_frf(p)
    p.write_text("# stmid-frf 1\nf_hz,re,im\n")
    with pytest.raises(FormatError, match=r"x.csv:2: header but no data rows"):
        read_frf(p)


def test_coherence_print_resolution_survives_conversion(tmp_path):
    # a vendor file with 3-decimal coherence (step 1e-3); stmid CSV writes coherence exactly (repr)
    # and keeps the original resolution in meta, so a converted campaign floors 1 - g2 the same way
    src = tmp_path / "sweep.csv"
    src.write_text("Frequency (Hz),Magnitude (dB),Phase (deg),Coherence\n"
                   "10,0.0,0.0,0.998\n20,-1.0,-5.0,1.000\n40,-2.0,-10.0,0.975\n")
    fr = read_frf(src)
    assert fr.meta["coherence_step"] == pytest.approx(1e-3, rel=1e-12)
    out = tmp_path / "sweep_stmid.csv"
    write_frf(fr, out)
    back = read_frf(out)
    np.testing.assert_array_equal(back.coherence, [0.998, 1.0, 0.975])
    assert back.meta["coherence_step"] == pytest.approx(1e-3, rel=1e-12)
