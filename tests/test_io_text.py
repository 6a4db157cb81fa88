"""Reader features on synthetic exports of vendors not among the real exports in tests/data/real/.

Each file is written here with known numbers; the truth is the number written
(converted with the stated unit), so a test fails if the reader mis-detects the
delimiter, decimal mark, preamble, header, unit or trace.
"""

from __future__ import annotations

import numpy as np
import pytest

from stmid import FormatError, read_frf

RTOL = 1e-12

F = np.array([10.0, 100.0, 1000.0, 10000.0])
H = np.array([2.0 + 0.5j, -0.3 + 1.2j, -0.05 - 0.2j, 1e-3 - 4e-4j])
DB = 20 * np.log10(np.abs(H))
DEG = np.degrees(np.angle(H))
# Python floats/complex for writing (repr of numpy scalars is not a plain number).
FL, HL, DBL, DEGL = F.tolist(), H.tolist(), DB.tolist(), DEG.tolist()


def _write(path, text, encoding="utf-8", newline="\n"):
    path.write_bytes(text.replace("\n", newline).encode(encoding))
    return path


def _num(x, decimal=".", minus="-"):
    s = repr(float(x)).replace("-", minus)
    return s.replace(".", ",") if decimal == "," else s


def check_response(fr, f_hz=F, h=H):
    np.testing.assert_allclose(fr.f_hz, f_hz, rtol=RTOL, atol=0)
    np.testing.assert_allclose(fr.h, h, rtol=1e-11, atol=0)


def test_german_semicolon_decimal_comma_khz_latin1_crlf(tmp_path):
    rows = "\n".join(
        f"{_num(f / 1e3, ',')};{_num(d, ',')};{_num(p, ',')}" for f, d, p in zip(FL, DBL, DEGL)
    )
    text = (
        "# Messung: Frequenzgang Regelstrecke\n"
        "# Datum: 12.12.2026\n"
        "Frequenz (kHz);Betrag (dB);Phase (°)\n" + rows + "\n"
    )
    path = _write(tmp_path / "messung.csv", text, encoding="latin-1", newline="\r\n")
    fr = read_frf(path)
    check_response(fr)
    assert fr.meta["delimiter"] == "semicolon" and fr.meta["decimal"] == ","
    assert fr.meta["setup"]["Datum"] == "12.12.2026"


def test_decimal_comma_example_from_issue(tmp_path):
    text = "Frequenz/Hz;Betrag/dB;Phase/°\n1,5;−3,2;10\n2,5;−6,0;20\n"
    path = _write(tmp_path / "x.txt", text)
    fr = read_frf(path)
    np.testing.assert_allclose(fr.f_hz, [1.5, 2.5], rtol=RTOL)
    np.testing.assert_allclose(fr.mag_db, [-3.2, -6.0], rtol=RTOL)
    np.testing.assert_allclose(fr.phase_deg, [10.0, 20.0], rtol=RTOL)


def test_keysight_style_tab_separated_linear_magnitude(tmp_path):
    rows = "\n".join(
        f"{f:.10e}\t{abs(h)!r}\t{d!r}" for f, h, d in zip((F / 1e6).tolist(), HL, DEGL)
    )
    text = (
        "!Keysight Technologies,E5061B,MY12345678,A.03.00\n"
        "!Date: Saturday, December 12, 2026 08:00:00\n"
        "!\n"
        "Freq(MHz)\tS21(MAG)\tS21(DEG)\n" + rows + "\n"
    )
    fr = read_frf(_write(tmp_path / "trace1.prn", text))
    check_response(fr)
    assert fr.meta["delimiter"] == "tab" and fr.meta["trace"] == "S21"


