"""read_frf on the real third-party exports in tests/data/real/ (MANIFEST.md there).

Truth for each file comes from the raw text of specific lines, split with
plain ``str.split`` here and converted with the formula the manifest states
for that file (dB -> 10**(x/20), degrees -> radians, re + j im). The reader
must give the same complex value at the first, a middle and the last data
line, and the stated number of points.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stmid import FormatError, read_frf

REAL = Path(__file__).resolve().parent / "data" / "real"  # in the repo: a missing file fails, never skips

RTOL = 1e-12  # the reader does the same float arithmetic; only rounding order may differ


def _polar_db(db: str, deg: str) -> complex:
    return 10 ** (float(db) / 20) * np.exp(1j * np.radians(float(deg)))


def _polar_lin(mag: str, deg: str) -> complex:
    return float(mag) * np.exp(1j * np.radians(float(deg)))


# file, read_frf keywords, first data line (1-based), number of points,
# splitter of a raw data line, truth (f_hz, h) from the split cells.
CASES = {
    "bode100": (
        "bode100_lc_filter_gain.csv",
        {},
        22,
        401,
        lambda s: s.split(","),
        lambda c: (float(c[0]), complex(float(c[1]), float(c[2]))),
    ),
    "waveforms": (
        "waveforms_ad2_converter_openloop.csv",
        {},
        22,
        151,
        lambda s: s.split(","),
        lambda c: (float(c[0]), _polar_db(c[2], c[3])),
    ),
    "moku_math": (
        "mokugo_fra_47R_100R_shunt.csv",
        {"channel": "Math"},
        8,
        512,
        lambda s: s.split(", "),
        lambda c: (float(c[0]), _polar_db(c[5], c[6])),
    ),
    "moku_channel_b": (
        "mokugo_fra_47R_100R_shunt.csv",
        {"channel": "channel b"},
        8,
        512,
        lambda s: s.split(", "),
        lambda c: (float(c[0]), _polar_db(c[3], c[4])),
    ),
    "sr785": (
        "sr785_ligo40m_cm_servo_olg.dat",
        {"columns": ["freq_hz", "mag_db", "phase_deg"]},
        1,
        101,
        str.split,
        lambda c: (float(c[0]), _polar_db(c[1], c[2])),
    ),
    "touchstone_s21": (
        "keysight_n5242a_resonator_36mm.s2p",
        {},
        12,
        401,
        str.split,
        lambda c: (float(c[0]), complex(float(c[3]), float(c[4]))),
    ),
    "touchstone_s12": (
        "keysight_n5242a_resonator_36mm.s2p",
        {"channel": "S12"},
        12,
        401,
        str.split,
        lambda c: (float(c[0]), complex(float(c[5]), float(c[6]))),
    ),
    "touchstone_s22": (
        "keysight_n5242a_resonator_36mm.s2p",
        {"channel": "s22"},
        12,
        401,
        str.split,
        lambda c: (float(c[0]), complex(float(c[7]), float(c[8]))),
    ),
    "zma": (
        "speakerbench_L16RNX_0g_impedance.zma",
        {"columns": "freq_hz,mag_lin,phase_deg"},
        6,
        386,
        str.split,
        lambda c: (float(c[0]), _polar_lin(c[1], c[2])),
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_real_file_points_and_values(case):
    fname, kw, first, n, split, truth = CASES[case]
    path = REAL / fname
    fr = read_frf(path, **kw)
    assert len(fr) == n
    raw = path.read_bytes().decode("latin-1").splitlines()
    for k in (0, n // 2, n - 1):
        cells = split(raw[first - 1 + k].strip())
        f_true, h_true = truth(cells)
        assert fr.f_hz[k] == pytest.approx(f_true, rel=RTOL, abs=0)
        np.testing.assert_allclose(fr.h[k], h_true, rtol=RTOL, atol=0)
        np.testing.assert_allclose(fr.mag_db[k], 20 * np.log10(abs(h_true)), rtol=1e-9, atol=1e-12)
        dphi = (fr.phase_deg[k] - np.degrees(np.angle(h_true)) + 180) % 360 - 180
        assert abs(dphi) < 1e-9
        np.testing.assert_allclose([fr.h[k].real, fr.h[k].imag], [h_true.real, h_true.imag],
                                   rtol=1e-9, atol=1e-15)
    assert fr.meta["source"] == str(path)


def test_hand_read_values():
    """Numbers read by eye from the files (independent of any splitting code)."""
    w = read_frf(REAL / "waveforms_ad2_converter_openloop.csv")
    assert w.f_hz[0] == 100.0000000000001
    assert w.mag_db[0] == pytest.approx(33.6343072505078, abs=1e-12)
    assert w.phase_deg[0] == pytest.approx(-89.07361589991348, abs=1e-11)
    assert w.meta["trace"] == "Channel 2"  # Channel 1 has no phase
    z = read_frf(REAL / "speakerbench_L16RNX_0g_impedance.zma", columns=["freq_hz", "mag_lin",
                                                                          "phase_deg"])
    assert z.f_hz[-1] == 20000.0 and abs(z.h[-1]) == pytest.approx(27.1868, rel=1e-12)
    assert z.phase_deg[-1] == pytest.approx(48.1256, abs=1e-10)
    s = read_frf(REAL / "sr785_ligo40m_cm_servo_olg.dat",
                 columns=["freq_hz", "mag_db", "phase_deg"])
    assert s.f_hz[0] == 30.0 and s.mag_db[0] == pytest.approx(35.266682, abs=1e-10)
    assert s.phase_deg[0] == pytest.approx(145.36272, abs=1e-9)
    b = read_frf(REAL / "bode100_lc_filter_gain.csv")
    assert (b.f_hz[0], b.f_hz[-1]) == (10.0, 50000.0)
    assert b.h[0] == complex(0.996911393047729, 0.00113708466874335)
    assert b.meta["form"] == "re/im" and b.meta["trace"] == "TR1"
    t = read_frf(REAL / "keysight_n5242a_resonator_36mm.s2p", channel="S11")
    assert t.f_hz[0] == 1e9 and t.h[0] == complex(-0.34273978647569076, -0.9252291821731725)
    assert t.meta["z0_ohm"] == 50.0 and t.meta["data_format"] == "RI"


def test_bode100_db_column_matches_re_im():
    """The file's own dB column (ignored in favour of re/im) agrees with |re + j im|."""
    path = REAL / "bode100_lc_filter_gain.csv"
    fr = read_frf(path)
    raw = path.read_text().splitlines()[21:]
    db = np.array([float(x.split(",")[3]) for x in raw])
    np.testing.assert_allclose(fr.mag_db, db, rtol=0, atol=1e-12)
    # Resonant peak +9.9 dB near 994 Hz (MANIFEST).
    k = int(np.argmax(fr.mag_db))
    assert fr.mag_db[k] == pytest.approx(9.9, abs=0.05)
    assert 950 < fr.f_hz[k] < 1050


