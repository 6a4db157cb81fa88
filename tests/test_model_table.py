"""ResonantModel.format_table: the layout of the seed's Tables 3.1/3.2,
numbers with SI prefixes and the precision their standard deviations allow,
and the flags for fixed, undetermined and on-bound parameters."""

from __future__ import annotations

import re

import pytest

from stmid.reference import lyding, pyadkin

# Table 3.1 of the seed, typed from the text (not from stmid.reference).
TABLE_3_1 = {
    "pole pair": [468, 1520, 1880, 2780, 4010],
    "pole damping": [0.004, 0.011, 0.001, 0.002, 0.002],
    "zero pair": [456, 1490, 1890, 3810, 4100],
    "zero damping": [0.003, 0.010, 0.002, 0.001, 0.001],
}
# Table 3.2: p_m (kHz), eta_m x 1000, f_m (kHz), zeta_m x 1000.
TABLE_3_2 = {
    "pole pair": [8250, 9110, 12200],
    "pole damping": [0.0050, 0.0035, 0.025],
    "zero pair": [8650, 9690, None],
    "zero damping": [0.0085, 0.015, None],
}


_SI = {"": 1.0, "k": 1e3, "M": 1e6, "m": 1e-3, "µ": 1e-6}


def _number(cell):
    """A table cell without an uncertainty: ``468 Hz``, ``1.52 kHz``, ``0.004``."""
    if cell == "-":
        return None
    m = re.fullmatch(r"(-?[0-9.]+)(?: ([kMmµ]?)Hz)?", cell)
    assert m, cell
    return float(m.group(1)) * _SI[m.group(2) or ""]


def _rows(text):
    rows = {}
    for line in text.splitlines():
        for label in TABLE_3_1:
            if line.startswith(label + " "):
                cells = re.split(r"\s{2,}", line[len(label):].strip())
                rows[label] = [_number(c) for c in cells]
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
    assert "(56.9 dB)" in first and "T = 70 µs" in first
    assert "real poles: 1.1 kHz" in text
    assert "real zeros: 11 kHz" in text
    assert "real zeros: -" in lyding().format_table()


def test_uncertainties_printed_to_two_significant_digits():
    u = {
        "dc_gain": 0.5, "dc_gain_db": 0.02, "delay_s": 3e-7, "real_poles_hz": [2.1], "real_zeros_hz": [],
        "pole_pairs": [{"hz": 0.05, "damping": 0.00021}] * 5,
        "zero_pairs": [{"hz": 1.5, "damping": 0.0002}] * 5,
    }
    text = lyding().format_table(uncertainty=u)
    # Lyding: C = 213, 46.568 dB, T = 80 us, real pole 1000 Hz, first pairs 468 / 456 Hz
    assert "C = 213.00 ± 0.50 (46.568 ± 0.020 dB)" in text
    assert "T = 80.00 ± 0.30 µs" in text
    assert "real poles: 1.0000 kHz ± 2.1 Hz" in text  # 1000 Hz is 1 kHz (mantissa in [1, 1000))
    assert "468.000 Hz ± 50 mHz" in text
    assert "1.520000 kHz ± 50 mHz" in text
    assert "0.00400 ± 0.00021" in text
    assert "456.0 ± 1.5 Hz" in text


def test_fixed_undetermined_and_on_bound_are_flagged_not_given_error_bars():
    u = {
        "dc_gain": 0.5, "dc_gain_db": 0.02, "delay_s": 0.0, "real_poles_hz": [float("inf")], "real_zeros_hz": [2.0],
        "pole_pairs": [{"hz": 0.5, "damping": 1e-4}] * 3,
        "zero_pairs": [{"hz": float("nan"), "damping": 1e-4}] * 2,
    }
    text = pyadkin().format_table(uncertainty=u, at_bound=("pole_pair_2_damping", "real_zero_0"))
    assert "T = 70 µs (fixed)" in text
    assert "real poles: 1.1 kHz (undetermined)" in text
    assert "real zeros: 11 kHz (on bound)" in text
    row = next(line for line in text.splitlines() if line.startswith("pole damping"))
    assert re.split(r"\s{2,}", row)[1:] == ["0.00500 ± 0.00010", "0.00350 ± 0.00010", "0.025 (on bound)"]
    row = next(line for line in text.splitlines() if line.startswith("zero pair "))
    assert re.split(r"\s{2,}", row)[1:] == ["8.65 kHz (undetermined)", "9.69 kHz (undetermined)", "-"]
    assert next(line for line in text.splitlines() if line.startswith("real zeros")) == "real zeros: 11 kHz (on bound)"


def test_integrators_named_in_the_header():
    # a model with poles at s = 0: the header names them and what C then means
    from dataclasses import replace

    m = pyadkin()
    assert "integrator" not in m.format_table()
    for k, text in (
        (1, ", 1 integrator (1/s; C is the gain of s G at s = 0)"),
        (2, ", 2 integrators (1/s^2; C is the gain of s^2 G at s = 0)"),
    ):
        assert replace(m, integrators=k).format_table().splitlines()[0].endswith("T = 70 µs" + text)