def test_audio_precision_like_two_row_header_quoted(tmp_path):
    rows = "\n".join(f'"{f!r}","{d!r}","{p!r}"' for f, d, p in zip(FL, DBL, DEGL))
    text = (
        '"APx500 Frequency Response"\n'
        '"Measurement: Acoustic Response"\n'
        "\n"
        '"Frequency","Level Ch1","Phase Ch1"\n'
        '"Hz","dBr","deg"\n' + rows + "\n"
    )
    fr = read_frf(_write(tmp_path / "apx.csv", text))
    check_response(fr)
    assert fr.meta["trace"] == "Ch1"
    assert fr.meta["columns"] == ("Frequency (Hz)", "Level Ch1 (dBr)", "Phase Ch1 (deg)")


def test_headerless_whitespace_fortran_exponents_and_plus_signs(tmp_path):
    def fortran(x):
        m, e = f"{x:+.15e}".split("e")
        return f"{m}D{int(e):+04d}"

    rows = "\n".join(
        f"  {fortran(f)}  {fortran(d)}  {fortran(p)}" for f, d, p in zip(FL, DBL, DEGL)
    )
    path = _write(tmp_path / "sweep.dat", rows + "\n")
    fr = read_frf(path, columns=["freq_hz", "mag_db", "phase_deg"])
    check_response(fr)


def test_utf8_bom_and_utf16(tmp_path):
    body = "Frequency (Hz),Real,Imag\n" + "\n".join(
        f"{f!r},{h.real!r},{h.imag!r}" for f, h in zip(FL, HL)
    ) + "\n"
    check_response(read_frf(_write(tmp_path / "bom.csv", "\ufeff" + body)))
    check_response(read_frf(_write(tmp_path / "u16.csv", "\ufeff" + body, encoding="utf-16-le",
                           newline="\r\n")))


def test_comment_header_and_comma_space(tmp_path):
    body = "% Instrument X\n% Frequency (Hz), Magnitude (dB), Phase (rad)\n" + "\n".join(
        f"{f:.17e}, {d:.17e}, {np.radians(p):.17e}" for f, d, p in zip(FL, DBL, DEGL)
    )
    fr = read_frf(_write(tmp_path / "x.csv", body))
    check_response(fr)
    assert fr.meta["header_line"] == 2


def test_whitespace_header_with_multiword_names(tmp_path):
    body = "Frequency (Hz)    Magnitude (dB)    Phase (deg)\n" + "\n".join(
        f"{f!r}    {d!r}    {p!r}" for f, d, p in zip(FL, DBL, DEGL)
    )
    check_response(read_frf(_write(tmp_path / "x.txt", body)))


def test_spec_names_as_header_and_coherence(tmp_path):
    coh = np.array([0.5, 0.9, 0.99, 1.0])
    body = "f_hz,mag_db,phase_deg,coherence\n" + "\n".join(
        f"{f!r},{d!r},{p!r},{c!r}" for f, d, p, c in zip(FL, DBL, DEGL, coh.tolist())
    )
    fr = read_frf(_write(tmp_path / "x.csv", body))
    check_response(fr)
    np.testing.assert_array_equal(fr.coherence, coh)


def test_common_coherence_and_variance_attach_to_the_trace(tmp_path):
    var = np.array([1e-4, 2e-4, 3e-4, 4e-4])
    body = "Frequency (Hz),Channel 2 Real,Channel 2 Imag,Coherence,Variance\n" + "\n".join(
        f"{f!r},{h.real!r},{h.imag!r},0.75,{v!r}" for f, h, v in zip(FL, HL, var.tolist())
    )
    fr = read_frf(_write(tmp_path / "x.csv", body))
    check_response(fr)
    np.testing.assert_array_equal(fr.coherence, 0.75)
    np.testing.assert_array_equal(fr.variance, var)
    assert fr.meta["trace"] == "Channel 2"


def test_wrapped_and_unwrapped_phase_give_the_same_response(tmp_path):
    ph = np.degrees(np.unwrap(np.angle(H))) - 720.0  # unwrapped and shifted by turns
    wrapped = "Frequency (Hz),Gain (dB),Phase (deg)\n" + "\n".join(
        f"{f!r},{d!r},{p!r}" for f, d, p in zip(FL, DBL, DEGL))
    unwrapped = "Frequency (Hz),Gain (dB),Phase (deg)\n" + "\n".join(
        f"{f!r},{d!r},{p!r}" for f, d, p in zip(FL, DBL, ph.tolist()))
    a = read_frf(_write(tmp_path / "a.csv", wrapped))
    b = read_frf(_write(tmp_path / "b.csv", unwrapped))
    np.testing.assert_allclose(a.h, b.h, rtol=1e-11)
    check_response(b)


