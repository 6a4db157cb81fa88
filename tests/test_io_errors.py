"""Bad input to read_frf: the error class, the file name and the 1-based line.

Every case of the "bad input" list that concerns one FRF file. The
message format is ``<file>:<line>: <what> (expected <what would do>)``.
"""

from __future__ import annotations

import pytest

from stmid import FormatError, InputError, read_frf

HDR = "Frequency (Hz),Magnitude (dB),Phase (deg)\n"


def _file(tmp_path, text, name="export.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def check_fails(path, line, *fragments, cls=FormatError, **kw):
    with pytest.raises(cls) as exc:
        read_frf(path, **kw)
    err = exc.value
    msg = str(err)
    assert msg.startswith(f"{path}:{line}: "), msg
    assert err.line == line and err.path == str(path)
    for frag in fragments:
        assert frag in msg, msg
    return msg


def test_empty_file(tmp_path):
    check_fails(_file(tmp_path, ""), 1, "file is empty")
    check_fails(_file(tmp_path, "\n  \n\r\n", "blank.csv"), 1, "file is empty")


def test_header_without_data(tmp_path):
    check_fails(_file(tmp_path, "# Instrument\n" + HDR), 2, "header but no data rows",
           "expected rows of numbers below the header")


def test_comments_only_no_numbers(tmp_path):
    check_fails(_file(tmp_path, "# a\n# b\nsome title\n"), 3, "no rows of numbers found")


def test_non_numeric_cell_inside_data(tmp_path):
    path = _file(tmp_path, HDR + "10,1,2\n20,1,2\n30,abc,2\n40,1,2\n")
    check_fails(path, 4, "non-numeric cell 'abc' in column 2", "expected a number")


def test_non_numeric_cell_in_first_data_row(tmp_path):
    path = _file(tmp_path, HDR + "10,1,x2\n20,1,2\n30,1,2\n")
    check_fails(path, 2, "non-numeric cell 'x2' in column 3")


def test_bad_last_of_two_rows(tmp_path):
    check_fails(_file(tmp_path, HDR + "10,1,2\n20,,2\n"), 3, "empty cell in column 2")


def test_short_first_data_row_is_not_dropped(tmp_path):
    path = _file(tmp_path, HDR + "10,1\n20,1,2\n30,1,2\n")
    check_fails(path, 2, "found 2 column(s) where the data rows have 3")
    check_fails(path, 2, "found 2 column(s)", columns=["freq_hz", "mag_db", "phase_deg"])


def test_empty_cell_and_wrong_column_count(tmp_path):
    check_fails(_file(tmp_path, HDR + "10,1,2\n20,,2\n30,1,2\n"), 3, "empty cell in column 2")
    check_fails(_file(tmp_path, HDR + "10,1,2\n20,1,2\n30,1\n", "short.csv"), 4,
           "found 2 column(s) where the data rows have 3")


@pytest.mark.parametrize(
    ("bad", "value"),
    [("nan", "nan"), ("NaN", "nan"), ("inf", "inf"), ("-Infinity", "-inf"), ("1e999", "inf")],
)
def test_nan_or_inf(tmp_path, bad, value):
    path = _file(tmp_path, HDR + f"10,1,2\n20,{bad},2\n30,1,2\n")
    check_fails(path, 3, f"'Magnitude (dB)' (column 2) is {value}", "expected a finite number")


def test_nan_frequency(tmp_path):
    check_fails(_file(tmp_path, HDR + "10,1,2\nnan,1,2\n30,1,2\n"), 3, "frequency in column 1 is nan")


def test_duplicate_frequency(tmp_path):
    path = _file(tmp_path, HDR + "10,1,2\n20,1,2\n20,1,2\n30,1,2\n")
    check_fails(path, 4, "duplicate frequency 20 Hz (also on line 3)",
           "expected strictly increasing frequencies")


def test_non_increasing_frequency(tmp_path):
    path = _file(tmp_path, HDR + "10,1,2\n30,1,2\n20,1,2\n")
    check_fails(path, 4, "frequency 20 Hz is below 30 Hz on line 3")


def test_zero_and_negative_frequency(tmp_path):
    check_fails(_file(tmp_path, HDR + "0,1,2\n10,1,2\n"), 2, "frequency is zero (0 Hz)",
           "expected frequencies > 0 Hz")
    check_fails(_file(tmp_path, HDR + "-5,1,2\n10,1,2\n", "neg.csv"), 2,
           "frequency is negative (-5 Hz)")


def test_frequency_error_reported_in_scaled_units_with_line(tmp_path):
    path = _file(tmp_path, "Freq (kHz),Re,Im\n1,1,0\n2,1,0\n2,1,0\n")
    check_fails(path, 4, "duplicate frequency 2000 Hz (also on line 3)")


def test_magnitude_without_phase(tmp_path):
    path = _file(tmp_path, "Frequency (Hz),Channel 1 Magnitude (dB)\n10,1\n20,2\n")
    check_fails(path, 1, "column 'Channel 1 Magnitude (dB)' has a magnitude but no phase column",
           "expected a phase column (deg or rad) or real and imaginary columns")


def test_magnitude_without_phase_via_hint(tmp_path):
    path = _file(tmp_path, "10 1 5\n20 2 6\n", "x.dat")
    check_fails(path, 1, "has a magnitude but no phase", columns=["freq_hz", "mag_db", "ignore"])


def test_phase_without_magnitude_and_lonely_real(tmp_path):
    check_fails(_file(tmp_path, "Frequency (Hz),Phase (deg)\n10,1\n20,2\n"), 1,
           "column 'Phase (deg)' has a phase but no magnitude column")
    check_fails(_file(tmp_path, "Frequency (Hz),Real\n10,1\n20,2\n", "re.csv"), 1,
           "column 'Real' has no matching imaginary part")


def test_ambiguous_traces(tmp_path):
    text = ("Frequency (Hz),A Magnitude (dB),A Phase (deg),B Magnitude (dB),B Phase (deg)\n"
            "10,1,2,3,4\n20,1,2,3,4\n")
    path = _file(tmp_path, text)
    check_fails(path, 1, "2 traces qualify: 'A', 'B'", "channel=")
    check_fails(path, 1, "no column matches channel='C'", "traces: 'A', 'B'", channel="C")
    check_fails(path, 1, "channel='Magnitude' matches several traces: 'A', 'B'", channel="Magnitude")


def test_ambiguous_duplicate_quantity(tmp_path):
    path = _file(tmp_path, "Frequency (Hz),Magnitude (dB),Phase (deg),Phase (rad)\n"
                 "10,1,2,0.1\n20,1,2,0.1\n")
    check_fails(path, 1, "trace (unnamed) has several phase_deg/phase_rad/phase columns: "
           "'Phase (deg)', 'Phase (rad)'")


def test_missing_frequency_column(tmp_path):
    path = _file(tmp_path, "Magnitude (dB),Phase (deg)\n1,2\n3,4\n")
    check_fails(path, 1, "no frequency column among 'Magnitude (dB)', 'Phase (deg)'")


def test_several_frequency_columns(tmp_path):
    path = _file(tmp_path, "Freq (Hz),Re,Im,Freq (kHz)\n1,1,0,0.001\n2,1,0,0.002\n")
    check_fails(path, 1, "several frequency columns")


def test_no_response_columns(tmp_path):
    path = _file(tmp_path, "Frequency (Hz),Temperature (K),Humidity\n1,1,0\n2,1,0\n")
    check_fails(path, 1, "no magnitude, phase, real or imaginary column")
    only_coh = _file(tmp_path, "Frequency (Hz),Coherence\n1,1\n2,1\n", "coh.csv")
    check_fails(only_coh, 1, "no magnitude, phase, real or imaginary column")
    coh_and_mag = _file(tmp_path, "Frequency (Hz),Coherence,Gain (dB)\n1,1,0\n2,1,0\n", "cm.csv")
    check_fails(coh_and_mag, 1, "column 'Gain (dB)' has a magnitude but no phase")


def test_phase_without_unit(tmp_path):
    path = _file(tmp_path, "Frequency (Hz),Magnitude (dB),Phase\n10,1,2\n20,1,2\n")
    check_fails(path, 1, "phase column 'Phase' does not state its unit", "'(deg)'")
    check_fails(path, 1, "phase column 'Phase' does not state its unit",
                "columns=['freq_hz', 'mag_db', 'phase_deg'] (CLI: --columns freq_hz mag_db phase_deg)")


def test_headerless_without_hint(tmp_path):
    path = _file(tmp_path, "! comment\n10 1 2\n20 1 2\n", "sweep.dat")
    # the file says nothing about its columns: the common hint sets are listed, none is picked
    check_fails(path, 2, "no header line names the 3 columns and the reader does not guess",
           "one of: freq_hz mag_db phase_deg; freq_hz mag_lin phase_deg; freq_hz re im")
    path5 = _file(tmp_path, "10 1 2 3 4\n20 1 2 3 4\n", "five.dat")
    check_fails(path5, 1, "freq_hz mag_db phase_deg ignore ignore; freq_hz mag_lin phase_deg ignore ignore")


def test_bad_hints(tmp_path):
    path = _file(tmp_path, "10 1 2\n20 1 2\n", "sweep.dat")
    check_fails(path, 1, "columns= hint names 2 column(s) but the data rows have 3",
           columns=["freq_hz", "mag_db"])
    with pytest.raises(InputError, match="unknown column name 'magnitude'") as exc:
        read_frf(path, columns=["freq_hz", "magnitude", "phase_deg"])
    assert str(exc.value).startswith(f"{path}: ")
    with pytest.raises(InputError, match="names 'mag_db' twice"):
        read_frf(path, columns=["freq_hz", "mag_db", "mag_db"])


def test_out_of_range_coherence_and_negative_linear_magnitude(tmp_path):
    check_fails(_file(tmp_path, "f_hz,re,im,coherence\n1,1,0,0.5\n2,1,0,1.5\n"), 3,
           "coherence 'coherence' (column 4) value 1.5 is out of range", "expected in [0, 1]")
    check_fails(_file(tmp_path, "f_hz,mag_lin,phase_deg\n1,1,0\n2,-1,0\n", "neg.csv"), 3,
           "magnitude 'mag_lin' (column 2) value -1 is out of range")


def test_header_field_count_mismatch(tmp_path):
    path = _file(tmp_path, "Frequency (Hz),Magnitude (dB)\n10,1,2\n20,1,2\n")
    check_fails(path, 1, "header has 2 field(s) but the data rows have 3 columns")


def test_missing_file_and_binary(tmp_path):
    missing = tmp_path / "nope.csv"
    with pytest.raises(InputError, match="file not found") as exc:
        read_frf(missing)
    assert str(missing) in str(exc.value)
    binary = tmp_path / "b.csv"
    binary.write_bytes(b"Frequency\n\x00\x01\x02")
    check_fails(binary, 2, "binary data in file")


def test_errors_are_value_errors(tmp_path):
    with pytest.raises(ValueError):
        read_frf(_file(tmp_path, ""))


def test_a_path_that_is_not_a_path_is_named():
    """read_frf(5), load_campaign(3)...: Path's TypeError before."""
    from stmid.io.campaign import load_campaign
    from stmid.io.modelfile import read_model
    from stmid.io.nanonis import read_nanonis
    from stmid.io.read import read_frf
    from stmid.io.recording import read_recording

    for reader, what in ((read_frf, "frequency-response"), (load_campaign, "campaign"), (read_recording, "recording"),
                         (read_model, "JSON"), (read_nanonis, "Nanonis")):
        with pytest.raises(InputError, match=f"a {what} path must be a string or a path, got int 5"):
            reader(5)
