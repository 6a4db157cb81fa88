"""ResonantModel.format_table: the layout of the seed's Tables 3.1/3.2."""

from __future__ import annotations

import pytest

from stmid.reference import lyding, pyadkin

# Table 3.1 of the seed, typed from the text (not from stmid.reference).
TABLE_3_1 = {
    "pole pair (Hz)": [468, 1520, 1880, 2780, 4010],
    "pole damping": [0.004, 0.011, 0.001, 0.002, 0.002],
    "zero pair (Hz)": [456, 1490, 1890, 3810, 4100],
    "zero damping": [0.003, 0.010, 0.002, 0.001, 0.001],
}
# Table 3.2: p_m (kHz), eta_m x 1000, f_m (kHz), zeta_m x 1000.
TABLE_3_2 = {
    "pole pair (Hz)": [8250, 9110, 12200],
    "pole damping": [0.0050, 0.0035, 0.025],
    "zero pair (Hz)": [8650, 9690, None],
    "zero damping": [0.0085, 0.015, None],
}


def _rows(text):
    rows = {}
    for line in text.splitlines():
        for label in TABLE_3_1:
            if line.startswith(label):
                cells = line[len(label):].split()
                rows[label] = [None if c == "-" else float(c) for c in cells]
    return rows


@pytest.mark.parametrize("factory,table", [(lyding, TABLE_3_1), (pyadkin, TABLE_3_2)])
def test_table_rows_match_the_seed(factory, table):
    text = factory().format_table()
    rows = _rows(text)
    assert set(rows) == set(table)
    for label, expected in table.items():
        assert len(rows[label]) == len(expected)
        for got, want in zip(rows[label], expected):
            if want is None:
                assert got is None
            else:
                assert got == pytest.approx(want, rel=1e-9)


def test_header_carries_gain_delay_and_real_factors():
    text = pyadkin().format_table()
    first = text.splitlines()[0]
    assert "(56.9 dB)" in first and "T = 70 us" in first
    assert "real poles (Hz): 1100" in text
    assert "real zeros (Hz): 11000" in text
    assert "real zeros (Hz): -" in lyding().format_table()


def test_uncertainties_printed_to_two_significant_digits():
    u = {
        "dc_gain": 0.5, "dc_gain_db": 0.02, "delay_s": 3e-7, "real_poles_hz": [2.1], "real_zeros_hz": [],
        "pole_pairs": [{"hz": 0.05, "damping": 0.00021}] * 5,
        "zero_pairs": [{"hz": 1.5, "damping": 0.0002}] * 5,
    }
    text = lyding().format_table(uncertainty=u)
    assert "C = 213.00 ± 0.50 (46.568 ± 0.020 dB)" in text
    assert "T = 80.00 ± 0.30 us" in text
    assert "1000.0 ± 2.1" in text
    assert "468.000 ± 0.050" in text
    assert "0.00400 ± 0.00021" in text
    assert "456.0 ± 1.5" in text