def test_channel_picks_by_substring_exact_name_wins(tmp_path):
    cols = "Frequency (Hz),Channel 1 Mag (dB),Channel 1 Phase (deg),Channel 10 Mag (dB)," \
           "Channel 10 Phase (deg)"
    body = cols + "\n" + "\n".join(
        f"{f!r},{d!r},{p!r},{d + 6!r},{p + 90!r}" for f, d, p in zip(FL, DBL, DEGL)
    )
    path = _write(tmp_path / "x.csv", body)
    check_response(read_frf(path, channel="channel 1"))
    ten = read_frf(path, channel="CHANNEL 10")
    np.testing.assert_allclose(ten.h, H * 10 ** (6 / 20) * 1j, rtol=1e-11)
    with pytest.raises(FormatError, match="2 traces qualify: 'Channel 1', 'Channel 10'"):
        read_frf(path)


def test_bode100_seven_column_export_two_traces(tmp_path):
    hdr = ("Frequency (Hz),TR1: Gain (Real),TR1: Gain (Imag),TR1: Gain (dB),"
           "TR2: Gain (Real),TR2: Gain (Imag),TR2: Gain (Degree)")
    body = hdr + "\n" + "\n".join(
        f"{f!r},{h.real!r},{h.imag!r},{d!r},{-h.real!r},{-h.imag!r},{p!r}"
        for f, h, d, p in zip(FL, HL, DBL, DEGL)
    )
    path = _write(tmp_path / "bodeExport.csv", body)
    with pytest.raises(FormatError, match="'TR1', 'TR2'"):
        read_frf(path)
    check_response(read_frf(path, channel="TR1"))
    check_response(read_frf(path, channel="tr2"), h=-H)  # TR2 re/im preferred over its phase


def test_columns_hint_overrides_header(tmp_path):
    # Header claims dB/deg, but the columns really are re/im.
    body = "Frequency (Hz),Magnitude (dB),Phase (deg),junk\n" + "\n".join(
        f"{f!r},{h.real!r},{h.imag!r},7" for f, h in zip(FL, HL)
    )
    fr = read_frf(_write(tmp_path / "x.csv", body), columns=["freq_hz", "re", "im", "ignore"])
    check_response(fr)


def test_frequency_units(tmp_path):
    for unit, scale in (("Hz", 1.0), ("kHz", 1e3), ("MHz", 1e6), ("GHz", 1e9), ("mHz", 1e-3)):
        body = f"Frequency [{unit}],Re,Im\n" + "\n".join(
            f"{f / scale!r},{h.real!r},{h.imag!r}" for f, h in zip(FL, HL)
        )
        check_response(read_frf(_write(tmp_path / f"{unit}.csv", body)))
    body = "Frequenz in MHz;Realteil;Imaginärteil\n" + "\n".join(
        f"{f / 1e6!r};{h.real!r};{h.imag!r}" for f, h in zip(FL, HL)
    )
    check_response(read_frf(_write(tmp_path / "de.csv", body)))


def test_linear_betrag_and_radians(tmp_path):
    body = "Frequenz (Hz)\tBetrag\tPhase (rad)\n" + "\n".join(
        f"{f!r}\t{abs(h)!r}\t{float(np.angle(h))!r}" for f, h in zip(FL, HL)
    )
    check_response(read_frf(_write(tmp_path / "x.tsv", body)))


