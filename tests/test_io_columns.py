"""Header word -> column meaning and trace name (English and German, units)."""

from __future__ import annotations

import numpy as np
import pytest

from stmid import InputError
from stmid.io.columns import FREQ_SCALE, classify, is_unit_cell, parse_hint

# header, meaning, trace: written by hand from what each header says.
CASES = [
    ("Frequency (Hz)", "freq_hz", ""),
    ("Freq(Hz)", "freq_hz", ""),
    ("Frequenz (kHz)", "freq_khz", ""),
    ("Frequenz in MHz", "freq_mhz", ""),
    ("Frequency [GHz]", "freq_ghz", ""),
    ("Frequency [mHz]", "freq_millihz", ""),
    ("f/Hz", "freq_hz", ""),
    ("f_hz", "freq_hz", ""),
    ("Frequency", "freq_hz", ""),
    ("Frequency (rad/s)", "freq_rad_s", ""),
    ("omega [rad/sec]", "freq_rad_s", ""),
    ("Frequency (cycles)", "ignore", "Frequency (cycles)"),
    ("Magnitude (dB SPL)", "mag_db", ""),
    ("Level (dBFS)", "mag_db", ""),
    ("TR1: Gain (Real)", "re", "TR1"),
    ("TR1: Gain (Imag)", "im", "TR1"),
    ("TR1: Gain (dB)", "mag_db", "TR1"),
    ("TR2: Gain (Degree)", "phase_deg", "TR2"),
    ("Channel 1 Magnitude (dB)", "mag_db", "Channel 1"),
    ("Channel 2 Phase (*)", "phase_deg", "Channel 2"),
    ("Channel A Magnitude (dBm)", "mag_db", "Channel A"),
    ("Math (Ka B / Ka A) Phase (deg)", "phase_deg", "Math (Ka B / Ka A)"),
    ("Betrag (dB)", "mag_db", ""),
    ("Betrag", "mag_lin", ""),
    ("Amplitude (V/V)", "mag_lin", ""),
    ("Impedance (Ohm)", "mag_lin", ""),
    ("Magnitude (V)", "mag_lin", ""),
    ("Level Ch1 (dBr)", "mag_db", "Ch1"),
    ("Phase (°)", "phase_deg", ""),
    ("Phase [Grad]", "phase_deg", ""),
    ("Phasenwinkel/rad", "phase_rad", ""),
    ("Phase", "phase", ""),
    ("S21(DB)", "mag_db", "S21"),
    ("S21(MAG)", "mag_lin", "S21"),
    ("S21(DEG)", "phase_deg", "S21"),
    ("Real part", "re", ""),
    ("Imaginary Part", "im", ""),
    ("Realteil", "re", ""),
    ("Imaginärteil", "im", ""),
    ("Re(H)", "re", ""),
    ("Coherence", "coherence", ""),
    ("Kohärenz (-)", "coherence", ""),
    ("Variance", "variance", ""),
    ("mag_db", "mag_db", ""),
    ("phase_rad", "phase_rad", ""),
    ("Channel 2 Magnitude Std (dB)", "mag_db_std", "Channel 2"),
    ("Phase Std Dev (deg)", "phase_deg_std", ""),
    ("Standard deviation (dB)", "mag_db_std", ""),
    ("Betrag Standardabweichung", "mag_lin_std", ""),
    ("Std", "std", ""),
    ("G1_mag_db_std", "mag_db_std", "G1"),
    ("G1_phase_deg_std", "phase_deg_std", "G1"),
    ("Phase (rad) sigma", "phase_rad_std", ""),
    ("Coherence Std", "ignore", "Coherence Std"),
    ("Temperature (K)", "ignore", "Temperature (K)"),
    ("Phase (dB)", "ignore", "Phase (dB)"),
    ("Channel A", "ignore", "Channel A"),
]


@pytest.mark.parametrize(("header", "meaning", "trace"), CASES)
def test_classify(header, meaning, trace):
    c = classify(3, header)
    assert (c.index, c.header, c.meaning, c.trace) == (3, header, meaning, trace)


def test_frequency_scales():
    assert FREQ_SCALE == {
        "freq_hz": 1.0, "freq_khz": 1e3, "freq_mhz": 1e6, "freq_ghz": 1e9, "freq_millihz": 1e-3,
        "freq_rad_s": 1 / (2 * np.pi),
    }


def test_unit_cells():
    assert all(is_unit_cell(c) for c in ["Hz", "(dB)", "[deg]", "", "dBr", "rad", "kHz"])
    assert not any(is_unit_cell(c) for c in ["Frequency", "Gain", "Ch1"])


def test_parse_hint():
    assert parse_hint("freq_hz, MAG_DB phase_deg") == ["freq_hz", "mag_db", "phase_deg"]
    assert parse_hint(["freq_khz", "re", "im", "ignore", "ignore"])[-1] == "ignore"
    with pytest.raises(InputError, match="unknown column name 'phase'"):
        parse_hint(["freq_hz", "mag_db", "phase"])
    with pytest.raises(InputError, match="names 're' twice"):
        parse_hint(["freq_hz", "re", "re"])
    # the items of a sequence may hold several names (``--columns freq_hz,mag_db phase_deg``)
    assert parse_hint(["freq_hz,mag_db", " phase_deg"]) == ["freq_hz", "mag_db", "phase_deg"]
    assert parse_hint(["freq_hz mag_db phase_deg"]) == ["freq_hz", "mag_db", "phase_deg"]
    with pytest.raises(InputError, match="unknown column name 'phase'"):
        parse_hint(["freq_hz,mag_db", "phase"])
