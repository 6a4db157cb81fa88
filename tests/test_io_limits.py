"""Defensive reading: decoding, size/line/JSON limits, linear-time header parsing, clipped messages.

Truths: the unmodified real files (tests/data/real, MANIFEST.md) read back the same
values when hostile-but-legal text is added; the old backtracking regexes, on
short strings where they are fast, give the same splits as the linear scans.
"""

from __future__ import annotations

import codecs
import random
import re
from pathlib import Path

import numpy as np
import pytest

from stmid.errors import FormatError, InputError
from stmid.io import columns as C
from stmid.io import limits
from stmid.io.frfcsv import format_frfcsv
from stmid.io.modelfile import read_model
from stmid.io.read import read_frf
from stmid.io.text import _ends_in_unit, _key_value

REAL = Path(__file__).resolve().parent / "data" / "real"
SR785 = REAL / "sr785_ligo40m_cm_servo_olg.dat"
SR785_COLUMNS = ["freq_hz", "mag_db", "phase_deg"]
BODE = REAL / "bode100_lc_filter_gain.csv"
RTOL = 0.0  # same text, same parser: bit-identical values

# The expressions the scans replace, kept here as the brute-force truth on short strings.
OLD_GROUP = re.compile(r"^(?P<rest>.*?)\s*[(\[{](?P<unit>[^()\[\]{}]*)[)\]}]\s*$", re.S)
OLD_SEP = re.compile(r"^(?P<rest>.*?)(?P<sep>\s*/\s*|\s+in\s+|_|\s+)(?P<unit>[^\s/_]+)\s*$", re.S)
OLD_STD = re.compile(r"^(?P<base>.+?)[\s_-]+(?:std|stdev|stddev|std[\s_]dev|sigma)$", re.I)
OLD_UNIT_WORD = re.compile(r"\w[(\[{][^()]*[)\]}]$")
OLD_KEY_VALUE = re.compile(r"^\s*(?P<key>[^:=]{1,80}?)\s*[:=]\s*(?P<value>.*?)\s*$")


def _random_headers(n: int, seed: int = 3) -> list[str]:
    rng = random.Random(seed)
    alphabet = [*"ab in/_- ()[]{}\t:=sS1", "std", "dev", "sigma", "Hz", "deg", " in ", "Phase", "(dB)"]
    return ["".join(rng.choice(alphabet) for _ in range(rng.randint(0, 12))) for _ in range(n)]


def test_scans_split_header_cells_exactly_as_the_old_expressions():
    for t in _random_headers(4000):
        m = OLD_GROUP.match(t)
        assert C._trailing_group(t) == (None if m is None else (m["rest"], m["unit"])), t
        m = OLD_SEP.match(t)
        assert C._trailing_sep(t) == (None if m is None else (m["rest"], m["sep"], m["unit"])), t
        m = OLD_STD.match(t)
        assert C._std_base(t) == (None if m is None else m["base"]), t
        word = re.sub(r"\s", "", t)
        assert _ends_in_unit(word) == bool(OLD_UNIT_WORD.search(word)), word
        m = OLD_KEY_VALUE.match(t.strip())
        expect = None if m is None or not m["value"] else (m["key"].strip(), m["value"])
        assert _key_value(t.strip()) == expect, t


def test_long_blank_runs_in_preamble_and_header_read_the_same_values(tmp_path):
    # 200k blanks: minutes with the old expressions (quadratic), a linear scan here
    lines = BODE.read_text(encoding="latin-1").splitlines()
    ref = read_frf(BODE)
    run = " " * 200_000
    lines[2] = lines[2].replace(":", ":" + run, 1) + run + "x"  # "Key: <blanks> value <blanks>x"
    lines[3] = run + lines[3]
    lines[20] = lines[20].replace("(Real)", "(Real)" + run)  # header cell "TR1: Gain (Real)<blanks>"
    p = tmp_path / "blank.csv"
    p.write_text("\n".join(lines) + "\n", encoding="latin-1")
    fr = read_frf(p)
    np.testing.assert_allclose(fr.h, ref.h, rtol=RTOL, atol=0.0)
    np.testing.assert_allclose(fr.f_hz, ref.f_hz, rtol=RTOL, atol=0.0)