def test_dashed_setup_block_and_vendor_title(tmp_path):
    body = (
        "ACME FRA-2000 Export\n"
        "--- Setup ---------\n"
        "Start Frequency: 10 Hz\n"
        "Source Level: 100m\n"
        "Input Impedance: 1M\n"
        "-------------------\n"
        "\n"
        "Freq (Hz), Gain (dB), Phase (deg)\n"
        + "\n".join(f"{f!r}, {d!r}, {p!r}" for f, d, p in zip(FL, DBL, DEGL))
        + "\n\n"
    )
    fr = read_frf(_write(tmp_path / "acme.csv", body))
    check_response(fr)
    assert fr.meta["setup"]["Source Level"] == "100m"
    assert fr.meta["preamble"][0] == "ACME FRA-2000 Export"


def test_single_space_header_with_units(tmp_path):
    body = "Frequency (Hz) Magnitude (dB) Phase (deg)\n" + "\n".join(
        f"{f!r} {d!r} {p!r}" for f, d, p in zip(FL, DBL, DEGL)
    )
    check_response(read_frf(_write(tmp_path / "x.txt", body)))


def test_split_display_traces_magnitude_and_phase(tmp_path):
    # Bode Analyzer Suite style: trace 1 shows the magnitude, trace 2 the phase.
    body = "Frequency (Hz);Trace 1: Gain Magnitude (dB);Trace 2: Gain Phase (°)\n" + "\n".join(
        f"{_num(f, ',')};{_num(d, ',')};{_num(p, ',')}" for f, d, p in zip(FL, DBL, DEGL)
    )
    fr = read_frf(_write(tmp_path / "bas.csv", body))
    check_response(fr)
    assert fr.meta["trace"] == "Trace 1 + Trace 2"


def test_std_columns_become_variance(tmp_path):
    """Std columns map to the complex variance so that frd.py's mag_db_std /
    phase_deg_std / std (its own formulas) give the column values back."""
    s_db = np.array([0.1, 0.2, 0.05, 1.0])
    s_deg = np.degrees(s_db / (20 / np.log(10)))  # same relative size as s_db
    rows = list(zip(FL, DBL, DEGL, s_db.tolist(), s_deg.tolist()))
    both = "Frequency (Hz),Ch2 Magnitude (dB),Ch2 Phase (deg),Ch2 Magnitude Std (dB)," \
           "Ch2 Phase Std Dev (deg)\n" + "\n".join(",".join(map(repr, r)) for r in rows)
    fr = read_frf(_write(tmp_path / "both.csv", both))
    check_response(fr)
    np.testing.assert_allclose(fr.mag_db_std, s_db, rtol=1e-12)
    np.testing.assert_allclose(fr.phase_deg_std, s_deg, rtol=1e-12)
    assert fr.meta["columns"][-2:] == ("Ch2 Magnitude Std (dB)", "Ch2 Phase Std Dev (deg)")
    # Different radial and tangential parts: frd.py reports their RMS for both.
    unequal = both.replace(",Ch2 Phase Std Dev (deg)", ",Ch2 Phase StdDev (rad)")
    lines = unequal.splitlines()
    lines[1:] = [",".join(x.split(",")[:4] + ["0.3"]) for x in lines[1:]]
    fr2 = read_frf(_write(tmp_path / "unequal.csv", "\n".join(lines)))
    dpn = 20 / np.log(10)
    np.testing.assert_allclose(fr2.mag_db_std, np.sqrt((s_db**2 + (dpn * 0.3) ** 2) / 2),
                               rtol=1e-12)
    only_mag = "Frequency (Hz),Magnitude (dB),Phase (deg),Standard deviation (dB)\n" + "\n".join(
        ",".join(map(repr, r[:4])) for r in rows)
    np.testing.assert_allclose(read_frf(_write(tmp_path / "m.csv", only_mag)).mag_db_std, s_db,
                               rtol=1e-12)
    only_phase = "Frequency (Hz),Magnitude (dB),Phase (deg),Phase Sigma (deg)\n" + "\n".join(
        ",".join(map(repr, r[:3] + (r[4] * 3,))) for r in rows)
    np.testing.assert_allclose(read_frf(_write(tmp_path / "p.csv", only_phase)).phase_deg_std,
                               3 * s_deg, rtol=1e-12)
    cplx = "f_hz,re,im,Std\n" + "\n".join(
        f"{f!r},{h.real!r},{h.imag!r},{s!r}" for f, h, s in zip(FL, HL, s_db.tolist()))
    np.testing.assert_allclose(read_frf(_write(tmp_path / "c.csv", cplx)).std, s_db, rtol=1e-15)


