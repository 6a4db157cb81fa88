"""stmid.numfmt: value ± sd with the precision the sd allows. The expected
strings are the truth (worked out by hand from the rules in the module
docstring: sd to 2 significant digits, its mantissa in [0.1, 100) with its
own SI prefix; the value rounded to the sd's last digit, mantissa in [1, 1000))."""

from __future__ import annotations

import pytest

from stmid.numfmt import format_pm, format_value


@pytest.mark.parametrize(
    "value,sd,unit,expected",
    [
        # a GHz resonance known to 520 kHz: sd 0.52 MHz, value to the 10 kHz digit
        (3927419922.0, 5.2e5, "Hz", "3.92742 GHz ± 0.52 MHz"),
        (468.0, 0.05, "Hz", "468.000 Hz ± 50 mHz"),
        (8249.997, 0.05, "Hz", "8.249997 kHz ± 50 mHz"),
        (1234000.0, 5.2e5, "Hz", "1.23 ± 0.52 MHz"),  # same prefix: one unit
        (15000.0, 52000.0, "Hz", "15 ± 52 kHz"),
        (30000.0, 7e5, "Hz", "30 kHz ± 0.70 MHz"),
        # a frequency below the sd's last digit keeps two digits of its own: the
        # real pole at 0.3 Hz, undetermined (it printed as "0.00 ± 0.65 kHz",
        # a pole at 0 Hz); the Bode 100 doublet at 5.04 kHz with an sd of 17 GHz
        (0.3, 650.0, "Hz", "300 mHz ± 0.65 kHz"),
        (5040.81, 1.7e10, "Hz", "5 kHz ± 17 GHz"),
        (164.183, 474e3, "Hz", "160 Hz ± 0.47 MHz"),
        (300.0, 1e6, "Hz", "300 Hz ± 1.0 MHz"),  # the sd keeps its two digits, as in the other branch
        (1e-9, 1e-3, "s", "1 ns ± 1.0 ms"),
        (0.0, 650.0, "Hz", "0.00 ± 0.65 kHz"),  # zero itself: as before
        (0.3, 50.0, "dB", "0 ± 50 dB"),  # unprefixed units round to the sd's digit (GUM)
        (-1520.0, 3.0, "Hz", "-1.5200 kHz ± 3.0 Hz"),
        (80e-6, 3e-7, "s", "80.00 ± 0.30 µs"),
        (70.0066e-6, 7.5e-9, "s", "70.0066 µs ± 7.5 ns"),
        (46.5679, 0.02, "dB", "46.568 ± 0.020 dB"),
        (52.0, 340.0, "dB", "50 ± 340 dB"),  # the DC gain of 52 ± 340 dB
        (-0.0004, 0.02, "dB", "0.000 ± 0.020 dB"),  # never -0.000
        (-0.004, 0.02, "dB", "-0.004 ± 0.020 dB"),
        (0.004, 0.00021, "", "0.00400 ± 0.00021"),
        (0.0049986, 0.0000061, "", "0.0049986 ± 0.0000061"),  # 7 places: still plain
        (2.5e-6, 3.4e-8, "", "(2.500 ± 0.034)e-6"),  # 9 places: shared power of ten
        (1e-6, 3e-9, "", "(1.0000 ± 0.0030)e-6"),
        (3.2e7, 1.1e5, "", "(3.200 ± 0.011)e7"),
        (213.0, 0.5, "", "213.00 ± 0.50"),
        (1.0, 0.0996, "", "1.00 ± 0.10"),  # sd 0.0996 rounds up to 0.10
        (2.5, 0.25, "", "2.50 ± 0.25"),
    ],
)
def test_format_pm_exact(value, sd, unit, expected):
    assert format_pm(value, sd, unit) == expected


@pytest.mark.parametrize(
    "value,unit,kw,expected",
    [
        (3927419922.0, "Hz", {}, "3.9274 GHz"),
        (1520.0, "Hz", {}, "1.52 kHz"),
        (999999.9, "Hz", {}, "1 MHz"),  # rounding carries into the next prefix
        (70e-6, "s", {}, "70 µs"),
        (1e-6, "", {}, "0.000001"),  # the damping bound
        (1e-7, "", {}, "1e-7"),
        (1e7, "", {}, "1e7"),
        (-0.0, "dB", {}, "0 dB"),
        (-1e-5, "dB", {}, "-0.00001 dB"),
        (0.056938, "dB", {"digits": 3}, "0.0569 dB"),
        (float("inf"), "Hz", {}, "inf Hz"),
    ],
)
def test_format_value_exact(value, unit, kw, expected):
    assert format_value(value, unit, **kw) == expected


@pytest.mark.parametrize("sd", [0.0, -1.0, float("inf"), float("nan")])
def test_format_pm_refuses_a_meaningless_sd(sd):
    with pytest.raises(ValueError, match="finite sd > 0"):
        format_pm(1.0, sd)