def test_a_line_beyond_the_limit_is_an_error_naming_its_line(tmp_path):
    text = SR785.read_text(encoding="latin-1").splitlines()
    text.insert(4, "9" * (limits.MAX_LINE_CHARS + 1))
    p = tmp_path / "long.dat"
    p.write_text("\n".join(text) + "\n")
    with pytest.raises(FormatError, match=r"long\.dat:5: line is 1000001 characters long") as exc:
        read_frf(p, columns=SR785_COLUMNS)
    assert len(str(exc.value)) < 400


def test_truncated_utf16_is_an_error_naming_the_line(tmp_path):
    raw = codecs.BOM_UTF16_LE + SR785.read_text(encoding="latin-1").encode("utf-16-le")
    cut = raw.index("\n".encode("utf-16-le")) * 1  # end of line 1 ...
    cut = [m.start() for m in re.finditer(re.escape("\n".encode("utf-16-le")), raw)][2] + 7  # ... on line 4
    p = tmp_path / "u16.dat"
    p.write_bytes(raw[:cut])
    with pytest.raises(FormatError, match=r"u16\.dat:4: file is marked UTF-16 .* ends in the middle of a character"):
        read_frf(p, columns=SR785_COLUMNS)
    p.write_bytes(raw)  # the complete UTF-16 file reads the same values as the original
    np.testing.assert_array_equal(read_frf(p, columns=SR785_COLUMNS).h, read_frf(SR785, columns=SR785_COLUMNS).h)


@pytest.mark.parametrize("meta, what", [
    ("[" * 100_000 + "]" * 100_000, "JSON after '# meta:' is nested 100000 levels deep"),
    ('{"a":' * 40 + "1" + "}" * 40, "JSON after '# meta:' is nested 40 levels deep"),
    ('{"x": "' + "y" * 2_000_000 + '"}', "line is 2000017 characters long"),
], ids=["deep-array", "deep-object", "huge"])
def test_a_hostile_json_header_is_an_error_naming_line_3(tmp_path, meta, what):
    fr = read_frf(SR785, columns=SR785_COLUMNS)
    lines = format_frfcsv(fr).splitlines()
    assert lines[2].startswith("# meta:")
    lines[2] = "# meta: " + meta
    p = tmp_path / "deep.csv"
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(FormatError, match=rf"deep\.csv:3: {what}"):
        read_frf(p)


def test_deep_or_huge_model_json_is_an_input_error(tmp_path):
    p = tmp_path / "m.json"
    p.write_text('{"stmid_model": 1, "x": ' + "[" * 50_000 + "]" * 50_000 + "}")
    with pytest.raises(InputError, match=r"m\.json: model JSON is nested 50001 levels deep"):
        read_model(p)
    p.write_text('{"stmid_model": 1, "dc_gain": ' + "9" * 5000 + "}")
    with pytest.raises(InputError, match=r"m\.json: malformed model JSON: Exceeds the limit"):
        read_model(p)


def test_too_many_points_and_too_large_files_are_refused_saying_how_to_shrink(tmp_path, monkeypatch):
    monkeypatch.setattr(limits, "MAX_POINTS", 100)  # the SR785 file has 101 points
    with pytest.raises(FormatError, match=r"sr785.*:1: file has 101 frequency points, more than the 100 .*decimate"):
        read_frf(SR785, columns=SR785_COLUMNS)
    monkeypatch.setattr(limits, "MAX_POINTS", 101)
    assert len(read_frf(SR785, columns=SR785_COLUMNS)) == 101
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", SR785.stat().st_size - 1)
    with pytest.raises(InputError, match=r"file is 0 MB, more than the 0 MB stmid reads .*band-limit"):
        read_frf(SR785, columns=SR785_COLUMNS)


def test_error_messages_quote_at_most_200_characters_of_a_line(tmp_path):
    lines = SR785.read_text(encoding="latin-1").splitlines()
    lines[10] = " ".join(["Z" * 5000, *lines[10].split()[1:]])
    p = tmp_path / "z.dat"
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(FormatError, match=r"z\.dat:11: non-numeric cell 'ZZZZ") as exc:
        read_frf(p, columns=SR785_COLUMNS)
    msg = str(exc.value)
    assert "\n" not in msg and msg.count("Z") <= 200 and "more characters" in msg