def test_rew_style_star_comment_header(tmp_path):
    # Room EQ Wizard / ARTA style: the header is a '*' comment, blank-separated.
    body = "* Measurement data measured by REW V5.20\n* Freq(Hz) SPL(dB) Phase(degrees)\n" + \
        "\n".join(f"{f:.6f} {d!r} {p!r}" for f, d, p in zip(FL, DBL, DEGL))
    fr = read_frf(_write(tmp_path / "rew.txt", body))
    check_response(fr)
    assert fr.meta["trace"] == "" and fr.meta["header_line"] == 2


def test_rohde_schwarz_style_prefixed_re_im(tmp_path):
    body = "freq[Hz];re:Trc1_S21;im:Trc1_S21\n" + "\n".join(
        f"{f!r};{h.real!r};{h.imag!r}" for f, h in zip(FL, HL))
    fr = read_frf(_write(tmp_path / "zna.csv", body))
    check_response(fr)
    assert fr.meta["trace"] == "Trc1_S21"


def test_angular_frequency_column(tmp_path):
    body = "Frequency (rad/s)\tMagnitude (dB)\tPhase (deg)\n" + "\n".join(
        f"{2 * np.pi * f!r}\t{d!r}\t{p!r}" for f, d, p in zip(FL, DBL, DEGL))
    check_response(read_frf(_write(tmp_path / "matlab.txt", body)))
    headerless = "\n".join(f"{2 * np.pi * f!r} {h.real!r} {h.imag!r}" for f, h in zip(FL, HL))
    check_response(read_frf(_write(tmp_path / "w.dat", headerless), columns="freq_rad_s,re,im"))


def test_spice_style_polar_cells(tmp_path):
    # LTspice AC export: "Freq." and one "(<mag>dB,<phase>°)" cell per trace, Latin-1 degree.
    rows = "\n".join(f"{f:.14e}\t({d:.14e}dB,{p:.14e}°)\t({d - 6:.14e}dB,{p:.14e}°)"
                     for f, d, p in zip(FL, DBL, DEGL))
    path = _write(tmp_path / "ac.txt", "Freq.\tV(out)\tV(n002)\n" + rows + "\n", encoding="latin-1")
    fr = read_frf(path, channel="V(out)")
    check_response(fr)
    assert fr.meta["trace"] == "V(out)"
    np.testing.assert_allclose(read_frf(path, channel="n002").h, H / 10 ** (6 / 20), rtol=1e-11)
    with pytest.raises(FormatError, match=r"ac.txt:1: 2 traces qualify: 'V\(out\)', 'V\(n002\)'"):
        read_frf(path)


def test_underscore_names_with_std_suffix(tmp_path):
    # Header in SPEC-style names per trace, e.g. stmid's own plant table.
    s_db = [0.1, 0.2, 0.3, 0.4]
    s_deg = [float(np.degrees(x / (20 / np.log(10)))) for x in s_db]
    body = "f_hz,G1_mag_db,G1_phase_deg,G1_mag_db_std,G1_phase_deg_std,K1_mag_db,K1_phase_deg\n"
    body += "\n".join(",".join(map(repr, (f, d, p, sd, sp, 0.0, 0.0)))
                      for f, d, p, sd, sp in zip(FL, DBL, DEGL, s_db, s_deg))
    fr = read_frf(_write(tmp_path / "plant.csv", body), channel="G1")
    check_response(fr)
    np.testing.assert_allclose(fr.mag_db_std, s_db, rtol=1e-12)
    np.testing.assert_allclose(fr.phase_deg_std, s_deg, rtol=1e-12)