def test_bode100_setup_block_in_meta():
    fr = read_frf(REAL / "bode100_lc_filter_gain.csv")
    setup = fr.meta["setup"]
    assert setup["Device Type"] == "Bode100"
    assert setup["Number of Points"] == "401"
    assert setup["Input Impedance CH1 (Ohm)"] == "1M"  # SI suffix kept as text
    assert fr.meta["header_line"] == 21 and fr.meta["delimiter"] == "comma"


def test_moku_needs_channel_and_lists_traces():
    path = REAL / "mokugo_fra_47R_100R_shunt.csv"
    with pytest.raises(FormatError) as exc:
        read_frf(path)
    msg = str(exc.value)
    assert f"{path}:7:" in msg
    for name in ("'Channel A'", "'Channel B'", "'Math (Ka B / Ka A)'"):
        assert name in msg
    assert "channel=" in msg


def test_moku_math_matches_channel_ratio():
    """Math = B/A: its dB equals Channel B dB - Channel A dB to the file's 4-5 digits."""
    path = REAL / "mokugo_fra_47R_100R_shunt.csv"
    a = read_frf(path, channel="Channel A")
    b = read_frf(path, channel="Channel B")
    m = read_frf(path, channel="math")
    lo = m.f_hz < 1e6
    np.testing.assert_allclose(m.mag_db[lo], (b.mag_db - a.mag_db)[lo], atol=2e-3)


def test_headerless_files_refuse_without_hint():
    for fname, line in (("sr785_ligo40m_cm_servo_olg.dat", 1),
                        ("speakerbench_L16RNX_0g_impedance.zma", 6)):
        path = REAL / fname
        with pytest.raises(FormatError) as exc:
            read_frf(path)
        msg = str(exc.value)
        assert f"{path}:{line}:" in msg
        assert "columns=['freq_hz', 'mag_db', 'phase_deg']" in msg


def test_sr785_phase_wraps_but_response_is_continuous():
    fr = read_frf(REAL / "sr785_ligo40m_cm_servo_olg.dat", columns=["freq_hz", "mag_db",
                                                                     "phase_deg"])
    raw = np.array([[float(x) for x in s.split()] for s in
                    (REAL / "sr785_ligo40m_cm_servo_olg.dat").read_text().splitlines()])
    # The file's phase is wrapped (jumps of ~360 deg); the unwrapped phase has none.
    assert np.max(np.abs(np.diff(raw[:-1, 2]))) > 300
    assert np.max(np.abs(np.diff(fr.phase_deg_unwrapped[:-1]))) < 60


def test_unknown_extension_reads_as_text(tmp_path):
    src = REAL / "waveforms_ad2_converter_openloop.csv"
    copy = tmp_path / "export.unknownext"
    copy.write_bytes(src.read_bytes())
    a, b = read_frf(src), read_frf(copy)
    assert np.array_equal(a.h, b.h) and np.array_equal(a.f_hz, b.f_hz)


def test_touchstone_extension_case_insensitive(tmp_path):
    src = REAL / "keysight_n5242a_resonator_36mm.s2p"
    copy = tmp_path / "RESONATOR.S2P"
    copy.write_bytes(src.read_bytes())
    a, b = read_frf(src), read_frf(copy, channel="S21")
    assert np.array_equal(a.h, b.h)
    # Resonance of about -31 dB at 3.93 GHz (MANIFEST).
    k = int(np.argmax(a.mag_db))
    assert a.mag_db[k] == pytest.approx(-31, abs=1.0)
    assert a.f_hz[k] == pytest.approx(3.93e9, rel=0.01)
