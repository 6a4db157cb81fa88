"""Numbers for people: values with an SI prefix, and ``value ± sd`` with the
precision the standard deviation allows (GUM, JCGM 100:2008 §7.2.6: state
the uncertainty with at most two significant digits and round the value to
the same decimal place).

* :func:`format_value` — a value alone: ``digits`` significant digits, an SI
  prefix chosen from the value for prefixable units (``Hz``, ``s``), trailing
  zeros dropped: ``format_value(1520.0, "Hz") == "1.52 kHz"``.
* :func:`format_pm` — ``value ± sd``: the sd rounded to two significant
  digits and shown with the prefix that puts its mantissa in [0.1, 100) (so
  two digits never need a trailing, ambiguous zero); the value rounded to the
  sd's last digit and shown with its own prefix (mantissa in [1, 1000)); one
  unit when both prefixes agree: ``"80.00 ± 0.30 µs"``, else both:
  ``"3.92742 GHz ± 0.52 MHz"``.

Units without prefixes (``dB``, ``deg``, dimensionless ``""``) print in plain
decimals, or with a shared power of ten when plain decimals would need more
than eight places (``± sd``) or the value is below 1e-6 (alone):
``"(1.0000 ± 0.0030)e-6"``. The rounding is done on integers
(:class:`decimal.Decimal`), so no binary-float artefacts appear, and a value
that rounds to zero prints ``0`` — never ``-0.0``. Except for prefixed units
(frequencies, times, where 0 means something of its own): there a nonzero
value smaller than half the sd's last digit (an undetermined parameter:
``164 Hz`` with an sd of ``474 kHz``) keeps two significant digits of its own,
``"160 Hz ± 0.47 MHz"``, not ``"0.00 ± 0.47 MHz"``, which reads as a root at 0 Hz.
"""

from __future__ import annotations

import math
from decimal import Decimal

__all__ = ["format_value", "format_pm", "PREFIXED_UNITS"]

#: Units that take SI prefixes.
PREFIXED_UNITS = frozenset({"Hz", "s", "V", "A", "m", "rad/s"})

_PREFIX = {-18: "a", -15: "f", -12: "p", -9: "n", -6: "µ", -3: "m", 0: "", 3: "k", 6: "M", 9: "G", 12: "T", 15: "P", 18: "E"}
#: Plain decimals for unprefixed units: down to 1e-6 for a value alone, and
#: up to this many decimal places for ``value ± sd``.
_MAX_PLAIN_DECIMALS = 8


def _clamp_prefix(p: int) -> int:
    return max(-18, min(18, p))


def _eng_exponent(x: Decimal) -> int:
    """Multiple of 3 that puts ``|x|`` (non-zero) in [1, 1000)."""
    return _clamp_prefix(3 * math.floor(x.copy_abs().adjusted() / 3))


def _decimal_text(x: Decimal, decimals: int) -> str:
    """``x`` with exactly ``decimals`` places (>= 0), no negative zero."""
    q = Decimal(1).scaleb(-decimals)
    text = f"{x.quantize(q):f}"
    return text[1:] if text.startswith("-") and Decimal(text) == 0 else text


def _join(number: str, unit: str) -> str:
    return f"{number} {unit}" if unit else number


def format_value(value: float, unit: str = "", *, digits: int = 5) -> str:
    """``value`` to ``digits`` significant digits (trailing zeros dropped),
    with an SI prefix for a unit in :data:`PREFIXED_UNITS`.

    Non-finite values print as ``inf``, ``-inf``, ``nan``; zero (also -0.0) as
    ``0``.
    """
    v = float(value)
    if not math.isfinite(v):
        return _join(str(v), unit)
    if v == 0.0:
        return _join("0", unit)
    rounded = Decimal(f"{v:.{digits - 1}e}")  # digits significant, exact decimal
    if unit in PREFIXED_UNITS:
        p = _eng_exponent(rounded)
        mant = rounded.scaleb(-p)
        return _join(_strip(f"{mant:f}"), _PREFIX[p] + unit)
    exp10 = rounded.adjusted()
    if -6 <= exp10 < 6:
        return _join(_strip(f"{rounded:f}"), unit)
    mant = rounded.scaleb(-exp10)
    return _join(f"{_strip(f'{mant:f}')}e{exp10}", unit)


def _strip(text: str) -> str:
    """Drop trailing zeros after a decimal point (and the point itself)."""
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def format_pm(value: float, sd: float, unit: str = "") -> str:
    """``value ± sd`` (see module docstring); ``sd`` must be finite and > 0.

    Examples
    --------
    >>> format_pm(3927419922.0, 5.2e5, "Hz")
    '3.92742 GHz ± 0.52 MHz'
    >>> format_pm(46.5679, 0.02, "dB")
    '46.568 ± 0.020 dB'
    >>> format_pm(164.18, 4.74e5, "Hz")
    '160 Hz ± 0.47 MHz'
    """
    s = float(sd)
    if not (math.isfinite(s) and s > 0):
        raise ValueError(f"format_pm needs a finite sd > 0, got {sd!r}")
    v = float(value)
    if not math.isfinite(v):
        return f"{format_value(v, unit)} ± {format_value(s, unit, digits=2)}"
    # sd to two significant digits: integer m (10..99) times 10**k
    k = math.floor(math.log10(s)) - 1
    m = round(Decimal(s).scaleb(-k))
    if m >= 100:  # 99.6 -> 100: one more digit
        k += 1
        m = round(Decimal(s).scaleb(-k))
    n = round(Decimal(v).scaleb(-k))  # the value in units of the sd's last digit
    sd_dec = Decimal(m).scaleb(k)
    val_dec = Decimal(n).scaleb(k)
    if unit in PREFIXED_UNITS:
        p_sd = _clamp_prefix(3 * math.floor((sd_dec.adjusted() + 1) / 3))
        p_val = _eng_exponent(val_dec) if n != 0 else p_sd
        sd_text = _decimal_text(sd_dec.scaleb(-p_sd), max(0, p_sd - k))
        if n == 0 and v != 0:  # a frequency or time below the sd's last digit (module docstring)
            return f"{format_value(v, unit, digits=2)} ± {_join(sd_text, _PREFIX[p_sd] + unit)}"
        val_text = _decimal_text(val_dec.scaleb(-p_val), max(0, p_val - k))
        if p_val == p_sd:
            return f"{val_text} ± {_join(sd_text, _PREFIX[p_sd] + unit)}"
        return f"{_join(val_text, _PREFIX[p_val] + unit)} ± {_join(sd_text, _PREFIX[p_sd] + unit)}"
    decimals = max(0, -k)
    big = max(abs(val_dec), sd_dec)
    if decimals <= _MAX_PLAIN_DECIMALS and big < Decimal(10) ** 6:
        return _join(f"{_decimal_text(val_dec, decimals)} ± {_decimal_text(sd_dec, decimals)}", unit)
    e = big.adjusted()
    places = max(0, e - k)
    body = f"({_decimal_text(val_dec.scaleb(-e), places)} ± {_decimal_text(sd_dec.scaleb(-e), places)})e{e}"
    return _join(body, unit)