@pytest.mark.parametrize("typo", ["+3.0e+0O1", "\ufeff+3.0000000e+001", "+3.0000000e+00l"],
                         ids=["letter-O", "stray-BOM", "letter-l"])
def test_a_typo_in_the_first_row_of_a_headerless_file_is_reported_not_dropped(tmp_path, typo):
    lines = SR785.read_text(encoding="latin-1").splitlines()
    cells = lines[0].split()
    lines[0] = " ".join([typo, *cells[1:]])
    p = tmp_path / "typo.dat"
    p.write_text("# SR785 swept sine\n" + "\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(FormatError, match=r"typo\.dat:2: non-numeric cell .* in column 1"):
        read_frf(p, columns=SR785_COLUMNS)


def test_a_text_header_above_headerless_looking_data_is_still_a_header(tmp_path):
    # truth: the SR785 rows, with a header of plain words in front (every cell text)
    lines = SR785.read_text(encoding="latin-1").splitlines()
    p = tmp_path / "h.dat"
    p.write_text("Freq Mag Phase\n" + "\n".join(lines) + "\n")
    ref = read_frf(SR785, columns=SR785_COLUMNS)
    fr = read_frf(p, columns=SR785_COLUMNS)
    assert len(fr) == len(ref) == 101
    np.testing.assert_array_equal(fr.h, ref.h)


@pytest.mark.parametrize("step", ['"abc"', "[0.001]", "true", "0", "2.5", "NaN"])
def test_a_bad_coherence_step_in_the_meta_header_is_refused(tmp_path, step):
    fr = read_frf(SR785, columns=SR785_COLUMNS)
    lines = format_frfcsv(fr).splitlines()
    lines[2] = '# meta: {"coherence_step": ' + step + "}"
    p = tmp_path / "meta.csv"
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(FormatError, match=r"meta\.csv:3: '# meta:' coherence_step must be a finite number"):
        read_frf(p)
    lines[2] = '# meta: {"coherence_step": 0.001, "note": [1, "x"]}'
    p.write_text("\n".join(lines) + "\n")
    assert read_frf(p).meta["coherence_step"] == 0.001


@pytest.mark.parametrize("newline", ["\n", "\r\n", "\r"])
def test_the_line_length_check_finds_a_long_line_after_any_line_end(newline):
    text = newline.join(["a,b", "1,2", "x" * (limits.MAX_LINE_CHARS + 1), "3,4"]) + newline
    with pytest.raises(FormatError, match="line is 1000001 characters long") as exc:
        limits.check_line_lengths(text, "f.csv")
    assert exc.value.line == 3
    limits.check_line_lengths(newline.join(["x" * limits.MAX_LINE_CHARS] * 2), "f.csv")  # at the limit: fine


@pytest.mark.parametrize("end", ["\n", "\r\n", "\r"])
def test_errors_name_their_line_whatever_the_line_ends(tmp_path, end):
    # one rule (limits.line_of) for every reader's line numbers: a NUL on line 3 of an
    # analyzer export, a truncated UTF-16 character on line 3; before it, CR-only
    # files were always reported at line 1
    rows = ["freq,mag,phase", "1,2,3", "2,\x003,4", "3,4,5"]
    p = tmp_path / "nul.csv"
    p.write_bytes(end.join(rows).encode("latin-1"))
    with pytest.raises(FormatError, match="binary data") as exc:
        read_frf(p)
    assert exc.value.line == 3
    q = tmp_path / "u16.csv"
    q.write_bytes(codecs.BOM_UTF16_LE + end.join(["freq,mag,phase", "1,2,3", "2,3,"]).encode("utf-16-le") + b"\x34")
    with pytest.raises(FormatError, match="cannot be decoded") as exc:
        read_frf(q)
    assert exc.value.line == 3
    assert limits.line_of("") == 1 and limits.line_of("a" + end + "b" + end) == 3
